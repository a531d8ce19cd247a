// The harness: the firmware on simavr with the peripheral models at its pins, in lockstep
// with the simulated world. The models (sonar_model.h, motor_driver_model.h,
// servo_model.h, uart_model.h) decide what the pins mean; this file wires them to simavr's
// pin notifications and timers and to the world.
#include "hribench/fil/fil_runner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include "avr_clock.h"
#include "elf_loader.h"
#include "hribench/controller/telemetry.h"
#include "hribench/core/mcu_fault.h"
#include "hribench/core/serial_fault.h"
#include "hribench/fil/pty_link.h"
#include "hribench/firmware/pins.h"
#include "motor_driver_model.h"
#include "servo_model.h"
#include "sonar_model.h"
#include "uart_model.h"

namespace hribench::fil {
namespace {

namespace ctl = controller;
namespace tm = controller::telemetry;
namespace pins = firmware;

using Drive = std::array<int8_t, ctl::kNumWheels>;

// the world is brought up to the AVR's time at least this often
constexpr uint64_t kLockstepCycles = 1000 * kCyclesPerUs;
// TCCR4A's data-space address: Timer4's compare output modes (the wheels' enables)
constexpr avr_io_addr_t kTccr4aAddr = 0xA0;
// a firmware that has not lit its run LED by then is broken
constexpr uint64_t kBootLimitCycles = 5 * kAvrHz;
// --pty: longest wait for a program to open the port, s
constexpr double kPtyOpenTimeoutS = 120.0;
// the ATmega2560's MCUSR in the data space (I/O 0x34)
constexpr uint16_t kMcusrAddr = 0x54;

class Harness;

// identifies the pin a notification comes from
struct PinRef {
  Harness* harness = nullptr;
  int index = 0;
};

bool same_drive(const int8_t a[ctl::kNumWheels], const int8_t b[ctl::kNumWheels]) {
  return std::equal(a, a + ctl::kNumWheels, b);
}

class Harness {
 public:
  Harness(const core::Scenario& scenario, const std::string& elf_path, const FilOptions& options)
      : scenario_(scenario),
        elf_path_(elf_path),
        model_(scenario.world_model()),
        world_(scenario, model_, options.trace),
        serial_(scenario.faults, world_.state()),
        uart_(options.send_config && options.pty == nullptr),
        pty_(options.pty),
        frames_(options.frames),
        avr_(load_avr_elf(elf_path, &hang_addr_)) {
    for (size_t i = 0; i < scenario.faults.size(); ++i) {
      const core::FaultSpec& f = scenario.faults[i];
      if (f.target != core::FaultTarget::kMcu) continue;
      mcu_events_.push_back({f.type == core::FaultType::kReset ? core::McuEvent::Kind::kReset
                                                               : core::McuEvent::Kind::kStall,
                             std::llround(f.at_s * 1e6), i, std::llround(f.for_ms * 1e3)});
    }
    std::stable_sort(mcu_events_.begin(), mcu_events_.end(),
                     [](const auto& a, const auto& b) { return a.t_us < b.t_us; });
    for (const auto& e : mcu_events_) {
      if (e.kind == core::McuEvent::Kind::kStall && hang_addr_ == 0) {
        throw FilError("firmware " + elf_path +
                       " has no fault hook hribench_fil_hang: it cannot be stalled");
      }
    }
    // the first start is a power-on
    avr_->data[kMcusrAddr] = tm::kResetPowerOn;
    attach();
  }

