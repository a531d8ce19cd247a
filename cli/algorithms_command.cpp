// hribench algorithms [--json]
//
// Lists every algorithm of the build with what it drives (threshold or continuous commands,
// Algorithm::continuous_drive) and its declared parameters (controller/params.h): name,
// unit, default, valid range and description, the same table scenario files
// (robot.params.NAME), --param, sweeps and the firmware's Config frame read.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hribench/controller/algorithms.h"
#include "hribench/core/robot_params.h"

namespace hribench::cli {
namespace {

/// "threshold" (each wheel 0 or full drive) or "continuous" (any drive): what `id` declares.
const char* drives_text(controller::AlgorithmId id) {
  return controller::algorithm_continuous(id) ? "continuous" : "threshold";
}

struct AlgorithmsArgs {
  bool json = false;
};

/// "[20, 4000] mm" or "geometric | paper".
std::string range_text(const core::ParamInfo& p) {
  if (!p.choices.empty()) return fmt::format("{}", fmt::join(p.choices, " | "));
  return fmt::format("[{}, {}]{}{}", p.min_value, p.max_value, p.unit.empty() ? "" : " ", p.unit);
}

/// Widths of the name, default and range columns: the longest of each over every
/// algorithm, so that the columns line up through the whole listing.
struct ColumnWidths {
  size_t name = 0, value = 0, range = 0;
};

ColumnWidths column_widths() {
  ColumnWidths w;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    for (const auto& p : core::algorithm_param_info(static_cast<controller::AlgorithmId>(i))) {
      w.name = std::max(w.name, p.name.size());
      w.value = std::max(w.value, core::param_value_text(p, p.default_value).size());
      w.range = std::max(w.range, range_text(p).size());
    }
  }
  return w;
}

std::string listing_text() {
  const ColumnWidths w = column_widths();
  std::string out;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    const auto id = static_cast<controller::AlgorithmId>(i);
    out += fmt::format("{}: {}\n", controller::algorithm_name(id),
                       controller::algorithm_description(id));
    out += fmt::format("  drives: {}\n", drives_text(id));
    const auto params = core::algorithm_param_info(id);
    if (params.empty()) out += "  (no parameters)\n";
    for (const auto& p : params) {
      out += fmt::format("  {:<{}}  default {:<{}}  {:<{}}  {}\n", p.name, w.name,
                         core::param_value_text(p, p.default_value), w.value, range_text(p),
                         w.range, p.description);
    }
  }
  out +=
      "Set them with robot.params.NAME in a scenario, --param NAME=VALUE, or vary "
      "robot.params.NAME in a sweep.\n";
  return out;
}

nlohmann::ordered_json listing_json() {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    const auto id = static_cast<controller::AlgorithmId>(i);
    nlohmann::ordered_json a;
    a["name"] = controller::algorithm_name(id);
    a["description"] = controller::algorithm_description(id);
    a["drives"] = drives_text(id);
    a["params"] = nlohmann::ordered_json::array();
    for (const auto& p : core::algorithm_param_info(id)) {
      nlohmann::ordered_json j;
      j["name"] = p.name;
      j["unit"] = p.unit;
      j["default"] = p.default_value;
      j["min"] = p.min_value;
      j["max"] = p.max_value;
      if (!p.choices.empty()) j["choices"] = p.choices;  // names of min..max
      j["description"] = p.description;
      a["params"].push_back(j);
    }
    all.push_back(a);
  }
  return all;
}

void add_algorithms_command(CLI::App& app) {
  auto args = std::make_shared<AlgorithmsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "algorithms",
      "List the algorithms, what they drive and their parameters (name, unit, default, range)");
  cmd->add_flag("--json", args->json, "Print JSON: a list of {name, description, drives, params}");
  cmd->callback([args] {
    const std::string text = args->json ? listing_json().dump(2) + "\n" : listing_text();
    std::fputs(text.c_str(), stdout);
  });
}

const CommandRegistration kRegistration{8, add_algorithms_command};

}  // namespace
}  // namespace hribench::cli
