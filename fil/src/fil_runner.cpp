#include "hribench/fil/fil_runner.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>

#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>

#include "hribench/controller/telemetry.h"
#include "hribench/firmware/pins.h"

namespace hribench::fil {
namespace {

namespace ctl = controller;
namespace tm = controller::telemetry;
namespace pins = firmware;

constexpr uint64_t kCyclesPerUs = kAvrHz / 1'000'000;
// the HC-SR04 ignores triggers shorter than this
constexpr uint64_t kMinTriggerCycles = 10 * kCyclesPerUs;
// pin changes closer together than this are one actuator command (set_wheels writes the
// enables, then all direction inputs at once)
constexpr uint64_t kMotorSettleCycles = 20 * kCyclesPerUs;
// a firmware-measured echo may differ from the model's by the latency of its edge
// interrupts: an edge that arrives while another ISR runs (Timer0's millis tick, the UART's
// transmit) waits for it; up to about 12 us is seen, a quarter of the module's 3 mm step
constexpr int kEchoToleranceUs = 20;
// the world is brought up to the AVR's time at least this often
constexpr uint64_t kLockstepCycles = 1000 * kCyclesPerUs;
// a firmware that has not lit its run LED by then is broken
constexpr uint64_t kBootLimitCycles = 5 * kAvrHz;
// servo pulses outside this range are glitches a servo ignores
constexpr uint64_t kMinServoPulseNs = 400'000, kMaxServoPulseNs = 2'600'000;
// ATmega2560 data-space addresses of the Timer4 registers (datasheet, register summary)
constexpr uint16_t kTccr4a = 0xA0;
constexpr uint16_t kOcr4[3] = {0xA8, 0xAA, 0xAC};
constexpr uint8_t kCom4x1[3] = {7, 5, 3};

// simavr logs through a global hook; keep it quiet unless asked
void quiet_logger(avr_t* /*avr*/, const int level, const char* format, va_list ap) {
  if (level <= LOG_ERROR && std::getenv("HRIBENCH_FIL_VERBOSE") != nullptr) {
    std::vfprintf(stderr, format, ap);
  }
}

// the default sleep hook calls usleep to pace the simulation in real time; we want speed
void no_sleep(avr_t* /*avr*/, avr_cycle_count_t /*how_long*/) {}

// simavr's ELF loader prints to stdout (and, through perror, to stderr): point the file
// descriptor at /dev/null while it runs; the harness reports failures itself
class FdSilencer {
 public:
  explicit FdSilencer(int fd) : fd_(fd) {
    std::fflush(nullptr);
    saved_ = ::dup(fd_);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
      ::dup2(null_fd, fd_);
      ::close(null_fd);
    }
  }
  ~FdSilencer() {
    std::fflush(nullptr);
    if (saved_ >= 0) {
      ::dup2(saved_, fd_);
      ::close(saved_);
    }
  }
  FdSilencer(const FdSilencer&) = delete;
  FdSilencer& operator=(const FdSilencer&) = delete;

 private:
  int fd_;
  int saved_ = -1;
};

// Throws unless `path` is a readable ELF file for the AVR (e_machine 83), so a wrong file
// gets a clear message instead of whatever simavr would make of it.
void check_avr_elf(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw FilError("firmware " + path + ": " + std::strerror(errno));
  }
  unsigned char header[20] = {};
  const size_t n = std::fread(header, 1, sizeof header, f);
  std::fclose(f);
  if (n < sizeof header || std::memcmp(header,
                                       "\x7f"
                                       "ELF",
                                       4) != 0) {
    throw FilError("firmware " + path + ": not an ELF file (give the .elf, not the .hex)");
  }
  constexpr unsigned kEmAvr = 83;
  if ((header[18] | (header[19] << 8)) != kEmAvr) {
    throw FilError("firmware " + path + ": an ELF for another processor, not the AVR");
  }
}

class Harness;

// identifies the pin a notification comes from
struct PinRef {
  Harness* harness = nullptr;
  int index = 0;
};

bool same_drive(const int8_t a[ctl::kNumWheels], const int8_t b[ctl::kNumWheels]) {
  return std::memcmp(a, b, ctl::kNumWheels) == 0;
}

bool same_pose(ctl::ArmPose a, ctl::ArmPose b) {
  return a.servo1_deg == b.servo1_deg && a.servo2_deg == b.servo2_deg;
}