  // simavr frees the hooks of some IRQs only: take ours off before the part is freed, so
  // that a run leaves nothing behind (LeakSanitizer in the sanitizer pass)
  ~Harness() {
    for (const Hook& h : hooks_) avr_irq_unregister_notify(h.irq, h.fn, h.param);
  }

  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  FilOutput run() {
    // --pty: the AVR comes out of reset when a program opens the port, as a Mega does
    if (pty_ != nullptr && !pty_->wait_for_open(kPtyOpenTimeoutS)) {
      throw FilError("no program opened " + pty_->path() + " within " +
                     std::to_string(static_cast<int>(kPtyOpenTimeoutS)) + " s");
    }
    for (;;) {
      const int state = avr_run(avr_.get());
      // callbacks run inside simavr's C code: they record a failure rather than throw
      if (!error_.empty()) throw FilError(error_);
      // back at the reset vector: the watchdog (or a crash's jump to 0) reset the part
      if (avr_->pc == 0 && started_) on_reset(false);
      if (mcu_due_) on_mcu_event();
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
    stats_.frames = uart_.frames();
    stats_.rejected_frames = uart_.rejected();
    stats_.host_frames = host_decoder_.frames();
    stats_.host_rejected_frames = host_decoder_.rejected();
    out.stats = stats_;
    if (pty_ != nullptr) serve_pty_after_run();  // after the stats: they are the run's
    return out;
  }

 private:
  // --- set-up -------------------------------------------------------------------------

  avr_irq_t* port_irq(char port, uint8_t bit) {
    avr_irq_t* irq = avr_io_getirq(avr_.get(), AVR_IOCTL_IOPORT_GETIRQ(port), bit);
    if (irq == nullptr) throw FilError(std::string("no IRQ for port ") + port);
    return irq;
  }

  void hook(avr_irq_t* irq, avr_irq_notify_t fn, void* param) {
    avr_irq_register_notify(irq, fn, param);
    hooks_.push_back({irq, fn, param});
  }

  void notify(const pins::PortBit& pin, avr_irq_notify_t fn, int index) {
    refs_.push_back(std::make_unique<PinRef>(PinRef{this, index}));
    hook(port_irq(pin.port, pin.bit), fn, refs_.back().get());
    watched_.push_back(port_irq(pin.port, pin.bit));
  }

  void attach() {
    avr_t* avr = avr_.get();
    // UART0: no stdio echo, no polling sleep; telemetry out, configuration in
    uint32_t flags = 0;
    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~static_cast<uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    uart_in_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    hook(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), &Harness::on_uart_byte,
         this);

    for (int k = 0; k < ctl::kNumSensors; ++k) {
      notify(pins::kTriggerPins[k], &Harness::on_trigger_pin, k);
      echo_irq_[k] = port_irq(pins::kEchoPins[k].port, pins::kEchoPins[k].bit);
    }
    using M = MotorDriverModel;
    for (int m = 0; m < ctl::kNumWheels; ++m) {
      notify(pins::kMotorInA[m], &Harness::on_motor_pin, M::input_index(m, M::kInA));
      notify(pins::kMotorInB[m], &Harness::on_motor_pin, M::input_index(m, M::kInB));
      notify(pins::kMotorEnable[m], &Harness::on_motor_pin, M::input_index(m, M::kEnable));
    }
    // an enable taken off its PWM to a steady level (drive 0 or full: the firmware clears
    // its COM4x1 bit and sets the pin) changes no pin when the PWM output already stood at
    // that level, and the change went unseen until the next pin edge: watch the register
    avr_register_io_write(avr, kTccr4aAddr, &Harness::on_tccr4a_write, this);
    notify(pins::kServoPins[0], &Harness::on_servo_pin, 0);
    notify(pins::kServoPins[1], &Harness::on_servo_pin, 1);
    notify(pins::kRunLedPin, &Harness::on_run_led, 0);
    if (pty_ != nullptr)
      avr_cycle_timer_register(avr, kLockstepCycles, &Harness::on_pty_tick, this);
  }

  // --- mcu faults (core/mcu_fault.h) ---------------------------------------------------

  // wakes the run loop at the next mcu fault's cycle (a reset is done between
  // instructions, outside simavr's timer processing)
  void schedule_mcu_event() {
    if (!started_ || mcu_events_.empty()) return;
    const uint64_t at =
        start_cycle_ + static_cast<uint64_t>(mcu_events_.front().t_us) * kCyclesPerUs;
    const uint64_t now = avr_->cycle;
    avr_cycle_timer_register(avr_.get(), at > now ? at - now : 1, &Harness::on_mcu_timer, this);
  }

  static avr_cycle_count_t on_mcu_timer(avr_t* /*avr*/, avr_cycle_count_t /*when*/, void* param) {
    static_cast<Harness*>(param)->mcu_due_ = true;
    return 0;
  }

