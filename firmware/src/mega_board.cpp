#include "hribench/firmware/mega_board.h"

#include <Arduino.h>
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "hribench/controller/actuation.h"
#include "hribench/firmware/pins.h"

namespace hribench {
namespace firmware {
namespace {

// the code below writes the ports directly; these checks tie it to the pin map
constexpr bool trigger_pins_are_pa0_to_pa5() {
  for (uint8_t k = 0; k < 6; ++k) {
    if (kTriggerPins[k].port != 'A' || kTriggerPins[k].bit != k) return false;
  }
  return true;
}
static_assert(trigger_pins_are_pa0_to_pa5(), "triggers must be PA0..PA5");
static_assert(kMotorInA[1].port == 'C' && kMotorInA[1].bit == 2 && kMotorInB[2].bit == 5,
              "motor inputs must be PC0..PC5");
static_assert(kServoPins[0].port == 'B' && kServoPins[0].bit == 5 && kServoPins[1].bit == 6,
              "servos must be OC1A/OC1B");

// pulse widths waiting for the next TIMER1_COMPC_vect, OCR1A/OCR1B values
volatile uint16_t g_servo_ocr[2] = {0, 0};
volatile bool g_servo_pending = false;

// Timer5 overflows since clock_begin()
volatile uint32_t g_overflows = 0;

// the echo being timed: sensor (0xFF: none), state, edge times in 0.5 us ticks
enum : uint8_t { kWaitRise, kHigh, kDone };
volatile uint8_t g_echo_sensor = 0xFF;
volatile uint8_t g_echo_state = kWaitRise;
volatile uint32_t g_rise_ticks = 0, g_fall_ticks = 0;

// Timer5 overflow count and counter, read consistently
struct RawClock {
  uint32_t hi;
  uint16_t lo;
};

RawClock read_clock() {
  const uint8_t sreg = SREG;
  cli();
  RawClock c;
  c.lo = TCNT5;
  c.hi = g_overflows;
  // an overflow that happened after cli() but before the read is still pending
  if ((TIFR5 & _BV(TOV5)) && c.lo < 0x8000) ++c.hi;
  SREG = sreg;
  return c;
}

// Timer5 ticks (0.5 us) since clock_begin(), wrapping at 2^32
uint32_t clock_ticks() {
  const RawClock c = read_clock();
  return (c.hi << 16) | c.lo;
}

}  // namespace

namespace detail {

void on_echo_edge(uint8_t sensor, bool high) {
  if (sensor != g_echo_sensor) return;
  const uint32_t t = clock_ticks();
  if (high) {
    if (g_echo_state == kWaitRise) {
      g_rise_ticks = t;
      g_echo_state = kHigh;
    }
  } else if (g_echo_state == kHigh) {
    g_fall_ticks = t;
    g_echo_state = kDone;
  }
}

void on_clock_overflow() {
  ++g_overflows;
}

void on_servo_latch() {
  if (!g_servo_pending) return;
  OCR1A = g_servo_ocr[0];
  OCR1B = g_servo_ocr[1];
  g_servo_pending = false;
}

}  // namespace detail

namespace {

// sleeps until the echo is done or the timeout for its current state passes. The checks
// run with interrupts on: an echo edge that arrived while they ran with interrupts off
// waited for them (clock_us and the compares, several us), and its edge time came that
// much late, which read echoes up to 15 us (2.6 mm) off the round trip in
// firmware-in-the-loop. Only the last look at the state before the sleep is under cli().
void wait_echo(uint32_t start_us) {
  for (;;) {
    feed_watchdog();
    const uint8_t state = g_echo_state;
    if (state == kDone) break;
    const uint32_t waited_us = clock_us() - start_us;
    if (state == kWaitRise && waited_us >= kEchoRiseTimeoutUs) break;
    if (state == kHigh && waited_us >= kEchoRiseTimeoutUs + kEchoFallTimeoutUs) break;
    // sleep unless an edge came since the look above; sei; sleep: the instruction after
    // sei runs before any pending interrupt, so a wake-up cannot slip in between the
    // check and the sleep
    cli();
    if (g_echo_state == state) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    }
    sei();
  }
}

uint8_t echo_int_mask(uint8_t sensor) {
  return static_cast<uint8_t>(_BV(kEchoInt[sensor]));
}

void set_enable(uint8_t motor, uint8_t duty) {
  static const uint8_t kCom[3] = {COM4A1, COM4B1, COM4C1};
  const uint8_t pin = _BV(kMotorEnable[motor].bit);
  if (duty == 0 || duty == controller::kEnableDutyTop) {
    TCCR4A = static_cast<uint8_t>(TCCR4A & ~_BV(kCom[motor]));
    if (duty != 0) {
      PORTH |= pin;
    } else {
      PORTH = static_cast<uint8_t>(PORTH & ~pin);
    }
    return;
  }
  switch (motor) {
    case 0:
      OCR4A = duty;
      break;
    case 1:
      OCR4B = duty;
      break;
    default:
      OCR4C = duty;
      break;
  }
  TCCR4A |= _BV(kCom[motor]);
}

}  // namespace

// zero-initialised (.bss) at every reset, so a reset always ends a stall
extern "C" {
volatile uint8_t hribench_fil_hang = 0;
}

uint32_t clock_us() {
  // an mcu stall in firmware-in-the-loop: spin here, feeding nothing (see the declaration)
  while (hribench_fil_hang != 0) {
  }
  const RawClock c = read_clock();
  // ticks / 2, wrapping at 2^32 us
  return (c.hi << 15) | (c.lo >> 1);
}

void clock_begin() {
  // Timer5 in normal mode at 2 MHz; the overflow interrupt extends it (every 32.8 ms)
  TCCR5B = 0;
  TCCR5A = 0;
  TCNT5 = 0;
  g_overflows = 0;
  TIFR5 = 0xFF;
  TIMSK5 = _BV(TOIE5);
  TCCR5B = _BV(CS51);
}

void watchdog_begin() {
  static_assert(kWatchdogMs == 250, "kWatchdogMs must match the WDTO_ constant below");
  wdt_enable(WDTO_250MS);
}

void feed_watchdog() {
  wdt_reset();
}

void stop_motors() {
  PORTC = static_cast<uint8_t>(PORTC & ~0x3F);
  DDRC |= 0x3F;
  PORTH |= _BV(3) | _BV(4) | _BV(5);
  DDRH |= _BV(3) | _BV(4) | _BV(5);
}

void idle() {
  set_sleep_mode(SLEEP_MODE_IDLE);
  sleep_enable();
  sleep_cpu();
  sleep_disable();
}

void TelemetryLink::send(const controller::telemetry::Frame& frame) {
  namespace tm = controller::telemetry;
  // the ring buffer holds one byte less than its size: a longer frame could never be sent
  static_assert(tm::kMaxFrame <= SERIAL_TX_BUFFER_SIZE - 1,
                "the largest telemetry frame must fit Serial's transmit buffer");
  uint8_t buf[tm::kMaxFrame];
  if (dropped_ != 0) {
    tm::Frame d;
    d.type = tm::Type::kDropped;
    d.dropped = dropped_;
    const uint8_t n = tm::encode(d, buf);
    if (Serial.availableForWrite() < n) {
      if (dropped_ != 0xFFFF) ++dropped_;
      return;
    }
    Serial.write(buf, n);
    dropped_ = 0;
  }
  const uint8_t n = tm::encode(frame, buf);
  if (n == 0) return;
  if (Serial.availableForWrite() < n) {
    if (dropped_ != 0xFFFF) ++dropped_;
    return;
  }
  Serial.write(buf, n);
}

void MegaBoard::begin() {
  set_sleep_mode(SLEEP_MODE_IDLE);
  clock_begin();

  // sonar: triggers low outputs, echoes inputs without pull-ups, INTn on any edge (ISCn = 01)
  PORTA = static_cast<uint8_t>(PORTA & ~0x3F);
  DDRA |= 0x3F;
  DDRD = static_cast<uint8_t>(DDRD & ~0x0F);
  PORTD = static_cast<uint8_t>(PORTD & ~0x0F);
  DDRE = static_cast<uint8_t>(DDRE & ~(_BV(4) | _BV(5)));
  PORTE = static_cast<uint8_t>(PORTE & ~(_BV(4) | _BV(5)));
  EIMSK = 0;
  EICRA = _BV(ISC00) | _BV(ISC10) | _BV(ISC20) | _BV(ISC30);
  EICRB = _BV(ISC40) | _BV(ISC50);

  // motors: direction inputs low, enables high (braked); Timer4 fast PWM 8 bit, clk/64
  stop_motors();
  TCCR4B = 0;
  TCCR4A = _BV(WGM40);
  TCCR4B = _BV(WGM42) | _BV(CS41) | _BV(CS40);

  // servos: Timer1 fast PWM with TOP = ICR1 (mode 14), clk/8 = 0.5 us ticks, 20 ms frame,
  // non-inverting on OC1A and OC1B; the pulse lasts OCR1x + 1 ticks
  TCCR1B = 0;
  TCCR1A = 0;
  TCNT1 = 0;
  ICR1 = kServoFrameTicks - 1;
  OCR1A = controller::servo_pulse_ticks(controller::kServoUprightDeg) - 1;
  OCR1B = controller::servo_pulse_ticks(controller::kServoUprightDeg) - 1;
  // compare C (no pin) interrupts once per frame after both pulses have ended: the only
  // moment new pulse widths are written (see TIMER1_COMPC_vect)
  OCR1C = kServoLatchTicks;
  TIFR1 = 0xFF;
  TIMSK1 = _BV(OCIE1C);
  DDRB |= _BV(5) | _BV(6);
  // the timer stays stopped until signal_run(), so the servo frames start a fixed time
  // after the run LED whatever the start-up handshake took (the native model relies on it)
  TCCR1A = _BV(COM1A1) | _BV(COM1B1) | _BV(WGM11);
  TCCR1B = _BV(WGM13) | _BV(WGM12);

  // run LED off until the algorithm starts
  PORTB = static_cast<uint8_t>(PORTB & ~_BV(7));
  DDRB |= _BV(7);
  sei();
}

void MegaBoard::signal_run() {
  PORTB |= _BV(7);
  TCCR1B |= _BV(CS11);  // servo frames from now on
}

uint32_t MegaBoard::ping_echo_us(uint8_t sensor) {
  if (sensor >= controller::kNumSensors) return 0;
  // arm the edge capture for this sensor only
  cli();
  g_echo_sensor = sensor;
  g_echo_state = kWaitRise;
  EIFR = echo_int_mask(sensor);
  EIMSK = echo_int_mask(sensor);
  sei();

  // trigger pulse
  const uint8_t trig = _BV(sensor);
  PORTA |= trig;
  const uint32_t t0_us = clock_us();
  while (clock_us() - t0_us < kTriggerUs) {
  }
  PORTA = static_cast<uint8_t>(PORTA & ~trig);
  const uint32_t start_us = clock_us();

  wait_echo(start_us);

  cli();
  EIMSK = 0;
  g_echo_sensor = 0xFF;
  const uint8_t state = g_echo_state;
  const uint32_t rise = g_rise_ticks, fall = g_fall_ticks;
  sei();

  uint32_t echo_us = 0;
  if (state == kDone) {
    echo_us = (fall - rise + 1) / 2;
  } else if (state == kHigh) {
    echo_us = kEchoFallTimeoutUs;  // stuck high: report it as no echo
  }

  controller::telemetry::Frame f;
  f.type = controller::telemetry::Type::kPing;
  f.t_us = start_us;
  f.sensor = sensor;
  f.echo_us = controller::telemetry::echo_field(echo_us);
  link_.send(f);
  return echo_us;
}

void MegaBoard::set_wheels(const int8_t drive[controller::kNumWheels]) {
  uint8_t dirs = 0;
  uint8_t duty[controller::kNumWheels];
  for (uint8_t i = 0; i < controller::kNumWheels; ++i) {
    int16_t d = drive[i];
    d = controller::clamp_drive(d);
    if (d > 0) dirs |= _BV(2 * i);
    if (d < 0) dirs |= _BV(2 * i + 1);
    const uint16_t mag = static_cast<uint16_t>(d < 0 ? -d : d);
    // a stopped wheel is braked: both inputs low with the enable high
    duty[i] = d == 0 ? controller::kEnableDutyTop : controller::duty_from_drive(mag);
  }
  for (uint8_t i = 0; i < controller::kNumWheels; ++i) set_enable(i, duty[i]);
  // all six direction inputs in one write
  PORTC = static_cast<uint8_t>((PORTC & 0xC0) | dirs);

  controller::telemetry::Frame f;
  f.type = controller::telemetry::Type::kWheels;
  f.t_us = clock_us();
  for (uint8_t i = 0; i < controller::kNumWheels; ++i) f.drive[i] = drive[i];
  link_.send(f);
}

void MegaBoard::set_arm(controller::ArmPose pose) {
  const uint16_t a = controller::servo_pulse_ticks(pose.servo1_deg) - 1;
  const uint16_t b = controller::servo_pulse_ticks(pose.servo2_deg) - 1;
  cli();
  g_servo_ocr[0] = a;
  g_servo_ocr[1] = b;
  g_servo_pending = true;
  sei();

  controller::telemetry::Frame f;
  f.type = controller::telemetry::Type::kArm;
  f.t_us = clock_us();
  f.arm = pose;
  link_.send(f);
}

void MegaBoard::wait_ms(uint16_t ms) {
  const uint32_t start_us = clock_us();
  const uint32_t total_us = static_cast<uint32_t>(ms) * 1000UL;
  // sleep while the 1 ms Timer0 tick can still wake us in time, then spin to the microsecond
  constexpr uint32_t kSpinUs = 1100;
  while (total_us > kSpinUs && clock_us() - start_us < total_us - kSpinUs) {
    feed_watchdog();
    idle();
  }
  while (clock_us() - start_us < total_us) {
  }
}

void MegaBoard::report_state(controller::Phase phase, uint8_t sensor) {
  controller::telemetry::Frame f;
  f.type = controller::telemetry::Type::kState;
  f.t_us = clock_us();
  f.phase = phase;
  f.sensor = sensor;
  link_.send(f);
}

}  // namespace firmware
}  // namespace hribench

