// The firmware's CPU time, measured: a scenario run natively and with the firmware in the
// loop, each side's telemetry frames stamped where the firmware reads its clock for them
// (core::NativeBoard::record_frames; FIL: the firmware's own timestamps). Between two
// consecutive frames of one loop pass, the FIL gap minus the native gap (each less the echo
// it waited for) is time the native model does not charge, or charges twice. simavr counts
// cycles exactly, so this is the firmware's cost to the microsecond (docs/timing.md, "What
// the firmware itself costs"); the test holds every algorithm's residuals near zero.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/controller/telemetry.h"
#include "hribench/core/algorithm_instances.h"
#include "hribench/core/native_board.h"
#include "hribench/core/robot_params.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"
#include "test_support.h"

namespace hribench::fil {
namespace {

namespace tm = controller::telemetry;
using Frames = std::vector<tm::Frame>;

// the frames of a native run, made as run_native makes the run (no faults)
Frames native_frames(const core::Scenario& s, const core::AlgorithmCosts& costs) {
  const sim::WorldModel model = s.world_model();
  core::WorldDriver world(s, model, false);
  core::NativeBoard board(world);
  Frames frames;
  board.record_frames(&frames);
  core::AlgorithmInstances algorithms;
  controller::Algorithm& a = algorithms.get(s.robot.algorithm);
  board.set_algorithm_costs(costs);
  a.begin(board, s.params());
  while (!world.finished()) {
    board.begin_pass();
    a.loop(board);
    board.end_pass();
  }
  return frames;
}

// the frames of the FIL run from its Start frame on, in world us (0 at the run LED)
Frames fil_frames(const core::Scenario& s) {
  Frames all;
  run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false, .frames = &all});
  Frames out;
  bool started = false;
  uint32_t start_us = 0;
  for (const tm::Frame& f : all) {
    if (f.type == tm::Type::kStart) {
      started = true;
      start_us = f.t_us;
      continue;
    }
    if (!started) continue;
    if (f.type != tm::Type::kPing && f.type != tm::Type::kWheels && f.type != tm::Type::kArm &&
        f.type != tm::Type::kState && f.type != tm::Type::kLoop) {
      continue;
    }
    tm::Frame g = f;
    g.t_us = f.t_us - start_us;
    out.push_back(g);
  }
  return out;
}

// a frame's kind as a segment names it: "ping" (a ping that heard nothing), "echo" (a ping
// that heard an echo: the firmware converts it to a range, FirmwareCosts::ping_finish_echo_us),
// "wheels", "arm", "state", "loop"
const char* kind(const tm::Frame& f) {
  switch (f.type) {
    case tm::Type::kPing:
      return f.echo_us == tm::kEchoNone ? "ping" : "echo";
    case tm::Type::kWheels:
      return "wheels";
    case tm::Type::kArm:
      return "arm";
    case tm::Type::kState:
      return "state";
    default:
      return "loop";
  }
}

// the passes of a run: frames up to and including each Loop frame
std::vector<Frames> passes(const Frames& frames) {
  std::vector<Frames> out(1);
  for (const tm::Frame& f : frames) {
    out.back().push_back(f);
    if (f.type == tm::Type::kLoop) out.emplace_back();
  }
  out.pop_back();  // the last pass the run cut short
  return out;
}

bool same_calls(const Frames& a, const Frames& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].type != b[i].type) return false;
    if (a[i].type == tm::Type::kPing && a[i].sensor != b[i].sensor) return false;
    if (a[i].type == tm::Type::kPing &&
        (a[i].echo_us == tm::kEchoNone) != (b[i].echo_us == tm::kEchoNone)) {
      return false;
    }
  }
  return true;
}

// the gap from frame i to the next (the next pass's first frame after a Loop frame), less
// the echo a Ping frame waited for
int64_t gap_us(const tm::Frame& a, const tm::Frame& b) {
  int64_t gap = static_cast<int64_t>(b.t_us) - static_cast<int64_t>(a.t_us);
  if (a.type == tm::Type::kPing && a.echo_us != tm::kEchoNone) gap -= a.echo_us;
  return gap;
}

