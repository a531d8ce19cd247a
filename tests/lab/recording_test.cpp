// Decoding recordings: the handshake, the dead-reckoned pose, readings, the run's end, the
// unknowns of a run without a track, and the metrics of one with.
#include "hribench/lab/recording.h"

#include <cmath>

#include <gtest/gtest.h>

#include "hribench/core/trace.h"
#include "hribench/sim/sonar.h"
#include "hribench/sim/world.h"
#include "lab_test_support.h"
#include "test_support.h"

namespace hribench::lab {
namespace {

using namespace test;

constexpr uint32_t kT0 = 3000000;  // the robot's clock at Start, µs

core::Scenario lab_scenario() {
  core::Scenario s;
  s.name = "lab";
  s.duration_s = 2.0;
  s.humans.push_back({});  // one person of the default radius, 0.2 m
  return s;
}

std::string handshake() {
  const tm::Config config = tm::default_config();
  return wire(hello()) + wire(ack(config)) + wire(timed(tm::Type::kStart, kT0));
}

RecordingSettings settings_for(const core::Scenario& s) {
  RecordingSettings r;
  r.scenario = s;
  r.duration_s = s.duration_s;
  return r;
}

TEST(DecodeRecording, PoseIsTheMotorModelDrivenByTheCommandsAtTheirTimes) {
  const core::Scenario s = lab_scenario();
  const std::string bytes = handshake() + wire(wheels(kT0 + 100000, 100, -100, 0)) +
                            wire(wheels(kT0 + 1100000, 0, 0, 0)) +
                            wire(timed(tm::Type::kLoop, kT0 + 2500000));
  const RecordedRun run = decode_recording(bytes, settings_for(s));

  // the same commands by hand through the simulator's step
  sim::WorldModel model = s.world_model();
  model.humans.clear();
  sim::WorldState st = sim::make_state(model, s.seed);
  sim::advance(model, st, 100000);
  st.drive = {100, -100, 0};
  sim::advance(model, st, 1000000);
  st.drive = {0, 0, 0};
  sim::advance(model, st, 900000);

  ASSERT_EQ(run.run.trace.size(), 201u);  // 0.00 .. 2.00 s
  const core::TraceRow& last = run.run.trace.back();
  EXPECT_EQ(last.t_us, 2000000);
  EXPECT_NEAR(last.position_m.x(), st.position.x(), 1e-9);
  EXPECT_NEAR(last.position_m.y(), st.position.y(), 1e-9);
  EXPECT_GT(st.position.norm(), 0.1);  // it did move: about 0.2 m/s for 1 s
  EXPECT_EQ(run.run.trace[50].drive[1], -100);
  EXPECT_EQ(run.run.trace[150].drive[1], 0);
  EXPECT_EQ(run.run.events.size(), 2u);
  EXPECT_EQ(run.run.summary.base_moves, 1);
}

// State frames say the controller's phase; each trace row has the one in force at its time,
// in trace.csv's last column
TEST(DecodeRecording, EachRowHasThePhaseOfTheLastStateFrameBeforeIt) {
  const core::Scenario s = lab_scenario();
  auto state = [](uint32_t t_us, controller::Phase phase) {
    tm::Frame f = timed(tm::Type::kState, t_us);
    f.phase = phase;
    f.sensor = 0;
    return wire(f);
  };
  const std::string bytes = handshake() + state(kT0 + 5000, controller::Phase::kIdle) +
                            state(kT0 + 500000, controller::Phase::kSensing) +
                            state(kT0 + 505000, controller::Phase::kArmHold) +
                            state(kT0 + 1200000, controller::Phase::kIdle) +
                            wire(timed(tm::Type::kLoop, kT0 + 2000000));
  const RecordedRun run = decode_recording(bytes, settings_for(s));
  ASSERT_EQ(run.phase.size(), run.run.trace.size());
  EXPECT_EQ(run.phase[0], "");          // 0.00 s: before the first State frame (5 ms)
  EXPECT_EQ(run.phase[1], "idle");      // 0.01 s
  EXPECT_EQ(run.phase[50], "sensing");  // 0.50 s: sensing from 0.500, arm-hold from 0.505
  EXPECT_EQ(run.phase[51], "arm-hold");
  EXPECT_EQ(run.phase[119], "arm-hold");
  EXPECT_EQ(run.phase[120], "idle");  // 1.20 s
  EXPECT_EQ(run.phase.back(), "idle");

  const std::string csv = recorded_trace_csv(run);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.substr(header.size() - 13), ",faults,phase");
  EXPECT_NE(csv.find(",arm-hold\n"), std::string::npos);
}

TEST(DecodeRecording, AReadingIsLoggedWhenItsEchoEnds) {
  const core::Scenario s = lab_scenario();
  // 2915 µs of echo at 20 °C: 0.5 m
  const std::string bytes =
      handshake() + wire(ping(kT0 + 500000, 2, 2915)) + wire(ping(kT0 + 700000, 4, tm::kEchoNone));
  const RecordedRun run = decode_recording(bytes, settings_for(s));
  const double c = sim::speed_of_sound_mps(20.0);
  EXPECT_FALSE(run.run.trace[50].reading_m[2]);  // 0.50 s: the echo is still under way
  ASSERT_TRUE(run.run.trace[51].reading_m[2]);   // 0.51 s: it ended at 0.5031 s
  EXPECT_NEAR(*run.run.trace[51].reading_m[2], 2915e-6 * c / 2, 1e-12);
  EXPECT_NEAR(*run.run.trace[51].reading_m[2], 0.5, 0.001);
  EXPECT_FALSE(run.run.trace[80].reading_m[4]);  // no echo: an empty field
  EXPECT_EQ(run.run.summary.pings, 2);
}

TEST(DecodeRecording, WithoutATrackClearancesAndPeopleAreUnknown) {
  const core::Scenario s = lab_scenario();
  const RecordedRun run = decode_recording(handshake(), settings_for(s));
  EXPECT_EQ(run.run.summary.duration_s, 0.0);  // nothing after Start: the run is empty
  const RecordedRun full =
      decode_recording(handshake() + wire(timed(tm::Type::kLoop, kT0 + 3000000)), settings_for(s));
  EXPECT_TRUE(std::isnan(full.run.trace[10].clearance_m));
  ASSERT_EQ(full.run.trace[10].people_m.size(), 1u);
  EXPECT_TRUE(std::isnan(full.run.trace[10].people_m[0].x()));

  const nlohmann::ordered_json j = recorded_summary_json(full);
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  EXPECT_TRUE(j["contacts"].is_null());
  EXPECT_TRUE(j["missed_pings"].is_null());
  EXPECT_EQ(j["pose"], "dead-reckoned");
  EXPECT_EQ(j["runner"], "robot");
  EXPECT_EQ(j["duration_s"], 2.0);
  EXPECT_EQ(j["bad_frames"], 0);

  // trace.csv leaves the unknowns empty, and reading it back gives NaN again (the last,
  // empty field is the phase: this recording has no State frame)
  const auto dir = test_support::fresh_dir("recording-unknowns");
  write_recorded_run_dir(dir, full);
  const std::string text = test_support::read(dir / "trace.csv");
  EXPECT_NE(
      text.find(
          "\n0.10,0.0000,0.0000,0.00000,0.00,0.00,0.00,90.0,90.0,0.0000,0.0000,0,,,,,,,,,,,,,\n"),
      std::string::npos)
      << text.substr(0, 400);
  const std::vector<core::TraceRow> back = core::read_trace_csv(dir / "trace.csv");
  ASSERT_EQ(back.size(), full.run.trace.size());
  EXPECT_TRUE(std::isnan(back[10].clearance_m));
  EXPECT_TRUE(std::isnan(back[10].arm_clearance_m));
  EXPECT_TRUE(std::isnan(back[10].people_m[0].y()));
}

TEST(DecodeRecording, TheDurationAndARobotResetEndTheRun) {
  core::Scenario s = lab_scenario();
  RecordingSettings r = settings_for(s);
  r.duration_s = 1.0;
  const std::string bytes = handshake() + wire(wheels(kT0 + 500000, 50, 50, 50)) +
                            wire(wheels(kT0 + 1500000, 0, 0, 0));  // after the duration
  const RecordedRun cut = decode_recording(bytes, r);
  EXPECT_EQ(cut.run.summary.duration_s, 1.0);
  EXPECT_EQ(cut.run.events.size(), 1u);

  r.duration_s = 10.0;
  const RecordedRun reset =
      decode_recording(handshake() + wire(timed(tm::Type::kLoop, kT0 + 200000)) +
                           wire(timed(tm::Type::kLoop, kT0 + 400000)) + wire(hello()) +
                           wire(timed(tm::Type::kLoop, kT0 + 900000)),
                       r);
  EXPECT_EQ(reset.stop, StopReason::kRobotReset);
  EXPECT_NEAR(reset.run.summary.duration_s, 0.4, 1e-12);
  EXPECT_EQ(reset.run.summary.loops, 1);  // the one at the run's end is not counted
}

TEST(DecodeRecording, RefusesBytesWithoutARun) {
  const RecordingSettings r = settings_for(lab_scenario());
  EXPECT_THROW(decode_recording("just noise", r), RecordingError);
  EXPECT_THROW(decode_recording(wire(hello()), r), RecordingError);  // no Start
  tm::Frame other = hello();
  other.protocol_version = tm::kProtocolVersion + 1;
  try {
    decode_recording(wire(other) + wire(timed(tm::Type::kStart, 0)), r);
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_NE(std::string(e.what()).find("protocol"), std::string::npos);
  }
}

TEST(DecodeRecording, ATrackedPersonGivesTheClearanceMetrics) {
  core::Scenario s = lab_scenario();
  RecordingSettings r = settings_for(s);
  // the robot stands at the origin; the person walks from 2 m to 0.6 m in x over 1 s
  Track track;
  TrackedBody p;
  p.t_s = {0.0, 1.0};
  p.at_m = {{2.0, 0.0}, {0.6, 0.0}};
  track.people.push_back(p);
  r.track = track;
  const RecordedRun run =
      decode_recording(handshake() + wire(timed(tm::Type::kLoop, kT0 + 3000000)), r);
  // rim 0.25 m, person radius 0.2 m
  EXPECT_NEAR(run.run.summary.min_clearance_m, 0.6 - 0.25 - 0.2, 1e-9);
  EXPECT_EQ(run.run.summary.intrusions, 1);  // inside 0.5 m from t = (2 - 0.95) / 1.4 s
  EXPECT_NEAR(run.run.trace[50].people_m[0].x(), 1.3, 1e-9);
  EXPECT_NEAR(run.run.trace[50].clearance_m, 1.3 - 0.45, 1e-9);
  const nlohmann::ordered_json j = recorded_summary_json(run);
  EXPECT_EQ(j["people"], "tracked");
  EXPECT_EQ(j["contacts"], 0);
  EXPECT_EQ(j["unanswered_intrusions"], 1);

  Track three;
  three.source = "t.csv";
  three.people.assign(3, p);
  r.track = three;
  EXPECT_THROW(decode_recording(handshake(), r), RecordingError);  // the scenario has one
}

}  // namespace
}  // namespace hribench::lab
