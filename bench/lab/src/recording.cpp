#include "hribench/lab/recording.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "hribench/controller/algorithms.h"
#include "hribench/core/run_dir.h"
#include "hribench/sim/sonar.h"

namespace hribench::lab {

namespace ctl = controller;
namespace tm = controller::telemetry;

const char* stop_name(StopReason reason) {
  switch (reason) {
    case StopReason::kDuration:
      return "duration";
    case StopReason::kInterrupted:
      return "interrupted";
    case StopReason::kVanished:
      return "port vanished";
    case StopReason::kRobotReset:
      return "robot reset";
  }
  return "duration";
}

std::optional<StopReason> find_stop(const std::string& name) {
  for (const StopReason r : {StopReason::kDuration, StopReason::kInterrupted, StopReason::kVanished,
                             StopReason::kRobotReset}) {
    if (name == stop_name(r)) return r;
  }
  return std::nullopt;
}

namespace {

// One thing that happened on the robot, at its clock's time since Start. The reading a ping
// gives is logged when its echo ended, as a simulated run logs it.
struct Reading {
  int sensor;
  std::optional<double> range_m;
};
struct Pinged {
  int sensor;
  std::optional<double> range_m;
};
struct Wheels {
  std::array<int8_t, ctl::kNumWheels> drive;
};
struct Arm {
  ctl::ArmPose pose;
};
struct Loop {
  int64_t duration_us;
};
struct Happening {
  int64_t t_us;
  std::variant<Reading, Pinged, Wheels, Arm, Loop> what;
};

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// trace.csv's name of a phase (controller/board.h)
const char* phase_name(ctl::Phase phase) {
  switch (phase) {
    case ctl::Phase::kIdle:
      return "idle";
    case ctl::Phase::kSensing:
      return "sensing";
    case ctl::Phase::kArmHold:
      return "arm-hold";
    case ctl::Phase::kBaseHold:
      return "base-hold";
  }
  return "";
}

}  // namespace

std::vector<std::string> row_phases(const std::vector<PhaseChange>& changes,
                                    const std::vector<core::TraceRow>& rows) {
  std::vector<std::string> out;
  out.reserve(rows.size());
  size_t next = 0;
  const char* in_force = "";
  for (const core::TraceRow& row : rows) {
    while (next < changes.size() && changes[next].t_us <= row.t_us) {
      in_force = phase_name(changes[next++].phase);
    }
    out.emplace_back(in_force);
  }
  return out;
}

std::string recorded_trace_csv(const RecordedRun& run) {
  // core::trace_csv's lines, each with the phase appended as the last column
  const std::string plain = core::trace_csv(run.run.trace, run.run.num_humans);
  std::string text;
  text.reserve(plain.size() + 12 * (run.phase.size() + 1));
  size_t line = 0, at = 0;
  while (at < plain.size()) {
    const size_t end = plain.find('\n', at);
    text.append(plain, at, end - at);
    text += ',';
    text += line == 0 ? std::string("phase") : run.phase.at(line - 1);
    text += '\n';
    at = end + 1;
    ++line;
  }
  return text;
}

namespace {

// the world the commands drive: the scenario's platform and sensors; the tracked people
// and the scenario's obstacles when there is a track, nobody and nothing otherwise
sim::WorldModel recording_world(const RecordingSettings& s) {
  sim::WorldModel m = s.scenario.world_model();
  m.humans.clear();
  if (!s.track) {
    m.obstacles.clear();
    return m;
  }
  for (size_t i = 0; i < s.track->people.size(); ++i) {
    // a tracked person has the body of the scenario's person with the same number
    const double radius_m = s.scenario.humans.at(i).radius_m;
    m.humans.emplace_back(human_spec(s.track->people[i], radius_m));
  }
  return m;
}

}  // namespace

RecordedRun decode_recording(const std::string& bytes, const RecordingSettings& settings) {
  const core::Scenario& scenario = settings.scenario;
  if (settings.track && settings.track->people.size() > scenario.humans.size()) {
    throw RecordingError(fmt::format(
        "{}: {} people tracked, the scenario {} has {} (a tracked person takes the radius of "
        "the scenario's person with the same number)",
        settings.track->source, settings.track->people.size(), scenario.name,
        scenario.humans.size()));
  }
  RecordedRun out;
  out.stop = settings.stop;

  // the frames
  FrameStream stream;
  std::vector<tm::Frame> frames;
  stream.feed(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), &frames);
  out.stats.counts = stream.counts();