struct Residuals {
  int passes = 0, matched = 0;
  // by segment: "ping>state", "loop>ping", ...
  std::map<std::string, std::vector<int64_t>> by_segment;
  // by the pass's calls ("idle": a sweep that found nobody and only reported it, else
  // "other"): each matched pass's residuals summed, from its first frame to the next
  // pass's, what the native clock falls behind (negative: ahead) over that pass
  std::map<std::string, std::vector<int64_t>> by_pass;
};

// "idle" for a pass of six pings and a report_state (a sweep that found nobody inside and
// had nothing to relax, the most common pass of a run), "other" for any other
std::string pass_kind(const Frames& pass) {
  if (pass.size() != 8) return "other";
  for (size_t i = 0; i < 6; ++i) {
    if (pass[i].type != tm::Type::kPing) return "other";
  }
  return pass[6].type == tm::Type::kState ? "idle" : "other";
}

// FIL gap minus native gap for every segment of every pass whose calls agree
Residuals residuals(const core::Scenario& s, const core::AlgorithmCosts& costs, const Frames& fil) {
  const std::vector<Frames> n = passes(native_frames(s, costs)), f = passes(fil);
  Residuals r;
  r.passes = static_cast<int>(std::min(n.size(), f.size()));
  for (int p = 0; p + 1 < r.passes; ++p) {
    if (!same_calls(n[p], f[p]) || n[p + 1].empty() || f[p + 1].empty()) continue;
    ++r.matched;
    int64_t pass_sum = 0;
    bool whole = true;
    for (size_t i = 0; i < n[p].size(); ++i) {
      const bool last = i + 1 == n[p].size();
      const tm::Frame& nb = last ? n[p + 1][0] : n[p][i + 1];
      const tm::Frame& fb = last ? f[p + 1][0] : f[p][i + 1];
      if (nb.type != fb.type) {
        whole = false;
        continue;
      }
      const std::string name = std::string(kind(n[p][i])) + ">" + kind(nb);
      const int64_t d = gap_us(f[p][i], fb) - gap_us(n[p][i], nb);
      r.by_segment[name].push_back(d);
      pass_sum += d;
    }
    if (whole) r.by_pass[pass_kind(n[p])].push_back(pass_sum);
  }
  return r;
}

double mean(const std::vector<int64_t>& v) {
  double sum = 0;
  for (int64_t x : v) sum += static_cast<double>(x);
  return sum / static_cast<double>(v.size());
}

