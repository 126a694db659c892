// wallpush/baseline_controller.cpp: the section 2 free-flight controller (see header).
#include "wallpush/baseline_controller.hpp"

#include "wallpush/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// ---- registry entry ----------------------------------------------------------------------

namespace wallpush {

ControllerModule baseline_controller_module() {
  ControllerModule m;
  m.name = "baseline";
  m.description = "section 2's free-flight position and attitude controller (turns about the contact above ~2 N)";
  m.keys = {"baseline"};
  m.uses_contact_gains = false;
  m.holds_contact = false;
  m.parse = [](const MapReader* c, Scenario&) -> std::any {
    BaselineGains B;
    if (!c || !c->has("baseline")) {
      if (c) c->node("baseline");
      return B;
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const MapReader g = c->map("baseline");
    B.position_kp = g.number("position_kp", B.position_kp, 0, kInf);
    B.position_kd = g.number("position_kd", B.position_kd, 0, kInf);
    B.attitude_kp = g.number("attitude_kp", B.attitude_kp, 0, kInf);
    B.attitude_kd = g.number("attitude_kd", B.attitude_kd, 0, kInf);
    B.yaw_kp = g.number("yaw_kp", B.yaw_kp, 0, kInf);
    B.yaw_kd = g.number("yaw_kd", B.yaw_kd, 0, kInf);
    g.finish();
    return B;
  };
  m.make = [](const Scenario& s) -> std::unique_ptr<Controller> {
    return std::make_unique<BaselineController>(s.controller.model,
                                                options_or_default<BaselineGains>(s.controller.options, "baseline"),
                                                1.0 / s.controller.rate);
  };
  return m;
}

}  // namespace wallpush
