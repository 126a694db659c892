// wallpush/sim2d/wall_slide_controller.cpp: brake-on hold and released slide (see header).
#include "wallpush/sim2d/wall_slide_controller.hpp"

#include <algorithm>
#include <cmath>

namespace wallpush::sim2d {

WallSlideController::WallSlideController(std::unique_ptr<Controller> inner, double arm_length,
                                         const WallSlideConfig& gains, Schedule brake)
    : inner_(std::move(inner)), r_(arm_length), g_(gains), brake_(std::move(brake)) {}

Command WallSlideController::update(double t, const Measurement& y, const Setpoints& sp) {
  Command c = inner_->update(t, y, sp);
  if (brake_(t) >= g_.release_below) return c;
  const double tip = y.y + r_ * std::sin(y.contact_yaw);
  const double tip_rate = y.vy + r_ * std::cos(y.contact_yaw) * y.contact_yaw_rate;
  const double roll_sp = -std::clamp(g_.kp * (sp.lateral - tip) - g_.kd * tip_rate, -g_.max_roll, g_.max_roll);
  c.torque_roll = g_.roll_kp * (roll_sp - y.roll) - g_.roll_kd * y.roll_rate;
  const double tilt = std::max(std::cos(y.pitch) * std::cos(y.roll), 0.1);
  c.torque_yaw = -(g_.yaw_kp * y.contact_yaw + g_.yaw_kd * y.contact_yaw_rate) / tilt;
  return c;
}

}  // namespace wallpush::sim2d
