// wallpush/contact_controller.cpp: eqs. 11, 19, 27, 28 and the altitude loop (see header).
#include "wallpush/contact_controller.hpp"

#include <algorithm>
#include <cmath>

namespace wallpush {

namespace {
/// Smallest C_theta C_phi used in the feed-forward division (tilt of about 84 deg): beyond it
/// the vehicle cannot hold altitude anyway, and the division would blow up.
constexpr double kMinTiltCosine = 0.1;
}  // namespace

ContactController::ContactController(const VehicleParams& model, const ContactGains& gains, double period)
    : model_(model), g_(gains), period_(period) {}

double ContactController::thrust(const Measurement& y, const Setpoints& sp) const {
  const double tilt = std::max(std::cos(y.pitch) * std::cos(y.roll), kMinTiltCosine);
  return (model_.mass * kGravity + g_.altitude_kp * (sp.altitude - y.z) - g_.altitude_kd * y.vz) / tilt;
}

Command ContactController::update(double, const Measurement& y, const Setpoints& sp) {
  const Eigen::Vector4d x(y.contact_yaw, y.contact_yaw_rate, y.roll, y.roll_rate);
  const Eigen::Vector2d tau = g_.N * Eigen::Vector2d(sp.contact_yaw, sp.contact_yaw) - g_.K * x;  // eq. 19
  const double theta_sp = pitch_for_force(model_, sp.force);                                  // eq. 11
  Command c;
  c.thrust = thrust(y, sp);
  c.torque_roll = tau[0];
  c.torque_yaw = tau[1];
  c.torque_pitch = g_.pitch_kp * (theta_sp - y.pitch) - g_.pitch_kd * y.pitch_rate;  // eq. 27
  return c;
}

ContactRateController::ContactRateController(const VehicleParams& model, const ContactGains& gains,
                                             double outer_period, double inner_period,
                                             const RateLoopGains& inner)
    : ContactController(model, gains, outer_period),
      inner_period_(inner_period),
      outer_every_(std::max(1L, std::lround(outer_period / inner_period))),
      inner_(inner) {
  if (inner_.roll_rate == 0.0) inner_.roll_rate = g_.K(0, 3);
  if (inner_.yaw_rate == 0.0) inner_.yaw_rate = g_.K(1, 1);
  if (inner_.pitch_rate == 0.0) inner_.pitch_rate = g_.pitch_kd;
}

Command ContactRateController::update(double, const Measurement& y, const Setpoints& sp) {
  if (count_++ % outer_every_ == 0) {  // outer law, eq. 28
    const auto& K = g_.K;
    const Eigen::Vector2d n_sp = g_.N * Eigen::Vector2d(sp.contact_yaw, sp.contact_yaw);
    roll_rate_sp_ = (n_sp[0] - K(0, 0) * y.contact_yaw - K(0, 1) * y.contact_yaw_rate -
                     K(0, 2) * y.roll) / K(0, 3);
    yaw_rate_sp_ = (n_sp[1] - K(1, 0) * y.contact_yaw - K(1, 2) * y.roll -
                    K(1, 3) * y.roll_rate) / K(1, 1);
    pitch_rate_sp_ = g_.pitch_kp * (pitch_for_force(model_, sp.force) - y.pitch) / g_.pitch_kd;
    thrust_ = thrust(y, sp);
  }
  Command c;  // inner proportional rate loops (fig. 13)
  c.thrust = thrust_;
  c.torque_roll = inner_.roll_rate * (roll_rate_sp_ - y.roll_rate);
  c.torque_yaw = inner_.yaw_rate * (yaw_rate_sp_ - y.yaw_rate);
  c.torque_pitch = inner_.pitch_rate * (pitch_rate_sp_ - y.pitch_rate);
  return c;
}

}  // namespace wallpush
