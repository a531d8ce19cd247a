// The robot's firmware: start-up handshake, then the chosen algorithm forever.
//
// At any reset (power-on, the RESET pin, a brown-out, the watchdog) the first code to run,
// early_start() in .init3, brakes the wheels, keeps the reset cause (MCUSR) and turns off
// the watchdog a watchdog reset leaves running. start() then enables the watchdog
// (kWatchdogMs), sends a Hello frame and waits up to kConfigTimeoutMs for a Config frame on
// UART0 (docs/fil.md, "Telemetry"). A valid one picks the algorithm and sets its declared
// parameters by id (the ones it leaves out keep their defaults); otherwise
// controller::telemetry::default_config() applies (arm-first, every parameter at its
// default). It then acknowledges the configuration, lights the run LED, reports Start and
// runs the algorithm. Opening the serial port resets an Arduino, so a host that wants
// another configuration reopens the port.
#include <Arduino.h>
#include <avr/wdt.h>

#include "hribench/controller/algorithm_set.h"
#include "hribench/controller/telemetry.h"
#include "hribench/firmware/mega_board.h"

namespace hribench {
namespace firmware {
namespace {

namespace tm = controller::telemetry;

// MCUSR as it was at reset, read before anything else runs. In .noinit: the C runtime's
// clearing of .bss comes after early_start() and would erase it.
uint8_t g_reset_cause __attribute__((section(".noinit")));

TelemetryLink g_link;
MegaBoard g_board(g_link);
controller::AlgorithmSet g_algorithms;
controller::Algorithm* g_algorithm = nullptr;

// waits for a Config frame until the timeout; true with `config` set when one came
bool receive_config(tm::Config* config) {
  tm::Decoder decoder;
  const uint32_t start_us = clock_us();
  while (clock_us() - start_us < static_cast<uint32_t>(tm::kConfigTimeoutMs) * 1000UL) {
    while (Serial.available() > 0) {
      tm::Frame f;
      if (decoder.feed(static_cast<uint8_t>(Serial.read()), &f) && f.type == tm::Type::kConfig) {
        *config = f.config;
        return true;
      }
    }
    feed_watchdog();
    idle();  // the UART receive interrupt or the 1 ms Timer0 tick wakes us
  }
  return false;
}

void start() {
  watchdog_begin();
  Serial.begin(tm::kBaud);
  g_board.begin();

  tm::Frame hello;
  hello.type = tm::Type::kHello;
  hello.protocol_version = tm::kProtocolVersion;
  hello.num_algorithms = controller::kNumAlgorithms;
  hello.config_timeout_ms = tm::kConfigTimeoutMs;
  hello.reset_cause = g_reset_cause;
  g_link.send(hello);

  tm::Config config;
  const bool from_host = receive_config(&config) && tm::valid_config(config);
  if (!from_host) config = tm::default_config();

  tm::Frame ack;
  ack.type = tm::Type::kConfigAck;
  ack.config = config;
  ack.config_from_host = from_host;
  g_link.send(ack);
  // let the ConfigAck leave before the run starts: with eight parameters it is 47 bytes,
  // and left in the 64-byte transmit buffer it left no room for begin()'s frames, which
  // were dropped (and the Dropped frame's cost then shifted the first pass). Draining it
  // here starts every run with an empty buffer, whatever the algorithm's parameter count;
  // the start-up lasts the ConfigAck's wire time longer (core::BootTiming::to_run_us)
  Serial.flush();

  g_board.signal_run();
  tm::Frame start;
  start.type = tm::Type::kStart;
  start.t_us = clock_us();
  g_link.send(start);

  g_algorithm = &g_algorithms.get(config.algorithm);
  g_algorithm->begin(g_board, config.params);
}

void step() {
  feed_watchdog();
  g_algorithm->loop(g_board);
  tm::Frame f;
  f.type = tm::Type::kLoop;
  f.t_us = clock_us();
  g_link.send(f);
}

}  // namespace

// The first code after any reset, before the C runtime sets up .data and .bss and runs the
// constructors (it has a stack and a zero register, nothing else): stop the wheels, so
// that a base driving when the part reset does not drive on through the start-up; keep
// the reset cause and clear it, which a watchdog reset requires before the watchdog can
// be turned off; then turn the watchdog off, as after a watchdog reset it stays on at its
// shortest period (16 ms) and would reset the part again during the config window.
extern "C" void hribench_early_start() __attribute__((naked, used, section(".init3")));
extern "C" void hribench_early_start() {
  stop_motors();
  g_reset_cause = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

}  // namespace firmware
}  // namespace hribench

void setup() {
  hribench::firmware::start();
}

void loop() {
  hribench::firmware::step();
}
