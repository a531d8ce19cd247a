// The robot's firmware: start-up handshake, then the chosen algorithm forever.
//
// At reset the firmware sends a Hello frame and waits up to kConfigTimeoutMs for a Config
// frame on UART0 (docs/fil.md, "Telemetry"). A valid one picks the algorithm and sets its
// declared parameters by id (the ones it leaves out keep their defaults); otherwise
// controller::telemetry::default_config() applies (arm-first, every parameter at its default). It
// then acknowledges the configuration, lights the run LED, reports Start and runs the algorithm.
// Opening the serial port resets an Arduino, so a host that wants another configuration reopens the
// port.
#include <Arduino.h>

#include "hribench/controller/algorithms.h"
#include "hribench/controller/telemetry.h"
#include "hribench/firmware/mega_board.h"

namespace hribench {
namespace firmware {
namespace {

namespace tm = controller::telemetry;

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
    idle();  // the UART receive interrupt or the 1 ms Timer0 tick wakes us
  }
  return false;
}

void start() {
  Serial.begin(tm::kBaud);
  g_board.begin();

  tm::Frame hello;
  hello.type = tm::Type::kHello;
  hello.protocol_version = tm::kProtocolVersion;
  hello.num_algorithms = controller::kNumAlgorithms;
  hello.config_timeout_ms = tm::kConfigTimeoutMs;
  g_link.send(hello);

  tm::Config config;
  const bool from_host = receive_config(&config) && tm::valid_config(config);
  if (!from_host) config = tm::default_config();

  tm::Frame ack;
  ack.type = tm::Type::kConfigAck;
  ack.config = config;
  ack.config_from_host = from_host;
  g_link.send(ack);

  g_board.signal_run();
  tm::Frame start;
  start.type = tm::Type::kStart;
  start.t_us = clock_us();
  g_link.send(start);

  g_algorithm = &g_algorithms.get(config.algorithm);
  g_algorithm->begin(g_board, config.params);
}

void step() {
  g_algorithm->loop(g_board);
  tm::Frame f;
  f.type = tm::Type::kLoop;
  f.t_us = clock_us();
  g_link.send(f);
}

}  // namespace
}  // namespace firmware
}  // namespace hribench

void setup() {
  hribench::firmware::start();
}

void loop() {
  hribench::firmware::step();
}