class Harness {
 public:
  Harness(const core::Scenario& scenario, const std::string& elf_path, const FilOptions& options)
      : scenario_(scenario),
        options_(options),
        model_(scenario.world_model()),
        world_(scenario, model_, options.trace) {
    elf_path_ = elf_path;
    load(elf_path);
    attach();
  }

  ~Harness() {
    if (avr_ != nullptr) {
      avr_terminate(avr_);
      std::free(avr_);
    }
  }

  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  FilOutput run() {
    for (;;) {
      const int state = avr_run(avr_);
      // callbacks run inside simavr's C code: they record a failure rather than throw
      if (!error_.empty()) throw FilError(error_);
      if (state == cpu_Done || state == cpu_Crashed) {
        throw FilError("firmware " + std::string(state == cpu_Done ? "stopped" : "crashed") +
                       " at cycle " + std::to_string(avr_->cycle));
      }
      if (started_) {
        if (avr_->cycle >= end_cycle_) break;
      } else if (avr_->cycle > kBootLimitCycles) {
        throw FilError("firmware " + elf_path_ + " did not light its run LED (pin 13) within 5 s");
      }
    }
    FilOutput out;
    out.run = world_.finish(scenario_);
    out.run.runner = "fil";
    stats_.cycles = avr_->cycle;
    stats_.frames = decoder_.frames();
    stats_.rejected_frames = decoder_.rejected();
    out.stats = stats_;
    return out;
  }

 private:
  // --- set-up -------------------------------------------------------------------------

  void load(const std::string& elf_path) {
    avr_global_logger_set(&quiet_logger);
    auto fw = std::make_unique<elf_firmware_t>();
    std::memset(fw.get(), 0, sizeof(elf_firmware_t));
    check_avr_elf(elf_path);
    FdSilencer quiet_stdout(1), quiet_stderr(2);
    if (elf_read_firmware(elf_path.c_str(), fw.get()) != 0) {
      throw FilError("firmware " + elf_path + ": simavr cannot load this ELF");
    }
    // Arduino ELFs carry no .mmcu section: name the part and its clock here
    std::snprintf(fw->mmcu, sizeof fw->mmcu, "%s", "atmega2560");
    fw->frequency = static_cast<uint32_t>(kAvrHz);
    avr_ = avr_make_mcu_by_name(fw->mmcu);
    if (avr_ == nullptr) throw FilError("simavr has no atmega2560 core");
    avr_init(avr_);
    avr_load_firmware(avr_, fw.get());
    std::free(fw->flash);
    std::free(fw->eeprom);
    avr_->frequency = static_cast<uint32_t>(kAvrHz);
    avr_->sleep = &no_sleep;
    avr_->log = LOG_NONE;
  }

