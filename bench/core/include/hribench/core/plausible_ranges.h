// The plausible range of every physical constant the bench reads: the one table that the
// scenario loader (scenario_yaml.cpp, and through it every value a sweep varies) and
// `hribench calibrate` check against, so a fit that calibrate accepts is one that `run`
// accepts. docs/scenarios.md lists the same ranges (a test holds the two equal).
//
// A range rejects what is physically impossible for this robot, its HC-SR04 sonars and
// the people around it, and what the model cannot represent: every duration is at least
// the simulation's 1 us clock tick, every length that divides (a wheel radius, a reading's
// step) is far above the smallest double, and no coordinate is so large that a squared
// distance loses its precision. Each range says why next to it; the reason is part of the
// message when a value falls outside it.
#ifndef HRIBENCH_CORE_PLAUSIBLE_RANGES_H_
#define HRIBENCH_CORE_PLAUSIBLE_RANGES_H_

#include "hribench/core/strict_yaml.h"

namespace hribench::core::plausible {

/// `r` with its unit ("" for none) and reason.
constexpr Range because(Range r, const char* unit, const char* why) {
  r.unit = unit;
  r.why = why;
  return r;
}

// --- space -------------------------------------------------------------------------

/// Any coordinate (x or y) of a start, a path point or an obstacle corner, m. A bench of
/// up to 2 km across is any building a robot shares with people; at 1e3 m a double still
/// resolves 1e-13 m, while at 1e160 squared distances overflow into phantom readings.
inline constexpr Range kCoordinateM =
    because(closed(-1000.0, 1000.0), "m",
            "the bench is at most a 2 km square around the origin, where "
            "the geometry keeps sub-micrometre precision");
/// Initial heading, deg: one turn either way.
inline constexpr Range kHeadingDeg = because(closed(-360.0, 360.0), "deg", "one turn either way");

// --- time --------------------------------------------------------------------------

/// Simulated time of a run, s.
inline constexpr Range kDurationS =
    because(closed(0.001, 3600.0), "s",
            "at least one 1 ms simulation step (a shorter run holds no control loop), at "
            "most an hour");
/// Period of the trace rows, s.
inline constexpr Range kLogPeriodS =
    because(closed(0.001, 3600.0), "s", "at most one trace row per 1 ms simulation step");
/// How often reactive people decide, Hz.
inline constexpr Range kPeopleRateHz = because(
    closed(1.0, 1000.0), "Hz", "at least once a second, at most once per 1 ms simulation step");
/// A person's wait on a path, s.
inline constexpr Range kWaitS = because(closed(0.0, 3600.0), "s", "at most the longest run");
/// The algorithms' arm and base holds, s.
inline constexpr Range kHoldS = because(
    closed(0.0, 60.0), "s", "the paper's are 0.2 and 0.5 s, a hold of minutes is a stopped robot");

// --- people ------------------------------------------------------------------------

/// Walking speed of a path leg, m/s.
inline constexpr Range kWalkSpeedMps =
    because(closed(0.01, 10.0), "m/s",
            "from 1 cm/s (slower is standing: use wait_s) to a sprinter's 10 m/s");
/// A person's body radius, m.
inline constexpr Range kBodyRadiusM =
    because(closed(0.05, 2.0), "m", "from a child's leg (5 cm) to a person with a trolley (2 m)");

// --- the robot and its algorithm ----------------------------------------------------

/// An intrusion threshold, m: within what the HC-SR04 can read (2 cm to 4 m).
inline constexpr Range kSafeDistanceM = because(
    closed(0.02, 4.0), "m", "the HC-SR04 reads 2 cm to 4 m, a threshold outside is never crossed");
/// Radius of the base disc, m.
inline constexpr Range kBaseRadiusM =
    because(closed(0.05, 5.0), "m", "from a toy robot's 5 cm to a 10 m wide platform");
/// Base centre to wheel contact, m; wheel speeds divide by it.
inline constexpr Range kWheelRadiusM =
    because(closed(0.01, 5.0), "m", "wheel speeds divide by it: 1 cm to the largest base's 5 m");
/// Top speed of the base, m/s.
inline constexpr Range kTopSpeedMps =
    because(closed(0.001, 10.0), "m/s",
            "from a 1 mm/s crawl to 10 m/s, faster than any base that shares space with "
            "people (the paper's is 0.2 m/s)");
/// First-order motor lag, s; 0 is an instant response.
inline constexpr Range kMotorTauS =
    because(closed(0.0, 60.0), "s", "the paper's motors lag 0.08 s, a lag of a minute is no motor");
/// Motor deadband: the drive, percent, up to which a wheel stands (sim/motor_model.h).
inline constexpr Range kMotorDeadbandPct =
    because(closed(0.0, 90.0), "%",
            "0 for an ideal motor; above 90% the whole speed range would sit in the last "
            "tenth of the duty");
/// Servo 2 to the arm tip, or the footprint the tip stays over, m.
inline constexpr Range kArmLengthM = because(closed(0.01, 5.0), "m", "1 cm to 5 m");
/// Servo slew rate, deg/s.
inline constexpr Range kServoSpeedDps =
    because(closed(1.0, 100000.0), "deg/s",
            "from 1 deg/s to effectively instant (an MG995 turns 300 deg/s)");

// --- sonars ------------------------------------------------------------------------

/// Distance of the sonars from the base centre, m.
inline constexpr Range kRingRadiusM = because(closed(0.01, 5.0), "m", "on a base of 1 cm to 5 m");
/// Full beam angle, deg.
inline constexpr Range kConeDeg =
    because({1.0, 180.0, false, true}, "deg",
            "a beam under 1 deg sees nothing, one of 180 deg would hear behind itself "
            "(the HC-SR04's is 15 to 30 deg)");
/// Closest range a sonar reports (nearer targets read as this), m.
inline constexpr Range kMinRangeM =
    because(closed(0.0, 100.0), "m", "ultrasound in air carries no echo back from beyond 100 m");
/// Farthest range a sonar reports, m.
inline constexpr Range kMaxRangeM = because(
    closed(0.05, 100.0), "m", "from 5 cm to 100 m, beyond which ultrasound in air carries no echo");
/// Step of the readings, m; readings divide by it.
inline constexpr Range kResolutionM =
    because(closed(1e-4, 1.0), "m",
            "readings are rounded to it: from 0.1 mm (an echo timed to 0.6 us) to 1 m");
/// Air temperature, degrees Celsius.
inline constexpr Range kTemperatureC =
    because(closed(-40.0, 85.0), "degC",
            "the industrial rating of electronics; the speed of sound there is 306 to "
            "379 m/s");
/// Standard deviation of the range noise, m.
inline constexpr Range kNoiseSdM =
    because(closed(0.0, 1.0), "m", "beyond 1 m a 4 m sonar reads noise, not range");
/// A probability.
inline constexpr Range kProbability = because(closed(0.0, 1.0), "", "a probability");
/// The echo pulse a module gives when nothing answers, s.
inline constexpr Range kNoEchoS =
    because(closed(0.001, 1.0), "s", "38 ms on the HC-SR04, up to 200 ms on clones; at least 1 ms");
/// Trigger pulse width, s.
inline constexpr Range kTriggerS = because(
    closed(1e-6, 0.1), "s", "at least the simulation's 1 us clock tick (the HC-SR04 needs 10 us)");
/// Trigger end to echo rise, s.
inline constexpr Range kBurstS =
    because(closed(0.0, 0.1), "s", "0.2 ms on the HC-SR04 (8 cycles at 40 kHz)");

}  // namespace hribench::core::plausible

#endif  // HRIBENCH_CORE_PLAUSIBLE_RANGES_H_
