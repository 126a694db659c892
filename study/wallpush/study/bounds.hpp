// wallpush/study/bounds.hpp: the analytic static bounds of a scenario's operating point (the
// actuator and friction margins of points.csv and the maps).
#pragma once

#include "wallpush/scenario.hpp"

namespace wallpush::study {

/// Analytic static bounds at a scenario's operating point: pitch theta at eq. 11's setpoint for
/// the largest force, zero roll, contact yaw Psi at its final setpoint, at rest, the thrust
/// carrying the vehicle's weight (T cos(theta) = m g). F is the force on the wall in W (x into
/// the wall, y sideways, z up), eq. 5 rotated to W (rigid_model.hpp), N:
///   (B1) F = Rz(Psi) [T sin(theta), 0, T cos(theta)]^T - [0, 0, m g]^T,   T = m g / cos(theta)
///   (B2) actuator margin = max_pitch (eq. 10) - theta, rad (< 0: the motors cannot)
///   (B3) friction margin = mu_s F_x - sqrt(F_y^2 + F_z^2), N (< 0: it slips; the combined cone
///        of the rigid model, F_z = 0 at rest)
/// The two slip directions apart (each a cone of its own, mu_s at which it binds = its mu):
///   (B4) lateral (sideways, F_z taken 0, what sim2d sees from above):
///        mu_lateral = |F_y| / F_x,   lateral margin = mu_s F_x - |F_y|
///   (B5) vertical: the literature's static contact limit |T cos(theta) - m g| <= mu T sin(theta)
///        with the end-effector as a body of its own (mass m_e, spring3d): the vehicle hangs on
///        the arm, the tip on the wall, so the wall takes the tip's weight as well,
///        F_z,tip = T cos(theta) - (m + m_e) g = F_z - m_e g,
///        mu_vertical = |F_z,tip| / F_x,   vertical margin = mu_s F_x - |F_z,tip|
///        At (B1)'s operating point T cos(theta) = m g, so mu_vertical = m_e g / F_x: the tip
///        slips down below it, whatever the disturbance (the bound is the vehicle's; plants
///        without vertical slip, rigid and spring2d, cannot show it).
struct StaticBounds {
  double actuator_margin = 0, friction_margin = 0;
  double lateral_margin = 0, vertical_margin = 0;  ///< (B4), (B5), N
  double mu_lateral = 0, mu_vertical = 0;          ///< mu_s at which (B4), (B5) bind
  double max_pitch = 0;       ///< eq. 10, rad
  double actuator_force = 0;  ///< m g tan(max_pitch): the largest force the motors can hold, N
  double mu_static = 0;
};
StaticBounds static_bounds(const Scenario& s);

}  // namespace wallpush::study