  void on_mcu_event() {
    mcu_due_ = false;
    if (mcu_events_.empty() || world_.finished()) return;
    const core::McuEvent e = mcu_events_.front();
    mcu_events_.pop_front();
    if (e.kind == core::McuEvent::Kind::kReset) {
      // a brown-out: the part resets now, and its MCUSR says so
      reset_fault_ = e.index;
      avr_reset(avr_.get());
      avr_->data[kMcusrAddr] = tm::kResetBrownOut;
      on_reset(true);
    } else {
      // a stall: the firmware spins in its fault hook until the hang ends (or the watchdog
      // resets it, which clears the hook with the rest of its RAM)
      stall_fault_ = e.index;
      avr_->data[hang_addr_] = 1;
      avr_cycle_timer_register(avr_.get(), static_cast<uint64_t>(e.stall_us) * kCyclesPerUs,
                               &Harness::on_stall_end, this);
      schedule_mcu_event();
    }
  }

  static avr_cycle_count_t on_stall_end(avr_t* avr, avr_cycle_count_t /*when*/, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    avr->data[h.hang_addr_] = 0;
    h.stall_fault_ = kNoFault;
    return 0;
  }

  // the part has just reset (every cycle timer is gone): the outputs drop, the models
  // forget what was under way, and the firmware boots again
  void on_reset(bool brown_out) {
    catch_up();
    if (!brown_out) reset_fault_ = stall_fault_;
    stall_fault_ = kNoFault;
    ++stats_.resets;
    // the pins are inputs now, read low: tell the models, and simavr's IRQs, whose last
    // values would otherwise hide the firmware's first writes of the same levels
    rebooting_ = true;
    servos_.power_on(avr_->cycle);  // a pulse the reset cut short is no pulse
    for (const avr_irq_t* irq : watched_) avr_raise_irq(const_cast<avr_irq_t*>(irq), 0);
    motors_ = MotorDriverModel();
    applied_drive_ = Drive{};
    world_.command_wheels(applied_drive_.data());
    if (sonar_.busy()) {
      avr_raise_irq(echo_irq_[sonar_.echo_sensor()], 0);
      sonar_.end_echo();
    }
    rebooting_ = true;
    boot_t_us_ = world_.now_us();
    serial_.start_boot(++boots_);
    if (reset_fault_ != kNoFault) {
      const double at_s = scenario_.faults[reset_fault_].at_s;
      world_.faults().set_window_us(reset_fault_, std::llround(at_s * 1e6),
                                    std::numeric_limits<int64_t>::max());
    }
    avr_cycle_timer_register(avr_.get(), kLockstepCycles, &Harness::on_lockstep, this);
    if (!up_line_.empty() || !down_line_.empty()) {
      avr_cycle_timer_register(avr_.get(), 1, &Harness::on_line_tick, this);
    }
    schedule_mcu_event();
  }

  // --- the serial line's faults (core/serial_fault.h) ----------------------------------

  // the run time a start-up byte is judged at: the boot's reset (0 for the first)
  int64_t serial_t_us() const {
    if (!started_) return 0;
    return rebooting_ ? boot_t_us_ : world_us();
  }

  // a byte on its way through the faulted line: dropped, handed on now, or queued
  void carry(core::SerialDirection dir, uint8_t byte) {
    std::optional<int64_t> delay_us = int64_t{0};
    if (!serial_.empty()) delay_us = serial_.carry(dir, serial_t_us());
    if (!delay_us) return;
    if (*delay_us == 0) {
      deliver(dir, byte);
      return;
    }
    auto& line = dir == core::SerialDirection::kUp ? up_line_ : down_line_;
    const uint64_t at = avr_->cycle + static_cast<uint64_t>(*delay_us) * kCyclesPerUs;
    line.push_back({at, byte});
    avr_cycle_timer_register(avr_.get(), at - avr_->cycle, &Harness::on_line_tick, this);
  }

  static avr_cycle_count_t on_line_tick(avr_t* avr, avr_cycle_count_t /*when*/, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    for (auto* line : {&h.up_line_, &h.down_line_}) {
      const auto dir =
          line == &h.up_line_ ? core::SerialDirection::kUp : core::SerialDirection::kDown;
      while (!line->empty() && line->front().first <= avr->cycle) {
        const uint8_t byte = line->front().second;
        line->pop_front();
        h.deliver(dir, byte);
      }
    }
    uint64_t next = std::numeric_limits<uint64_t>::max();
    if (!h.up_line_.empty()) next = h.up_line_.front().first;
    if (!h.down_line_.empty()) next = std::min(next, h.down_line_.front().first);
    // registering again replaces this timer: one pending wake-up for both lines
    if (next != std::numeric_limits<uint64_t>::max()) {
      avr_cycle_timer_register(avr, next > avr->cycle ? next - avr->cycle : 1,
                               &Harness::on_line_tick, param);
    }
    return 0;
  }