// sample standard deviation, us (0 for fewer than two)
double spread(const std::vector<int64_t>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double sum = 0;
  for (int64_t x : v) sum += (static_cast<double>(x) - m) * (static_cast<double>(x) - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

void print_segment(const std::string& name, const std::vector<int64_t>& v) {
  std::printf("  %-14s n %5zu  mean %8.1f  sd %6.1f  min %6lld  max %6lld us\n", name.c_str(),
              v.size(), mean(v), spread(v),
              static_cast<long long>(*std::min_element(v.begin(), v.end())),
              static_cast<long long>(*std::max_element(v.begin(), v.end())));
}

void print(const std::string& title, const Residuals& r) {
  std::printf("%s: %d of %d passes with the same calls\n", title.c_str(), r.matched, r.passes);
  for (const auto& [name, v] : r.by_segment) print_segment(name, v);
  for (const auto& [name, v] : r.by_pass) print_segment("pass " + name, v);
}

core::Scenario scenario(const char* file, uint8_t algorithm) {
  core::Scenario s =
      core::load_scenario_file(std::string(HRIBENCH_SCENARIO_DIR "/") + file + ".yaml");
  core::switch_algorithm(s.robot, static_cast<controller::AlgorithmId>(algorithm));
  return s;
}

// the FIL frames of `file` under algorithm `a`, run once per test binary
const Frames& fil_frames_of(const char* file, uint8_t a) {
  static std::map<std::pair<std::string, uint8_t>, Frames> cache;
  const auto key = std::make_pair(std::string(file), a);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, fil_frames(scenario(file, a))).first;
  return it->second;
}

// the residuals of `file` under algorithm `a` with the shipped costs
Residuals shipped_residuals(const char* file, uint8_t a) {
  const core::Scenario s = scenario(file, a);
  return residuals(s, core::algorithm_costs(s.robot.algorithm, s.params()), fil_frames_of(file, a));
}

// The largest mean residual of a segment the model may leave, us: the per-call costs are
// means over the paper's algorithms, whose own segments sit up to 33 us either side
constexpr double kMaxMeanResidualUs = 50.0;

// The largest mean residual of a ping-to-ping segment, us, for each kind of ping on its own
// (no echo: ping_finish_us; an echo: ping_finish_echo_us). A ping runs ~70 times a
// 16 s run and its error adds up on the native clock: 7 us too many on a silent ping and 11
// too few on an echo left the clocks 2.3 ms apart at 16 s (docs/fil.md). The firmware's own
// spread is a few us (which interrupts fire meanwhile), so a mean holds to 3 us.
constexpr double kMaxPingResidualUs = 3.0;

TEST(FirmwareCosts, SilentAndEchoPingFinishesAreEachChargedWithinThreeMicroseconds) {
  // pooled over every algorithm and both scenarios, for the docs
  std::map<std::string, std::vector<int64_t>> pooled;
  for (const char* file : {"standing-person", "paper-s1"}) {
    for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
      const std::string title = std::string(file) + " " +
                                controller::algorithm_name(static_cast<controller::AlgorithmId>(a));
      SCOPED_TRACE(title);
      const Residuals r = shipped_residuals(file, a);
      for (const char* name : {"ping>ping", "echo>ping"}) {
        const auto it = r.by_segment.find(name);
        if (it == r.by_segment.end() || it->second.size() < 10) continue;
        EXPECT_LE(std::abs(mean(it->second)), kMaxPingResidualUs) << name;
        pooled[name].insert(pooled[name].end(), it->second.begin(), it->second.end());
      }
    }
  }
  std::printf("every algorithm, standing-person and paper-s1:\n");
  for (const auto& [name, v] : pooled) print_segment(name, v);
  // both kinds were measured, each on enough pings to mean something
  ASSERT_TRUE(pooled.count("ping>ping") && pooled.count("echo>ping"));
  EXPECT_GE(pooled.at("ping>ping").size(), 100u);
  EXPECT_GE(pooled.at("echo>ping").size(), 100u);
}

TEST(FirmwareCosts, EverySegmentOfEveryAlgorithmIsChargedWithinFiftyMicroseconds) {
  // each algorithm's segments pooled over both scenarios: what its mega_costs() are fitted to
  std::map<uint8_t, std::map<std::string, std::vector<int64_t>>> pooled;
  for (const char* file : {"standing-person", "paper-s1"}) {
    for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
      const core::Scenario s = scenario(file, a);
      const std::string title =
          std::string(file) + " " + controller::algorithm_name(s.robot.algorithm);
      SCOPED_TRACE(title);
      const Residuals r = shipped_residuals(file, a);
      print(title, r);  // the measurement itself, for docs/timing.md
      for (const auto& [name, v] : r.by_segment) {
        pooled[a][name].insert(pooled[a][name].end(), v.begin(), v.end());
      }
      for (const auto& [name, v] : r.by_pass) {
        pooled[a]["pass " + name].insert(pooled[a]["pass " + name].end(), v.begin(), v.end());
      }
      EXPECT_GE(r.matched, r.passes * 9 / 10);
      for (const auto& [name, v] : r.by_segment) {
        if (v.size() < 10) continue;
        EXPECT_LE(std::abs(mean(v)), kMaxMeanResidualUs) << name;
      }
    }
  }
  for (const auto& [a, segments] : pooled) {
    std::printf("%s, standing-person and paper-s1:\n",
                controller::algorithm_name(static_cast<controller::AlgorithmId>(a)));
    for (const auto& [name, v] : segments) print_segment(name, v);
  }
}

// The largest mean residual, us, of a segment that an algorithm's signed costs correct
// (AlgorithmCosts::silent_ping_us, echo_us, decide_*_us below 0): the model charges whole
// us, so a mean within 1 us is as close as a fit can get, and six such segments a pass keep
// the clock within a few hundred us over a run
constexpr double kMaxCorrectedResidualUs = 1.0;

