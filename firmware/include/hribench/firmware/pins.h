// The Mega 2560 pin map of the robot (docs/wiring.md has it as a wiring table).
//
// Arduino pin numbers are given for people with a board in hand; the firmware drives the
// AVR ports directly, so the direction inputs of all three motors change in one write and
// firmware-in-the-loop (fil/) attaches its simulated parts at the same port bits.
#ifndef HRIBENCH_FIRMWARE_PINS_H_
#define HRIBENCH_FIRMWARE_PINS_H_

#include <stdint.h>

#include "hribench/controller/actuation.h"

namespace hribench {
namespace firmware {

/// An AVR port bit: port letter ('A'..'L') and bit number, with the Arduino pin it is.
struct PortBit {
  char port;            ///< 'A' for PORTA, ...
  uint8_t bit;          ///< 0..7.
  uint8_t arduino_pin;  ///< Digital pin number printed on the Mega board.
};

/// HC-SR04 trigger inputs of sensors 1..6: Arduino pins 22..27 (PA0..PA5).
constexpr PortBit kTriggerPins[6] = {{'A', 0, 22}, {'A', 1, 23}, {'A', 2, 24},
                                     {'A', 3, 25}, {'A', 4, 26}, {'A', 5, 27}};

/// HC-SR04 echo outputs of sensors 1..6, one external interrupt each (any edge):
/// pin 2 (PE4, INT4), 3 (PE5, INT5), 18 (PD3, INT3), 19 (PD2, INT2), 20 (PD1, INT1),
/// 21 (PD0, INT0).
constexpr PortBit kEchoPins[6] = {{'E', 4, 2},  {'E', 5, 3},  {'D', 3, 18},
                                  {'D', 2, 19}, {'D', 1, 20}, {'D', 0, 21}};
/// External interrupt number (INTn) of each echo pin.
constexpr uint8_t kEchoInt[6] = {4, 5, 3, 2, 1, 0};

/// L293D direction inputs, all on PORTC so one write changes them together.
/// Motor k (0-based) has IN_a on PC(2k) and IN_b on PC(2k+1): IN_a high and IN_b low
/// drives the wheel along its direction d_k (+1); both low with the enable high brakes.
/// Arduino pins: M1 37/36, M2 35/34, M3 33/32.
constexpr PortBit kMotorInA[3] = {{'C', 0, 37}, {'C', 2, 35}, {'C', 4, 33}};
/// See kMotorInA.
constexpr PortBit kMotorInB[3] = {{'C', 1, 36}, {'C', 3, 34}, {'C', 5, 32}};
/// L293D enable inputs on the Timer4 compare outputs OC4A/OC4B/OC4C (pins 6, 7, 8; PH3..PH5).
/// Timer4 runs 8-bit fast PWM (TOP = controller::kEnableDutyTop) at clk/64:
/// 16 MHz / 64 / 256 = 977 Hz.
constexpr PortBit kMotorEnable[3] = {{'H', 3, 6}, {'H', 4, 7}, {'H', 5, 8}};

/// MG995 signal lines on the Timer1 compare outputs: servo 1 on OC1A (pin 11, PB5),
/// servo 2 on OC1B (pin 12, PB6).
constexpr PortBit kServoPins[2] = {{'B', 5, 11}, {'B', 6, 12}};

/// The board's LED (pin 13, PB7): goes high when the algorithm starts. Firmware-in-the-
/// loop starts the simulated world's clock at this edge.
constexpr PortBit kRunLedPin = {'B', 7, 13};

/// Timer1 (servo PWM) ticks per microsecond: prescaler 8 at 16 MHz, 0.5 us a tick.
constexpr uint8_t kServoTicksPerUs = 2;
/// Servo frame in Timer1 ticks: controller::kServoFrameUs (20 ms, 50 Hz).
constexpr uint16_t kServoFrameTicks = controller::kServoFrameUs * kServoTicksPerUs;
/// Timer1 compare C, in ticks: controller::kServoLatchUs (3 ms) into each frame, after the
/// longest (2.5 ms) servo pulse. Its interrupt writes new pulse widths, which the next frame
/// then carries.
constexpr uint16_t kServoLatchTicks = controller::kServoLatchUs * kServoTicksPerUs;
// the pulse widths of controller::servo_pulse_ticks are in these ticks
static_assert(controller::servo_pulse_ticks(controller::kServoUprightDeg) ==
                  1500 * kServoTicksPerUs,
              "servo_pulse_ticks must count Timer1 ticks");
}  // namespace firmware
}  // namespace hribench

#endif  // HRIBENCH_FIRMWARE_PINS_H_
