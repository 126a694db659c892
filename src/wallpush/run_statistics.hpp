// wallpush/run_statistics.hpp: a run's statistics, written once for the scalar loop
// (simulation.hpp) and the lock-step kernel (detail/lockstep_batch.hpp). Plain data and inline
// arithmetic only: the kernel's translation units, compiled for a wider instruction set,
// include it.
//
//   (R1) maxima: max |Psi|, max |phi|, max |Theta| (rad) over the states after each step.
//   (R2) settling: after the last contact-yaw setpoint change at t_c, from Psi_b to Psi_a, the
//        band B = 0.02 |Psi_a - Psi_b| (tracked when B > 0); t_out is the last step end
//        t1 >= t_c with |Psi(t1) - Psi_a| > B (t_c before any). A stable run longer than t_c
//        whose t_out is before its end settled in t_out - t_c.
//   (R3) force: the wall normal force F_n (N) at every controller update and at the final state
//        of a run that ended stable: mean, min and max (0 without a sample).
//   (R4) saturation: the share of controller updates with a clipped motor, and the time (s) of
//        the first.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace wallpush {

/// (R2)'s band of a run.
struct SettlingBand {
  double t_change = 0;   ///< t_c: the last contact-yaw setpoint change, s
  double yaw_after = 0;  ///< Psi_a: the setpoint after it, rad
  double band = 0;       ///< B, rad; 0: not tracked

  /// The band of a change at t_c (s) from Psi_b to Psi_a (rad).
  static SettlingBand of(double t_change, double yaw_before, double yaw_after) {
    return {t_change, yaw_after, 0.02 * std::abs(yaw_after - yaw_before)};
  }
  /// (R2)'s test at step end t1 (s) of the contact yaw `yaw` (rad): tracked, after t_c, outside
  /// the band. Branch-free, so the kernel's lanes vectorise.
  constexpr bool outside(double t1, double yaw) const {
    const double d = yaw - yaw_after;
    return (band > 0) & (t1 >= t_change) & ((d < 0 ? -d : d) > band);
  }
};

/// The running sums of (R1)-(R4) of one run.
struct RunTally {
  double max_yaw = 0, max_roll = 0, max_contact_pitch = 0;  ///< (R1), rad
  double last_outside = 0;                                   ///< (R2) t_out, s (start: t_c)
  double force_sum = 0;                                      ///< (R3), N
  double force_min = std::numeric_limits<double>::infinity();
  double force_max = -std::numeric_limits<double>::infinity();
  std::int64_t force_samples = 0;
  std::int64_t updates = 0, saturated_updates = 0;             ///< (R4)
  double first_saturation = std::numeric_limits<double>::quiet_NaN();  ///< (R4), s; NaN: none

  /// (R3): one sample of the wall normal force (N).
  void add_force(double f) {
    force_sum += f;
    ++force_samples;
    force_min = f < force_min ? f : force_min;
    force_max = force_max < f ? f : force_max;
  }
  /// (R4): a controller update at t (s), `clipped` when a motor was clipped.
  void add_update(double t, bool clipped) {
    ++updates;
    if (!clipped) return;
    ++saturated_updates;
    if (std::isnan(first_saturation)) first_saturation = t;
  }
};

struct RunSummary;

/// Writes (R1)-(R4) of `t` into `s`, whose `stable` and `simulated_time` are set (simulation.cpp).
void finish_statistics(const RunTally& t, const SettlingBand& b, RunSummary& s);

}  // namespace wallpush