  // the handshake: Hello, ConfigAck, Start
  size_t i = 0;
  bool hello = false;
  // (a Start before any Hello is from before the reset: the recorder does not take it)
  for (; i < frames.size() && !(hello && frames[i].type == tm::Type::kStart); ++i) {
    const tm::Frame& f = frames[i];
    if (f.type == tm::Type::kHello) {
      hello = true;
      out.stats.protocol_version = f.protocol_version;
      out.stats.reset_causes.push_back(f.reset_cause);
      if (f.protocol_version != tm::kProtocolVersion) {
        throw RecordingError(fmt::format(
            "the robot speaks telemetry protocol {}, this hribench {}: flash this build's "
            "firmware (hribench flash)",
            f.protocol_version, tm::kProtocolVersion));
      }
    } else if (f.type == tm::Type::kConfigAck) {
      out.stats.config_acked = true;
      out.stats.config_from_host = f.config_from_host;
      out.stats.config = f.config;
    }
  }
  if (!hello) {
    throw RecordingError(fmt::format(
        "no Hello frame in {} bytes: not the hribench firmware, or the recording began after "
        "the robot's reset",
        bytes.size()));
  }
  if (i == frames.size()) {
    throw RecordingError("no Start frame after Hello: the robot never started its algorithm");
  }
  const uint32_t start_us = frames[i].t_us;
  const int64_t duration_us = std::llround(settings.duration_s * 1e6);

  // what happened after Start, on the robot's clock
  const double c_mps = sim::speed_of_sound_mps(scenario.sensors.temperature_c);
  const int64_t burst_us = std::llround(scenario.sensors.burst_s * 1e6);
  std::vector<Happening> happened;
  std::vector<PhaseChange> phases;  // in frame order, which is the robot's time order
  int64_t last_us = 0, last_loop_us = 0;
  for (++i; i < frames.size(); ++i) {
    const tm::Frame& f = frames[i];
    if (f.type == tm::Type::kHello) {
      out.stop = StopReason::kRobotReset;
      out.stats.reset_causes.push_back(f.reset_cause);
      break;
    }
    if (!has_time(f.type)) continue;
    const int64_t t_us = static_cast<uint32_t>(f.t_us - start_us);
    if (t_us > duration_us) {
      last_us = duration_us;
      break;
    }
    last_us = std::max(last_us, t_us);
    switch (f.type) {
      case tm::Type::kPing: {
        std::optional<double> range_m;
        int64_t echo_us = 0;
        if (f.echo_us != tm::kEchoNone) {
          echo_us = f.echo_us;
          range_m = f.echo_us * 1e-6 * c_mps / 2.0;
        }
        happened.push_back({t_us, Pinged{f.sensor, range_m}});
        happened.push_back({t_us + burst_us + echo_us, Reading{f.sensor, range_m}});
        break;
      }
      case tm::Type::kWheels: {
        Wheels w;
        std::copy(f.drive, f.drive + ctl::kNumWheels, w.drive.begin());
        happened.push_back({t_us, w});
        break;
      }
      case tm::Type::kArm:
        happened.push_back({t_us, Arm{f.arm}});
        break;
      case tm::Type::kLoop:
        happened.push_back({t_us, Loop{t_us - last_loop_us}});
        last_loop_us = t_us;
        break;
      case tm::Type::kState:
        phases.push_back({t_us, f.phase});
        break;
      default:
        break;
    }
  }
  // echoes end after their ping's frame time: keep time order, ties in frame order
  std::stable_sort(happened.begin(), happened.end(),
                   [](const Happening& a, const Happening& b) { return a.t_us < b.t_us; });

