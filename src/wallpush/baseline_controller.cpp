// wallpush/baseline_controller.cpp: the section 2 free-flight controller (see header).
#include "wallpush/baseline_controller.hpp"

#include <algorithm>
#include <cmath>

namespace wallpush {

BaselineController::BaselineController(const VehicleParams& model, const BaselineGains& gains, double period)
    : model_(model), g_(gains), period_(period) {}

Command BaselineController::update(double, const Measurement& y, const Setpoints& sp) {
  const double m = model_.mass, r = model_.contact_distance;
  // Rest position of the centre of mass: r behind the wall contact point, at zero yaw.
  const double x_sp = -r + sp.force / (m * g_.position_kp);
  const double fx = m * (g_.position_kp * (x_sp - y.x) - g_.position_kd * y.vx);
  const double fy = m * (g_.position_kp * (sp.lateral - y.y) - g_.position_kd * y.vy);
  const double fz = m * (g_.position_kp * (sp.altitude - y.z) - g_.position_kd * y.vz) + m * kGravity;
  const double c = std::cos(y.yaw), s = std::sin(y.yaw);
  const double hx = c * fx + s * fy, hy = -s * fx + c * fy;
  const double f = std::sqrt(hx * hx + hy * hy + fz * fz);
  const double theta_sp = std::atan2(hx, fz);
  const double phi_sp = -std::asin(std::clamp(hy / f, -1.0, 1.0));
  Command u;
  u.thrust = f;
  u.torque_roll = g_.attitude_kp * (phi_sp - y.roll) - g_.attitude_kd * y.roll_rate;
  u.torque_pitch = g_.attitude_kp * (theta_sp - y.pitch) - g_.attitude_kd * y.pitch_rate;
  u.torque_yaw = g_.yaw_kp * (sp.contact_yaw - y.yaw) - g_.yaw_kd * y.yaw_rate;
  return u;
}

}  // namespace wallpush