  avr_irq_t* port_irq(char port, uint8_t bit) {
    avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), bit);
    if (irq == nullptr) throw FilError(std::string("no IRQ for port ") + port);
    return irq;
  }

  void notify(const pins::PortBit& pin, avr_irq_notify_t fn, int index) {
    refs_.push_back(std::make_unique<PinRef>(PinRef{this, index}));
    avr_irq_register_notify(port_irq(pin.port, pin.bit), fn, refs_.back().get());
  }

  void attach() {
    // UART0: no stdio echo, no polling sleep; telemetry out, configuration in
    uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~static_cast<uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    uart_in_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            &Harness::on_uart_byte, this);

    for (int k = 0; k < ctl::kNumSensors; ++k) {
      notify(pins::kTriggerPins[k], &Harness::on_trigger_pin, k);
      echo_irq_[k] = port_irq(pins::kEchoPins[k].port, pins::kEchoPins[k].bit);
    }
    for (int m = 0; m < ctl::kNumWheels; ++m) {
      notify(pins::kMotorInA[m], &Harness::on_motor_pin, 3 * m);
      notify(pins::kMotorInB[m], &Harness::on_motor_pin, 3 * m + 1);
      notify(pins::kMotorEnable[m], &Harness::on_motor_pin, 3 * m + 2);
    }
    notify(pins::kServoPins[0], &Harness::on_servo_pin, 0);
    notify(pins::kServoPins[1], &Harness::on_servo_pin, 1);
    notify(pins::kRunLedPin, &Harness::on_run_led, 0);
  }

  // --- time ---------------------------------------------------------------------------

  // world time of the current AVR cycle: 0 at the run LED's rising edge
  int64_t world_us() const {
    return static_cast<int64_t>((avr_->cycle - start_cycle_) / kCyclesPerUs);
  }

  void catch_up() {
    if (started_) world_.advance_to(world_us());
  }

  static avr_cycle_count_t on_lockstep(avr_t* /*avr*/, avr_cycle_count_t when, void* param) {
    static_cast<Harness*>(param)->catch_up();
    return when + kLockstepCycles;
  }

  // --- run LED ------------------------------------------------------------------------

  static void on_run_led(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    Harness& h = *static_cast<PinRef*>(param)->harness;
    if (value == 0 || h.started_) return;
    h.started_ = true;
    h.start_cycle_ = h.avr_->cycle;
    h.stats_.boot_s = static_cast<double>(h.start_cycle_) / static_cast<double>(kAvrHz);
    h.end_cycle_ = h.start_cycle_ + static_cast<uint64_t>(h.world_.end_us()) * kCyclesPerUs;
    avr_cycle_timer_register(h.avr_, kLockstepCycles, &Harness::on_lockstep, &h);
    // whatever the pins already say is the command at t = 0
    h.apply_wheels();
    h.apply_arm();
  }

  // --- HC-SR04 ------------------------------------------------------------------------

  static void on_trigger_pin(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    const PinRef& ref = *static_cast<PinRef*>(param);
    ref.harness->trigger(ref.index, value != 0);
  }

  void trigger(int k, bool high) {
    if (high) {
      trigger_rise_[k] = avr_->cycle;
      return;
    }
    if (!started_ || world_.finished()) return;
    if (busy_ || avr_->cycle - trigger_rise_[k] < kMinTriggerCycles) {
      ++stats_.bad_triggers;
      return;
    }
    // the module fires at the trigger's falling edge: the world decides the echo now
    catch_up();
    ping_ = sim::ping(model_, world_.state(), k);
    world_.metrics().on_ping(ping_);
    ++stats_.pings;
    busy_ = true;
    ping_sensor_ = k;
    const auto burst_cycles =
        static_cast<uint64_t>(std::llround(model_.sonar.burst_s * static_cast<double>(kAvrHz)));
    avr_cycle_timer_register(avr_, burst_cycles, &Harness::on_echo_rise, this);
  }

  static avr_cycle_count_t on_echo_rise(avr_t* avr, avr_cycle_count_t /*when*/, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    avr_raise_irq(h.echo_irq_[h.ping_sensor_], 1);
    avr_cycle_timer_register(avr, static_cast<uint64_t>(h.ping_.echo_us) * kCyclesPerUs,
                             &Harness::on_echo_fall, param);
    return 0;
  }

  static avr_cycle_count_t on_echo_fall(avr_t* /*avr*/, avr_cycle_count_t /*when*/, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    avr_raise_irq(h.echo_irq_[h.ping_sensor_], 0);
    h.catch_up();
    h.world_.set_reading(h.ping_sensor_, h.ping_.range_m);
    h.model_echo_[h.ping_sensor_] = tm::echo_field(static_cast<uint32_t>(h.ping_.echo_us));
    h.busy_ = false;
    return 0;
  }

  // --- L293D --------------------------------------------------------------------------

  static void on_motor_pin(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    const PinRef& ref = *static_cast<PinRef*>(param);
    Harness& h = *ref.harness;
    h.motor_level_[ref.index] = value != 0;
    // registering again replaces the pending settle timer: one command per burst of changes
    avr_cycle_timer_register(h.avr_, kMotorSettleCycles, &Harness::on_motor_settled, &h);
  }

  static avr_cycle_count_t on_motor_settled(avr_t* /*avr*/, avr_cycle_count_t /*when*/,
                                            void* param) {
    static_cast<Harness*>(param)->apply_wheels();
    return 0;
  }

  // the wheel commands the L293D inputs stand for: direction from IN_a/IN_b, magnitude from
  // the enable (its PWM duty when Timer4 drives it, else its level)
  std::array<int8_t, ctl::kNumWheels> decode_wheels() const {
    std::array<int8_t, ctl::kNumWheels> drive{};
    const uint8_t tccr4a = avr_->data[kTccr4a];
    for (int m = 0; m < ctl::kNumWheels; ++m) {
      const bool a = motor_level_[3 * m], b = motor_level_[3 * m + 1];
      const int dir = (a && !b) ? 1 : (!a && b) ? -1 : 0;
      int magnitude = motor_level_[3 * m + 2] ? ctl::kFullDrive : 0;
      if (tccr4a & (1u << kCom4x1[m])) {
        const int ocr = avr_->data[kOcr4[m]];
        magnitude = (ocr * ctl::kFullDrive + pins::kEnablePwmTop / 2) / pins::kEnablePwmTop;
      }
      drive[m] = static_cast<int8_t>(dir * magnitude);
    }
    return drive;
  }

  void apply_wheels() {
    if (!started_) return;
    const auto drive = decode_wheels();
    if (same_drive(drive.data(), applied_drive_.data())) return;
    catch_up();
    applied_drive_ = drive;
    world_.command_wheels(drive.data());
  }

  // --- servos -------------------------------------------------------------------------

  static void on_servo_pin(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    const PinRef& ref = *static_cast<PinRef*>(param);
    ref.harness->servo_edge(ref.index, value != 0);
  }

  void servo_edge(int s, bool high) {
    if (high) {
      servo_rise_[s] = avr_->cycle;
      servo_high_[s] = true;
      return;
    }
    // a pulse is a rise and a fall seen while the servos are powered (after the run LED);
    // the boot code's pin set-up is not one
    if (!servo_high_[s]) return;
    servo_high_[s] = false;
    if (!started_ || servo_rise_[s] < start_cycle_) return;
    const uint64_t width_ns = (avr_->cycle - servo_rise_[s]) * 1000 / kCyclesPerUs;
    if (width_ns < kMinServoPulseNs || width_ns > kMaxServoPulseNs) {
      ++stats_.bad_servo_pulses;
      return;
    }
    servo_deg_[s] = ctl::servo_deg_from_pulse_ns(static_cast<uint32_t>(width_ns));
    servo_fell_[s] = true;
    // both pulses of a frame start together; act once both have ended
    if (servo_fell_[0] && servo_fell_[1]) {
      servo_fell_[0] = servo_fell_[1] = false;
      decoded_arm_ = {servo_deg_[0], servo_deg_[1]};
      apply_arm();
    }
  }

  void apply_arm() {
    if (!started_ || same_pose(decoded_arm_, applied_arm_)) return;
    catch_up();
    applied_arm_ = decoded_arm_;
    world_.command_arm(applied_arm_);
  }

  // --- UART0 --------------------------------------------------------------------------

  static void on_uart_byte(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    tm::Frame f;
    if (h.decoder_.feed(static_cast<uint8_t>(value & 0xFF), &f)) h.on_frame(f);
  }

  // world time of a firmware timestamp: the Start frame's time is world t = 0
  int64_t world_us_of(uint32_t t_us) const {
    return std::min<int64_t>(static_cast<int64_t>(static_cast<uint32_t>(t_us - fw_start_us_)),
                             world_.now_us());
  }

  void send_config() {
    tm::Frame f;
    f.type = tm::Type::kConfig;
    f.config.algorithm = scenario_.robot.algorithm;
    f.config.params = scenario_.params();
    sent_config_ = f.config;
    uint8_t buf[tm::kMaxFrame];
    const uint8_t n = tm::encode(f, buf);
    for (uint8_t i = 0; i < n; ++i) avr_raise_irq(uart_in_, buf[i]);
  }

  void on_frame(const tm::Frame& f) {
    switch (f.type) {
      case tm::Type::kHello:
        if (f.protocol_version != tm::kProtocolVersion) {
          fail("firmware speaks telemetry protocol " + std::to_string(f.protocol_version) +
               ", the host " + std::to_string(tm::kProtocolVersion));
        } else if (options_.send_config) {
          send_config();
        }
        break;
      case tm::Type::kConfigAck: {
        const tm::Config& c = f.config;
        stats_.config_from_host = f.config_from_host;
        stats_.config = c;
        const tm::Config want = options_.send_config ? sent_config_ : tm::Config();
        stats_.config_acked = f.config_from_host == options_.send_config &&
                              c.algorithm == want.algorithm &&
                              c.params.safe_distance_mm == want.params.safe_distance_mm &&
                              c.params.arm_hold_ms == want.params.arm_hold_ms &&
                              c.params.base_hold_ms == want.params.base_hold_ms &&
                              c.params.arm_mapping == want.params.arm_mapping;
        if (!stats_.config_acked) fail("firmware did not acknowledge the configuration sent");
        break;
      }
      case tm::Type::kStart:
        fw_start_us_ = f.t_us;
        last_loop_us_ = f.t_us;
        break;
      case tm::Type::kLoop:
        if (started_ && !world_.finished()) {
          world_.metrics().on_loop(static_cast<uint32_t>(f.t_us - last_loop_us_));
        }
        last_loop_us_ = f.t_us;
        break;
      case tm::Type::kPing: {
        const uint16_t model = model_echo_[f.sensor];
        const bool agree = (model == tm::kEchoNone || f.echo_us == tm::kEchoNone)
                               ? model == f.echo_us
                               : std::abs(int{model} - int{f.echo_us}) <= kEchoToleranceUs;
        if (!agree) ++stats_.ping_mismatches;
        break;
      }
      case tm::Type::kWheels:
        // a repeated command leaves the pins alone, but it is still the algorithm's answer
        // to an intrusion: tell the metrics, as a native run does. A repeat is a frame equal
        // to the previous one and to what the pins say (the pins carried every change)
        if (started_ && same_drive(f.drive, frame_drive_.data()) &&
            same_drive(f.drive, applied_drive_.data())) {
          world_.metrics().on_wheels(f.drive, world_us_of(f.t_us));
        }
        std::memcpy(frame_drive_.data(), f.drive, sizeof f.drive);
        break;
      case tm::Type::kArm:
        if (started_ && same_pose(f.arm, frame_arm_) && same_pose(f.arm, applied_arm_)) {
          world_.metrics().on_arm(f.arm, world_us_of(f.t_us));
        }
        frame_arm_ = f.arm;
        break;
      case tm::Type::kDropped:
        stats_.dropped_frames += f.dropped;
        break;
      default:
        break;
    }
  }

  // records the first failure seen inside a simavr callback; run() throws it
  void fail(const std::string& message) {
    if (error_.empty()) error_ = message;
  }

  const core::Scenario& scenario_;
  const FilOptions options_;
  std::string error_;
  std::string elf_path_;
  const sim::WorldModel model_;
  core::WorldDriver world_;
  avr_t* avr_ = nullptr;
  std::vector<std::unique_ptr<PinRef>> refs_;
  avr_irq_t* uart_in_ = nullptr;
  std::array<avr_irq_t*, ctl::kNumSensors> echo_irq_{};
  tm::Decoder decoder_;
  tm::Config sent_config_;
  FilStats stats_;

  bool started_ = false;
  uint64_t start_cycle_ = 0, end_cycle_ = 0;
  uint32_t fw_start_us_ = 0, last_loop_us_ = 0;

  std::array<uint64_t, ctl::kNumSensors> trigger_rise_{};
  std::array<uint16_t, ctl::kNumSensors> model_echo_{};
  bool busy_ = false;
  int ping_sensor_ = 0;
  sim::Ping ping_;

  std::array<bool, 3 * ctl::kNumWheels> motor_level_{};
  std::array<int8_t, ctl::kNumWheels> applied_drive_{};
  std::array<int8_t, ctl::kNumWheels> frame_drive_{};  // of the last Wheels frame

  std::array<uint64_t, 2> servo_rise_{};
  std::array<uint8_t, 2> servo_deg_{ctl::kServoUprightDeg, ctl::kServoUprightDeg};
  std::array<bool, 2> servo_fell_{};
  std::array<bool, 2> servo_high_{};  // a rise was seen and its fall not yet
  ctl::ArmPose decoded_arm_ = ctl::kArmUpright;
  ctl::ArmPose applied_arm_ = ctl::kArmUpright;
  ctl::ArmPose frame_arm_ = ctl::kArmUpright;  // of the last Arm frame
};

}  // namespace

FilOutput run_fil(const core::Scenario& scenario, const std::string& elf_path,
                  const FilOptions& options) {
  Harness harness(scenario, elf_path, options);
  return harness.run();
}

}  // namespace hribench::fil
