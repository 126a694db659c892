// wallpush/study/bounds.hpp: the analytic static bounds of a scenario's operating point (the
// actuator and friction margins of points.csv and the maps).
#pragma once

#include "wallpush/scenario.hpp"

namespace wallpush::study {

/// Analytic static bounds at a scenario's operating point (pitch at eq. 11's setpoint for the
/// largest force, zero roll, contact yaw at its final setpoint, thrust carrying the weight):
///   actuator margin = max_pitch (eq. 10) - arctan(F_sp / (m g)), rad (< 0: the motors cannot);
///   friction margin = mu_s F_normal - sqrt(F_lateral^2 + F_vertical^2), N (< 0: it slips).
struct StaticBounds {
  double actuator_margin = 0, friction_margin = 0;
  double max_pitch = 0;       ///< eq. 10, rad
  double actuator_force = 0;  ///< m g tan(max_pitch): the largest force the motors can hold, N
  double mu_static = 0;
};
StaticBounds static_bounds(const Scenario& s);

}  // namespace wallpush::study