// echo edges: INTn of each sensor's echo pin (pins.h); sensor k uses INT kEchoInt[k]
ISR(INT4_vect) {
  hribench::firmware::detail::on_echo_edge(0, PINE & _BV(4));
}
ISR(INT5_vect) {
  hribench::firmware::detail::on_echo_edge(1, PINE & _BV(5));
}
ISR(INT3_vect) {
  hribench::firmware::detail::on_echo_edge(2, PIND & _BV(3));
}
ISR(INT2_vect) {
  hribench::firmware::detail::on_echo_edge(3, PIND & _BV(2));
}
ISR(INT1_vect) {
  hribench::firmware::detail::on_echo_edge(4, PIND & _BV(1));
}
ISR(INT0_vect) {
  hribench::firmware::detail::on_echo_edge(5, PIND & _BV(0));
}
// New servo pulse widths are written here, 3 ms into the frame, after both pulses ended.
// The hardware double-buffers OCR1x and takes them at the next frame start; writing only
// here makes that behaviour independent of the buffering (simavr updates them at once),
// so a pose always reaches the servos with the first pulse of the next frame.
ISR(TIMER1_COMPC_vect) {
  hribench::firmware::detail::on_servo_latch();
}
ISR(TIMER5_OVF_vect) {
  hribench::firmware::detail::on_clock_overflow();
}
