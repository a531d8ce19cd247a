#include "hribench/core/run_dir.h"
#include "hribench/io/files.h"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "hribench/core/faults_yaml.h"
#include "hribench/core/version.h"

namespace hribench::core {
namespace {

nlohmann::ordered_json nullable(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

const char* primitive_of(const int8_t drive[controller::kNumWheels]) {
  for (const auto& p : controller::kPrimitives) {
    bool same = true;
    for (int i = 0; i < controller::kNumWheels; ++i) {
      same = same && drive[i] == p.wheel[i] * controller::kFullDrive;
    }
    if (same) return p.name;
  }
  return nullptr;
}

}  // namespace

nlohmann::ordered_json summary_json(const RunOutput& run) {
  const Summary& s = run.summary;
  nlohmann::ordered_json j;
  j["scenario"] = run.scenario;
  j["algorithm"] = run.algorithm;
  j["seed"] = run.seed;
  j["duration_s"] = s.duration_s;
  j["min_clearance_m"] = s.min_clearance_m;
  j["min_arm_clearance_m"] = s.min_arm_clearance_m;
  j["contacts"] = s.contacts;
  j["contact_time_s"] = s.contact_time_s;
  j["first_contact_s"] = nullable(s.first_contact_s);
  j["time_unsafe_s"] = s.time_unsafe_s;
  j["reaction_latency_s"] = nullable(s.reaction_latency_s);
  j["max_reaction_latency_s"] = nullable(s.max_reaction_latency_s);
  j["unanswered_intrusions"] = s.unanswered_intrusions;
  j["arm_reactions"] = s.arm_reactions;
  j["base_moves"] = s.base_moves;
  j["base_travel_m"] = s.base_travel_m;
  j["pings"] = s.pings;
  j["missed_pings"] = s.missed_pings;
  j["obstacle_contacts"] = s.obstacle_contacts;
  j["version"] = kVersion;
  // beyond the contract
  j["runner"] = run.runner;
  j["safe_distance_m"] = run.safe_distance_m;
  // the algorithm's parameters as used, by name (docs/metrics.md)
  j["params"] = nlohmann::ordered_json::object();
  for (const auto& [name, value] : run.params) j["params"][name] = value;
  j["intrusions"] = s.intrusions;
  j["time_unsafe_at_rest_s"] = s.time_unsafe_at_rest_s;
  j["loops"] = s.loops;
  j["mean_loop_s"] = s.mean_loop_s;
  // social navigation (docs/metrics.md)
  j["robot_on_person_contacts"] = s.robot_on_person_contacts;
  j["person_on_robot_contacts"] = s.person_on_robot_contacts;
  j["intimate_space_time_pct"] = s.intimate_space_time_pct;
  j["personal_space_time_pct"] = s.personal_space_time_pct;
  j["social_space_time_pct"] = s.social_space_time_pct;
  j["danger_frequency"] = s.danger_frequency;
  j["min_time_to_collision_s"] = nullable(s.min_time_to_collision_s);
  j["path_length_m"] = s.path_length_m;
  j["time_not_moving_s"] = s.time_not_moving_s;
  j["avg_speed_mps"] = s.avg_speed_mps;  // one per person, in the scenario's order
  // speed and separation monitoring (docs/ssm.md)
  j["min_ssm_margin_m"] = s.min_ssm_margin_m;
  j["ssm_violation_time_s"] = s.ssm_violation_time_s;
  j["ssm_reaction_time_s"] = s.ssm_reaction_time_s;
  // the faults as given (defaults filled in; an open window end is null) and each one's
  // time in force
  nlohmann::ordered_json faults = nlohmann::ordered_json::array();
  for (size_t i = 0; i < run.faults.size(); ++i) {
    const FaultSpec& f = run.faults[i];
    nlohmann::ordered_json item;
    item["target"] = fault_target_text(f);
    item["type"] = fault_type_name(f.type);
    for (const auto& [key, value] : fault_parameters(f)) {
      item[key] =
          std::isinf(value) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(value);
    }
    item["active_s"] = i < run.fault_active_s.size() ? run.fault_active_s[i] : 0.0;
    faults.push_back(item);
  }
  j["faults"] = faults;
  return j;
}

std::string events_csv(const RunOutput& run) {
  std::string text = "t_s,actuator,command\n";
  auto out = std::back_inserter(text);
  for (const ActuatorEvent& e : run.events) {
    const double t_s = static_cast<double>(e.t_us) * 1e-6;
    if (e.kind == ActuatorEvent::Kind::kArm) {
      fmt::format_to(out, "{:.6f},arm,{}/{}\n", t_s, e.arm.servo1_deg, e.arm.servo2_deg);
    } else if (const char* name = primitive_of(e.drive)) {
      fmt::format_to(out, "{:.6f},base,{}\n", t_s, name);
    } else if (e.drive[0] == 0 && e.drive[1] == 0 && e.drive[2] == 0) {
      fmt::format_to(out, "{:.6f},base,stop\n", t_s);
    } else {
      fmt::format_to(out, "{:.6f},base,{}/{}/{}\n", t_s, e.drive[0], e.drive[1], e.drive[2]);
    }
  }
  return text;
}

std::string missed_pings_csv(const RunOutput& run) {
  std::string text = "t_s,sensor,person_m,reported_m\n";
  auto out = std::back_inserter(text);
  for (const MissedPing& p : run.missed_pings) {
    fmt::format_to(out, "{:.6f},{},{:.3f},", static_cast<double>(p.t_us) * 1e-6, p.sensor + 1,
                   p.person_range_m);
    if (p.reported_range_m) fmt::format_to(out, "{:.3f}", *p.reported_range_m);
    text += '\n';
  }
  return text;
}

void write_run_dir(const std::filesystem::path& dir, const RunOutput& run) {
  // DIR is replaced whole: refuse a folder that holds something other than a run
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec) && !std::filesystem::is_empty(dir, ec) &&
      !std::filesystem::exists(dir / "events.csv", ec)) {
    throw std::runtime_error(
        fmt::format("cannot write the run to {}: the folder holds files but no run (no "
                    "events.csv), and writing a run replaces the whole folder; choose another "
                    "--out",
                    dir.string()));
  }
  // every file into a staging folder, then the folder into place in one step: a reader
  // (or a killed process) sees the old run or the new one, never files of both
  io::StagedDir staged(dir);
  const std::filesystem::path& out = staged.path();
  if (!run.trace.empty()) {
    io::write_file_atomic(out / "trace.csv", trace_csv(run.trace, run.num_humans));
  }
  io::write_file_atomic(out / "events.csv", events_csv(run));
  io::write_file_atomic(out / "missed_pings.csv", missed_pings_csv(run));
  io::write_file_atomic(out / "summary.json", summary_json(run).dump(2) + "\n");
  staged.commit();
}

}  // namespace hribench::core