  // the world, driven as a board drives it
  core::Scenario run_scenario = scenario;
  run_scenario.duration_s = static_cast<double>(last_us) * 1e-6;
  const sim::WorldModel model = recording_world(settings);
  core::WorldDriver world(run_scenario, model, true);
  const std::optional<TrackedBody>& robot =
      settings.track ? settings.track->robot : std::optional<TrackedBody>();
  // a tracked robot is put where the track says at every physics step (its heading stays
  // dead-reckoned: a track has none)
  auto advance_to = [&](int64_t t_us) {
    if (!robot) {
      world.advance_to(t_us);
      return;
    }
    const int64_t step_us = std::max<int64_t>(1, std::llround(model.max_step_s * 1e6));
    while (world.now_us() < t_us && !world.finished()) {
      world.state().position = robot->position_at(static_cast<double>(world.now_us()) * 1e-6);
      world.advance_to(std::min(t_us, world.now_us() + step_us));
    }
  };
  for (const Happening& h : happened) {
    advance_to(h.t_us);
    if (const auto* r = std::get_if<Reading>(&h.what)) {
      world.set_reading(r->sensor, r->range_m);
    } else if (const auto* p = std::get_if<Pinged>(&h.what)) {
      // who was in the beam: the tracked people, as a simulated ping sees them
      sim::Ping ping = sim::ping(model, world.state(), p->sensor);
      ping.range_m = p->range_m;
      world.metrics().on_ping(ping, p->sensor, world.now_us());
    } else if (const auto* w = std::get_if<Wheels>(&h.what)) {
      world.command_wheels(w->drive.data());
    } else if (const auto* a = std::get_if<Arm>(&h.what)) {
      world.command_arm(a->pose);
    } else if (const auto* l = std::get_if<Loop>(&h.what)) {
      // a pass that ends with the run is not counted, as in a simulated run
      if (h.t_us < last_us) world.metrics().on_loop(l->duration_us);
    }
  }
  advance_to(last_us);
  if (robot) world.state().position = robot->position_at(static_cast<double>(last_us) * 1e-6);
  out.run = world.finish(run_scenario);
  out.run.runner = "robot";
  out.run.algorithm = ctl::algorithm_name(out.stats.config_acked ? out.stats.config.algorithm
                                                                 : scenario.robot.algorithm);
  out.tracked_people = settings.track.has_value();
  out.tracked_robot = robot.has_value();
  out.phase = row_phases(phases, out.run.trace);

  // without a track nobody's position is known: the scenario's people columns stay empty
  if (!out.tracked_people) {
    out.run.num_humans = scenario.humans.size();
    for (core::TraceRow& row : out.run.trace) {
      row.clearance_m = kNan;
      row.arm_clearance_m = kNan;
      row.people_m.assign(scenario.humans.size(), sim::Vec2(kNan, kNan));
    }
  }
  return out;
}

nlohmann::ordered_json recorded_summary_json(const RecordedRun& run) {
  nlohmann::ordered_json j = core::summary_json(run.run);
  if (!run.tracked_people) {
    for (const char* key :
         {"min_clearance_m", "min_arm_clearance_m", "contacts", "contact_time_s", "first_contact_s",
          "time_unsafe_s", "reaction_latency_s", "max_reaction_latency_s", "unanswered_intrusions",
          "missed_pings", "obstacle_contacts", "intrusions", "time_unsafe_at_rest_s"}) {
      j[key] = nullptr;
    }
  }
  j["pose"] = run.tracked_robot ? "tracked" : "dead-reckoned";
  j["people"] = run.tracked_people ? "tracked" : "unknown";
  j["stopped"] = stop_name(run.stop);
  const StreamCounts& c = run.stats.counts;
  j["frames"] = c.frames;
  j["bad_frames"] = c.bad_frames;
  j["skipped_bytes"] = c.skipped_bytes;
  j["dropped_frames"] = c.dropped_frames;
  j["time_gaps"] = c.time_gaps;
  j["config_from_host"] = run.stats.config_from_host;
  // why the robot started (and, when a reset ended the recording, why it reset)
  j["reset_causes"] = nlohmann::json::array();
  for (const uint8_t cause : run.stats.reset_causes) {
    j["reset_causes"].push_back(tm::reset_cause_name(cause));
  }
  return j;
}

void write_recorded_run_dir(const std::filesystem::path& dir, const RecordedRun& run) {
  std::filesystem::create_directories(dir);
  if (!run.run.trace.empty()) {
    io::write_file_atomic(dir / "trace.csv", recorded_trace_csv(run));
  }
  io::write_file_atomic(dir / "events.csv", core::events_csv(run.run));
  io::write_file_atomic(dir / "missed_pings.csv", core::missed_pings_csv(run.run));
  // summary.json last: a directory that has it has every other file of the run
  io::write_file_atomic(dir / "summary.json", recorded_summary_json(run).dump(2) + "\n");
}

}  // namespace hribench::lab