// nearest-first's sweep and its report, pooled over both scenarios, with `costs`
std::map<std::string, std::vector<int64_t>> nearest_first_segments(
    const core::AlgorithmCosts& costs) {
  const auto a = static_cast<uint8_t>(test_support::algorithm_named("nearest-first"));
  std::map<std::string, std::vector<int64_t>> out;
  for (const char* file : {"standing-person", "paper-s1"}) {
    const Residuals r = residuals(scenario(file, a), costs, fil_frames_of(file, a));
    for (const auto& [name, v] : r.by_segment) {
      out[name].insert(out[name].end(), v.begin(), v.end());
    }
    for (const auto& [name, v] : r.by_pass) {
      out["pass " + name].insert(out["pass " + name].end(), v.begin(), v.end());
    }
  }
  return out;
}

TEST(FirmwareCosts, NearestFirstsSweepAndReportAreChargedWithinAMicrosecond) {
  // nearest-first's sweep stores each reading and goes on (the paper's loops compare it
  // with the threshold), and its report after the sweep comes sooner than the shared costs
  // charge: each within the bounds above, but 18 us an idle pass put the native clock 1.4
  // ms behind the firmware's at 16 s of paper-s1 with noise, and a ping read a person on
  // one side only (docs/fil.md, "Why nearest-first disagreed with noise")
  const auto a = test_support::algorithm_named("nearest-first");
  const std::map<std::string, std::vector<int64_t>> shipped =
      nearest_first_segments(core::algorithm_costs(a, controller::algorithm_defaults(a)));
  const std::map<std::string, std::vector<int64_t>> none =
      nearest_first_segments(core::AlgorithmCosts{});
  std::printf("nearest-first with its costs:\n");
  for (const auto& [name, v] : shipped) print_segment(name, v);
  std::printf("nearest-first without them:\n");
  for (const auto& [name, v] : none) print_segment(name, v);
  for (const char* name : {"ping>ping", "echo>ping", "ping>echo", "ping>state"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(shipped.count(name));
    ASSERT_GE(shipped.at(name).size(), 10u);
    EXPECT_LE(std::abs(mean(shipped.at(name))), kMaxCorrectedResidualUs);
  }
  // the idle pass, most of a run, is what drifts the clock: six corrected segments in it
  ASSERT_GE(shipped.at("pass idle").size(), 10u);
  EXPECT_LE(std::abs(mean(shipped.at("pass idle"))), 6 * kMaxCorrectedResidualUs);
  // without them the native board charges the silent pings and the report too long
  EXPECT_LT(mean(none.at("ping>ping")), -kMaxCorrectedResidualUs);
  EXPECT_LT(mean(none.at("ping>state")), -5.0);
  EXPECT_LT(mean(none.at("pass idle")), -6 * kMaxCorrectedResidualUs);
}

TEST(FirmwareCosts, WithoutAlgorithmCostsTheDecisionIsMissingNatively) {
  // what the measurement found before core::algorithm_costs: ssm's 0.25 ms between its
  // last ping and its next call, and potential-field's 0.6 ms
  for (const char* name : {"ssm", "potential-field"}) {
    const core::Scenario s =
        scenario("paper-s1", static_cast<uint8_t>(test_support::algorithm_named(name)));
    const Residuals r =
        residuals(s, core::AlgorithmCosts{},
                  fil_frames_of("paper-s1", static_cast<uint8_t>(s.robot.algorithm)));
    SCOPED_TRACE(name);
    // the sweep's last ping heard nothing ("ping") or an echo ("echo")
    std::vector<int64_t> decide;
    for (const char* segment : {"ping>wheels", "echo>wheels"}) {
      const auto it = r.by_segment.find(segment);
      if (it != r.by_segment.end())
        decide.insert(decide.end(), it->second.begin(), it->second.end());
    }
    ASSERT_FALSE(decide.empty());
    EXPECT_GT(mean(decide), 200.0);
  }
}

}  // namespace
}  // namespace hribench::fil