  void deliver(core::SerialDirection dir, uint8_t byte) {
    if (dir == core::SerialDirection::kDown) {
      avr_raise_irq(uart_in_, byte);
      return;
    }
    // the host's end: the pty's program, or the harness answering Hello with the Config
    if (pty_ != nullptr) pty_->send(byte);
    tm::Frame f;
    if (host_decoder_.feed(byte, &f) && f.type == tm::Type::kHello &&
        f.protocol_version == tm::kProtocolVersion && uart_.sends_config()) {
      send_config();
    }
  }

  // --- UART0 on a pty (pty_link.h) ----------------------------------------------------

  // bytes both ways once per lockstep period; real time until the run LED lights
  static avr_cycle_count_t on_pty_tick(avr_t* avr, avr_cycle_count_t when, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    const double avr_s = static_cast<double>(avr->cycle) / static_cast<double>(kAvrHz);
    for (const uint8_t byte : h.pty_->exchange(avr_s, !h.started_)) {
      h.carry(core::SerialDirection::kDown, byte);
    }
    return when + kLockstepCycles;
  }

  // the outputs are taken; the board keeps running (against a world that no longer moves)
  // until the program closes the port, so it reads every frame of the run
  void serve_pty_after_run() {
    pty_->end_of_run();
    while (!pty_->host_closed()) {
      const int state = avr_run(avr_.get());
      if (state == cpu_Done || state == cpu_Crashed) break;
    }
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
    if (value != 0 && h.rebooting_) h.on_restart();
    if (value == 0 || h.started_) return;
    h.started_ = true;
    h.start_cycle_ = h.avr_->cycle;
    h.servos_.power_on(h.start_cycle_);
    h.stats_.boot_s = static_cast<double>(h.start_cycle_) / static_cast<double>(kAvrHz);
    h.end_cycle_ = h.start_cycle_ + static_cast<uint64_t>(h.world_.end_us()) * kCyclesPerUs;
    avr_cycle_timer_register(h.avr_.get(), kLockstepCycles, &Harness::on_lockstep, &h);
    h.schedule_mcu_event();
    // whatever the pins already say is the command at t = 0
    h.apply_wheels();
    h.apply_arm();
  }

  // the run LED again after a reset: the algorithm starts again, the servo frames with it
  void on_restart() {
    catch_up();
    rebooting_ = false;
    led_world_us_ = world_.now_us();
    servos_.power_on(avr_->cycle);
    if (reset_fault_ != kNoFault) {
      const double at_s = scenario_.faults[reset_fault_].at_s;
      world_.faults().set_window_us(reset_fault_, std::llround(at_s * 1e6), led_world_us_);
    }
    reset_fault_ = kNoFault;
    apply_wheels();
  }

  // --- HC-SR04 ------------------------------------------------------------------------

  static void on_trigger_pin(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    const PinRef& ref = *static_cast<PinRef*>(param);
    ref.harness->trigger(ref.index, value != 0);
  }

  void trigger(int k, bool high) {
    if (high) {
      sonar_.trigger_rose(k, avr_->cycle);
      return;
    }
    if (!started_ || world_.finished() || rebooting_) return;
    if (!sonar_.fires(k, avr_->cycle)) {
      ++stats_.bad_triggers;
      return;
    }
    // the module fires at the trigger's falling edge: the world decides the echo now
    catch_up();
    ping_ = world_.ping(k);  // the world, then the sonar faults in force
    ++stats_.pings;
    const uint64_t rise_cycles = sonar_.start_echo(k, model_.sonar.burst_s, ping_.echo_us);
    avr_cycle_timer_register(avr_.get(), rise_cycles, &Harness::on_echo_rise, this);
  }

  static avr_cycle_count_t on_echo_rise(avr_t* avr, avr_cycle_count_t /*when*/, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    avr_raise_irq(h.echo_irq_[h.sonar_.echo_sensor()], 1);
    avr_cycle_timer_register(avr, h.sonar_.echo_high_cycles(), &Harness::on_echo_fall, param);
    return 0;
  }

