// wallpush/fit/friction_fit.hpp: wall friction from the force sensor and the end-effector's
// slip velocity, in the wall plane (y along the wall, z up; the planar log is the case z = 0).
//
//   (F1) tangential force on the wall  F_t,k = (F_lat,k, F_vert,k)  with the in-plane velocity
//        columns ee_slip_velocity_y/_z (a log of the 3-D plant), else F_t,k = (F_lat,k, 0): a
//        planar log (spring2d), whose vertical force is carried by the rail, not the friction.
//        The log's forces are the force on the wall (spring3d's (S8), -F_c), so F_vert already
//        holds the tip's weight: stuck, -F_c = F_0 - m_e g e_z; sliding, the tip's Newton law
//        m_e a_e = F_arm + F_c - m_e g e_z gives -F_c = F_arm - m_e g e_z - m_e a_e. A sensor
//        behind the tip (reading F_arm) would need the tip's weight and inertia subtracted;
//        the fit takes the log's forces as the wall's and does not correct them.
//   (F2) in-plane slip velocity  v_k = (v_y,k, v_z,k) = (ee_slip_velocity_y, _z), else
//        (ee_slip_velocity, 0);  speed s_k = |v_k|
//   (F3) ratio     rho_k = |F_t,k| / F_n,k                (F_n > min_normal; median of 11 samples
//                                                          against sensor spikes)
//   (F4) mu_static = mean over break-away events of the ratio at break-away: the peak of rho in
//               the `breakaway_window` before the slide is detected (s_k rises above
//               slip_threshold after >= 20 stick samples; in the plane each with F_n >
//               min_normal: a tip landing after a lift-off is no break-away), from a line fitted to rho over the
//               stick samples before the peak (spikes left out); the event's first-slip
//               direction is atan2(sum v_z, sum v_y) over the 20 samples from the detection
//               (rad in the wall plane: 0 = +y, pi/2 = up)
//   (F4b) in the plane the ratio is read at the onset instead of the peak: c = the change point
//               in [k_det - 30, k_det] minimising  sum_{[c-n,c)} (rho_j - a - b (j - c))^2
//               + sum_{[c, k_det+5)} (rho_j - mean)^2  (the stick line, then the slide's start;
//               spikes left out), break-away ratio a - b / 2, timing uncertainty |b| (one sample)
//   (F4c) in the plane, with >= 5 events: an event with |ratio - median| > 4 * 1.4826 MAD
//               (MAD floored at 1e-4) is a misread onset and is left out of the mean
//   (F4d) its interval: mean -+ q std, std = hypot(s / sqrt(n), timing) over the n events kept
//               (s their sample standard deviation; with fewer than 3 events at least the
//               ratio's own noise over the stick samples), q = t_{0.975, n - 1} for n >= 3 (the
//               std of a mean of a few events comes from their own spread: Student's t), else
//               1.96
//   (F5) mu_kinetic: Ceres fit over the sliding samples (s_k > slip_threshold), Huber then
//               Cauchy loss (sensor spikes), one residual per in-plane component
//               r_k = (F_t,k - c mu_k F_n,k tanh(s_k / v_s) v_k / s_k) / sigma
//               (friction along the slip, the wall dragged with the tip), the magnitude's
//               sign smoothed by tanh (scale v_s) so automatic differentiation has useful
//               derivatives; c = +-1 is the sensor's sign convention (taken from the data: sign
//               of sum F_t . v). Planar: tanh(|v| / v_s) v / |v| = tanh(v / v_s), the 1-D law.
// No slip event: mu_static is only a lower bound (the largest ratio the wall held) and
// mu_kinetic is not identifiable. Without a slip velocity column neither is identified.
#pragma once

#include <vector>

#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/fit/parameters.hpp"

namespace wallpush::fit {

struct FrictionFitOptions {
  double slip_threshold = 0.01;     ///< m/s: faster is sliding
  double sign_smoothing = 0.002;    ///< v_s of tanh(v / v_s), m/s
  double min_normal = 0.5;          ///< N: samples with a smaller normal force are left out
  double breakaway_window = 0.05;   ///< s of stick before the onset used for the break-away ratio
  double huber = 1.345;             ///< in sigma
  int threads = 2;
};

/// One break-away event (F4).
struct BreakAwayEvent {
  double t = 0;          ///< s, the sample the slide was detected at
  double ratio = 0;      ///< |F_t| / F_n at break-away
  double direction = 0;  ///< rad in the wall plane, first slip (0 = +y, pi/2 = up)
};

struct FrictionFitResult {
  ParamEstimate mu_static, mu_kinetic;
  bool planar = true;    ///< no in-plane velocity components: F_t = (F_lat, 0) (F1)
  std::vector<BreakAwayEvent> events;
  std::size_t sliding_samples = 0, slip_events = 0;
  double residual_rms = 0;  ///< N, of the kinetic fit (per in-plane component)
  double sign = 1;          ///< c of the formula block
  /// Samples for the plot: slip velocity (m/s; planar: signed, else the speed), measured ratio
  /// (planar: F_lat / F_n, else the force along the slip F_t . v / (s F_n)), fitted ratio.
  std::vector<std::array<double, 3>> curve;
  std::vector<std::string> warnings;
};

FrictionFitResult fit_friction(const logs::Log& log, const FitParameters& params, const FrictionFitOptions& options = {});

}  // namespace wallpush::fit
