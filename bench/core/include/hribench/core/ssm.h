// ISO/TS 15066 speed and separation monitoring, applied to this platform as a simulation
// check of every run (docs/ssm.md): not a certification. The protective separation distance
//   S_p = S_h + S_r + S_s + C + Z_d + Z_r
// with S_h = v_h (T_r + T_s), S_r = v_r T_r, S_s = v_r T_s, all in m.
#ifndef HRIBENCH_CORE_SSM_H_
#define HRIBENCH_CORE_SSM_H_

#include "hribench/sim/world_model.h"

namespace hribench::core {

/// The `ssm:` section of a scenario: the terms of S_p that are not measured in the run.
/// Defaults and their sources are in docs/ssm.md.
struct SsmSpec {
  /// human_speed_mps: v_h, the person's approach speed, m/s; ISO 13855's K = 1600 mm/s for
  /// a walking approach, ISO/TS 15066's default. (0, 10].
  double human_speed_mps = 1.6;
  /// human_speed_near_mps: v_h where the separation it gives is at most near_distance_m,
  /// m/s; ISO 13855's K = 2000 mm/s. (0, 10].
  double human_speed_near_mps = 2.0;
  /// near_distance_m: ISO 13855's 500 mm, m: below it the near speed applies, and a
  /// separation computed with the walking speed is never less than it. [0, 10].
  double near_distance_m = 0.5;
  /// added_reaction_time_s: added to T_r, the algorithm's loop period measured in the run,
  /// s (e.g. a slower board's latency). [0, 10].
  double added_reaction_time_s = 0.0;
  /// added_stopping_time_s: added to T_s, the motor model's stopping time (the platform's
  /// spin_down_tau_s), s (e.g. a brake delay). [0, 10].
  double added_stopping_time_s = 0.0;
  /// intrusion_distance_m: C, how far a body part reaches ahead of the body that the
  /// clearance measures, m. 0: people are the cylinders the clearance is measured to;
  /// ISO 13855's reach allowance is 0.85. [0, 5].
  double intrusion_distance_m = 0.0;
  /// position_uncertainty_m: Z_r, the robot's position uncertainty, m. 0: the sonars
  /// measure the separation from the robot itself, no map position enters. [0, 5].
  double position_uncertainty_m = 0.0;

  /// Field-by-field equality.
  bool operator==(const SsmSpec&) const = default;
};

/// The terms of S_p at one instant, m (docs/ssm.md), and the speed and times used.
struct SsmTerms {
  double human_speed_mps = 0.0;  ///< v_h used: the walking or the near speed.
  double reaction_time_s = 0.0;  ///< T_r, s.
  double stopping_time_s = 0.0;  ///< T_s, s.
  double s_h_m = 0.0;            ///< v_h (T_r + T_s).
  double s_r_m = 0.0;            ///< v_r T_r.
  double s_s_m = 0.0;            ///< v_r T_s: a first-order spin-down from v_r covers v_r tau.
  double c_m = 0.0;              ///< C.
  double z_d_m = 0.0;            ///< Sonar resolution + range tan(cone / 2).
  double z_r_m = 0.0;            ///< Z_r.
  /// S_p = S_h + S_r + S_s + C + Z_d + Z_r, with ISO 13855's choice of speed: S_p with the
  /// near speed when that is at most near_distance_m, else the larger of near_distance_m
  /// and S_p with the walking speed.
  double total_m = 0.0;
};

/// S_p for one platform: the spec with the platform's motor and sonar constants taken
/// once (a run evaluates it at every physics step).
class SsmModel {
 public:
  /// The platform gives T_s (spin_down_tau_s), the sonar its resolution and cone.
  SsmModel(const SsmSpec& spec, const sim::PlatformSpec& platform, const sim::SonarSpec& sonar);

  /// S_p and its terms for a robot moving toward the person at `robot_speed_toward_mps`
  /// (m/s, clamped at 0), the measured loop period `loop_period_s` (s) and the person's
  /// range from the ring `range_m` (m, clamped at 0; the cone's lateral uncertainty grows
  /// with it).
  SsmTerms at(double robot_speed_toward_mps, double loop_period_s, double range_m) const;

  /// The part of S_p that the loop period alone fixes, for total_m's hot path: a run's T_r
  /// changes only when a loop pass outlasts every one before, while S_p is asked for every
  /// person at every step.
  struct Head {
    double t_r_s = 0.0;            ///< T_r: the loop period + added_reaction_time_s, s.
    double t_h_s = 0.0;            ///< T_r + T_s, s: S_p's rise per m/s of v_r at most.
    double near_s_h_m = 0.0;       ///< S_h with the near speed, m.
    double walking_s_h_m = 0.0;    ///< S_h with the walking speed, m.
    double near_still_m = 0.0;     ///< S_h + S_r + S_s + C with the near speed, v_r = 0, m.
    double walking_still_m = 0.0;  ///< The same with the walking speed, m.
  };
  /// The head for the loop period `loop_period_s` (s).
  Head head(double loop_period_s) const;
  /// S_p's rise per metre of range at most: tan(cone / 2), the only term that grows with it.
  double range_slope() const { return lateral_per_m_; }

  /// at(...).total_m alone, m, with the same arithmetic in the same order (so the same
  /// bits), without the terms: what a run asks at every step, inline. `head` is
  /// head(loop_period_s).
  double total_m(const Head& head, double robot_speed_toward_mps, double range_m) const {
    const double r = range_m > 0.0 ? range_m : 0.0;
    const double z_d = resolution_m_ + r * lateral_per_m_;
    // S_r + S_s + C + Z_d + Z_r after S_h, summed left to right as sum() does; a robot not
    // moving toward the person (v_r = 0) takes the head's sum up to C, the same operations
    double near_m, walking_m;
    const double v_r = robot_speed_toward_mps;
    if (v_r > 0.0) {
      const double s_r = v_r * head.t_r_s, s_s = v_r * stopping_time_s_;
      near_m = head.near_s_h_m + s_r + s_s + spec_.intrusion_distance_m + z_d +
               spec_.position_uncertainty_m;
      if (near_m <= spec_.near_distance_m) return near_m;
      walking_m = head.walking_s_h_m + s_r + s_s + spec_.intrusion_distance_m + z_d +
                  spec_.position_uncertainty_m;
    } else {
      near_m = head.near_still_m + z_d + spec_.position_uncertainty_m;
      if (near_m <= spec_.near_distance_m) return near_m;
      walking_m = head.walking_still_m + z_d + spec_.position_uncertainty_m;
    }
    return walking_m < spec_.near_distance_m ? spec_.near_distance_m : walking_m;  // std::max
  }
  /// total_m for the loop period `loop_period_s` (s).
  double total_m(double robot_speed_toward_mps, double loop_period_s, double range_m) const {
    return total_m(head(loop_period_s), robot_speed_toward_mps, range_m);
  }

  /// The separation that satisfies S_p(r) = r, m: S_p when the range to the person is the
  /// separation itself, so the cone's lateral term grows with it. For the docs' table of
  /// safe distances.
  double self_consistent_m(double robot_speed_toward_mps, double loop_period_s) const;

 private:
  /// The terms with one human speed; total_m is their plain sum.
  SsmTerms sum(double human_speed_mps, double v_r_mps, double loop_period_s, double range_m) const;

  SsmSpec spec_;
  double stopping_time_s_;  ///< T_s: spin_down_tau_s + added_stopping_time_s.
  double resolution_m_;     ///< Sonar resolution.
  double lateral_per_m_;    ///< tan(cone / 2): the cone's half width per metre of range.
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SSM_H_