  static avr_cycle_count_t on_echo_fall(avr_t* /*avr*/, avr_cycle_count_t /*when*/, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    const int k = h.sonar_.echo_sensor();
    avr_raise_irq(h.echo_irq_[k], 0);
    h.catch_up();
    h.world_.set_reading(k, h.ping_.range_m);
    h.sonar_.end_echo();
    return 0;
  }

  // --- L293D --------------------------------------------------------------------------

  static void on_motor_pin(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    const PinRef& ref = *static_cast<PinRef*>(param);
    Harness& h = *ref.harness;
    h.motors_.set_level(ref.index, value != 0);
    // registering again replaces the pending settle timer: one command per burst of changes
    avr_cycle_timer_register(h.avr_.get(), MotorDriverModel::kSettleCycles,
                             &Harness::on_motor_settled, &h);
  }

  static void on_tccr4a_write(avr_t* avr, avr_io_addr_t addr, uint8_t value, void* param) {
    avr->data[addr] = value;  // a write hook stores the value itself
    avr_cycle_timer_register(avr, MotorDriverModel::kSettleCycles, &Harness::on_motor_settled,
                             param);
  }

  static avr_cycle_count_t on_motor_settled(avr_t* /*avr*/, avr_cycle_count_t /*when*/,
                                            void* param) {
    static_cast<Harness*>(param)->apply_wheels();
    return 0;
  }

  void apply_wheels() {
    if (!started_) return;
    const Drive drive = motors_.drive(MotorDriverModel::read_timer4(avr_->data));
    if (drive == applied_drive_) return;
    catch_up();
    applied_drive_ = drive;
    world_.command_wheels(drive.data());
  }

  // --- servos -------------------------------------------------------------------------

  static void on_servo_pin(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    const PinRef& ref = *static_cast<PinRef*>(param);
    Harness& h = *ref.harness;
    switch (h.servos_.edge(ref.index, value != 0, h.avr_->cycle)) {
      case ServoModel::Edge::kBadPulse:
        ++h.stats_.bad_servo_pulses;
        break;
      case ServoModel::Edge::kPoseReady:
        h.apply_arm();
        break;
      case ServoModel::Edge::kNone:
        break;
    }
  }

  void apply_arm() {
    if (!started_ || servos_.pose() == applied_arm_) return;
    catch_up();
    applied_arm_ = servos_.pose();
    world_.command_arm(applied_arm_);
  }

  // --- UART0 --------------------------------------------------------------------------

  // every byte the firmware sends: the bench's own tap on the TX pin (before the line's
  // faults: the metrics see every frame) and, through the faulted line, the host
  static void on_uart_byte(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    Harness& h = *static_cast<Harness*>(param);
    const uint8_t byte = static_cast<uint8_t>(value & 0xFF);
    tm::Frame f;
    if (h.uart_.receive(byte, &f)) h.on_frame(f);
    h.carry(core::SerialDirection::kUp, byte);
  }

  // world time of a firmware timestamp: the Start frame's time is the run LED's world time
  int64_t world_us_of(uint32_t t_us) const {
    return std::min<int64_t>(
        fw_world_start_us_ + static_cast<int64_t>(static_cast<uint32_t>(t_us - fw_start_us_)),
        world_.now_us());
  }

  void send_config() {
    tm::Config config;
    config.algorithm = scenario_.robot.algorithm;
    config.params = scenario_.params();
    for (const uint8_t byte : uart_.config_frame(config)) {
      carry(core::SerialDirection::kDown, byte);
    }
  }

  void on_frame(const tm::Frame& f) {
    if (frames_ != nullptr) frames_->push_back(f);
    switch (f.type) {
      case tm::Type::kHello:
        if (f.protocol_version != tm::kProtocolVersion) {
          fail("firmware speaks telemetry protocol " + std::to_string(f.protocol_version) +
               ", the host " + std::to_string(tm::kProtocolVersion) +
               ": use the firmware ELF built with this hribench (build/firmware/mega2560/)");
        }
        stats_.reset_causes.push_back(f.reset_cause);
        break;
      case tm::Type::kConfigAck:
        stats_.config_from_host = f.config_from_host;
        stats_.config = f.config;
        stats_.config_acked = pty_ != nullptr ? pty_->acknowledges(f) : uart_.acknowledges(f);
        // over a faulted line the Config may never arrive: the defaults are then expected
        if (!stats_.config_acked && serial_.empty()) {
          fail("firmware did not acknowledge the configuration sent");
        }
        break;
      case tm::Type::kStart:
        fw_start_us_ = f.t_us;
        fw_world_start_us_ = led_world_us_;
        last_loop_us_ = f.t_us;
        break;
      case tm::Type::kLoop:
        if (started_ && !world_.finished()) {
          world_.metrics().on_loop(static_cast<uint32_t>(f.t_us - last_loop_us_));
        }
        last_loop_us_ = f.t_us;
        break;
      case tm::Type::kPing:
        if (!sonar_.agrees(f.sensor, f.echo_us)) ++stats_.ping_mismatches;
        if (const int error_us = sonar_.echo_error_us(f.sensor, f.echo_us); error_us >= 0) {
          ++stats_.echoes;
          if (error_us > 4) ++stats_.echoes_off;
        }
        break;
      case tm::Type::kWheels:
        // a repeated command leaves the pins alone, but it is still the algorithm's answer
        // to an intrusion: tell the metrics, as a native run does. A repeat is a frame equal
        // to the previous one and to what the pins say (the pins carried every change)
        if (started_ && same_drive(f.drive, frame_drive_.data()) &&
            same_drive(f.drive, applied_drive_.data())) {
          world_.metrics().on_wheels(f.drive, world_us_of(f.t_us));
        }
        std::copy(f.drive, f.drive + ctl::kNumWheels, frame_drive_.begin());
        break;
      case tm::Type::kArm:
        if (started_ && f.arm == frame_arm_ && f.arm == applied_arm_) {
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
  const std::string elf_path_;
  std::string error_;
  const sim::WorldModel model_;
  core::WorldDriver world_;
  core::SerialLink serial_;  // right after the world: its one draw comes first, as natively
  FilStats stats_;

  // the peripherals at the firmware's pins
  SonarModel sonar_;
  MotorDriverModel motors_;
  ServoModel servos_;
  UartModel uart_;
  PtyLink* pty_;                    // --pty: the host's end of UART0, or null
  std::vector<tm::Frame>* frames_;  // FilOptions::frames, or null

  std::vector<std::unique_ptr<PinRef>> refs_;
  struct Hook {
    avr_irq_t* irq;
    avr_irq_notify_t fn;
    void* param;
  };
  std::vector<Hook> hooks_;          // every notify hook registered, taken off by ~Harness
  std::vector<avr_irq_t*> watched_;  // the output pins the models watch
  avr_irq_t* uart_in_ = nullptr;
  std::array<avr_irq_t*, ctl::kNumSensors> echo_irq_{};

  bool started_ = false;
  uint64_t start_cycle_ = 0, end_cycle_ = 0;
  uint32_t fw_start_us_ = 0, last_loop_us_ = 0;
  int64_t fw_world_start_us_ = 0;  // world time of the last Start frame's run LED

  // mcu faults: the events to come, the reboot under way, the fault hook's address
  static constexpr size_t kNoFault = std::numeric_limits<size_t>::max();
  std::deque<core::McuEvent> mcu_events_;
  bool mcu_due_ = false;
  bool rebooting_ = false;
  int boots_ = 0;
  int64_t boot_t_us_ = 0;     // world time of the last reset
  int64_t led_world_us_ = 0;  // world time of the last run LED
  size_t reset_fault_ = kNoFault, stall_fault_ = kNoFault;
  uint16_t hang_addr_ = 0;

  // the serial line's faults: the host's decoder behind it, bytes under way (cycle, byte)
  tm::Decoder host_decoder_;
  std::deque<std::pair<uint64_t, uint8_t>> up_line_, down_line_;

  sim::Ping ping_;  // of the echo under way
  Drive applied_drive_{};
  Drive frame_drive_{};  // of the last Wheels frame
  ctl::ArmPose applied_arm_ = ctl::kArmUpright;
  ctl::ArmPose frame_arm_ = ctl::kArmUpright;  // of the last Arm frame

  // last, so it is made after and freed before everything its callbacks use
  AvrPtr avr_;
};

}  // namespace

FilOutput run_fil(const core::Scenario& scenario, const std::string& elf_path,
                  const FilOptions& options) {
  Harness harness(scenario, elf_path, options);
  return harness.run();
}

}  // namespace hribench::fil
