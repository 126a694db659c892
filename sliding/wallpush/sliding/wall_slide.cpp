// wallpush/sliding/wall_slide.cpp: brake-on hold and released slide, W1-W10 (see header), and
// the `controller.type: wall-slide` module.
#include "wallpush/sliding/wall_slide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::sliding {

namespace {
/// max(C_theta C_phi, 0.1) of the body's pitch and roll: the thrust's vertical share, kept off
/// zero (W6, W8).
double tilt_of(const Measurement& y) { return std::max(std::cos(y.pitch) * std::cos(y.roll), 0.1); }
}  // namespace

namespace {

/// The W-gains of the `controller:` block `c` (null: none given, the defaults); the W7-W8 and
/// W10 keys only when the plant's tip moves on the wall plane (`vertical`).
WallSlideConfig read_wall_slide(const MapReader* c, const Scenario& s, bool vertical) {
  WallSlideConfig g;
  if (!c) return g;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const MapReader& w = *c;
  g.release_below = w.number("release_below", g.release_below, 0, 10);
  g.kp = w.number("kp", g.kp, 0, kInf);
  g.kd = w.number("kd", g.kd, 0, kInf);
  g.max_roll = w.number("max_roll", g.max_roll, 0, 0.5);
  g.roll_kp = w.number("roll_kp", g.roll_kp, 0, kInf);
  g.roll_kd = w.number("roll_kd", g.roll_kd, 0, kInf);
  g.yaw_kp = w.number("yaw_kp", g.yaw_kp, 0, kInf);
  g.yaw_kd = w.number("yaw_kd", g.yaw_kd, 0, kInf);
  if (!vertical) {  // W7-W8 and W10 act on the tip's height, which a planar plant has not
    const std::string plane = plant_names_where([](const PlantModule& p) { return p.slip == SlipFreedom::wall_plane; });
    for (const char* key : {"vertical_kp", "vertical_kd", "max_contact_pitch", "contact_pitch_kp", "contact_pitch_kd",
                            "step_gain", "step_offset", "max_step_tilt", "step_tolerance"})
      if (w.has(key))
        w.fail(key, "is only for a plant whose tip moves up and down the wall (" + plane + "): plant " + s.plant +
                        "'s tip keeps its height");
    return g;
  }
  g.vertical_kp = w.number("vertical_kp", g.vertical_kp, 0, kInf);
  g.vertical_kd = w.number("vertical_kd", g.vertical_kd, 0, kInf);
  g.max_contact_pitch = w.number("max_contact_pitch", g.max_contact_pitch, 0, 1.0);
  g.contact_pitch_kp = w.number("contact_pitch_kp", g.contact_pitch_kp, 0, kInf);
  g.contact_pitch_kd = w.number("contact_pitch_kd", g.contact_pitch_kd, 0, kInf);
  g.step_gain = w.number("step_gain", g.step_gain, 0, kInf);
  g.step_offset = w.number("step_offset", g.step_offset, 0, 1.0);
  g.max_step_tilt = w.number("max_step_tilt", g.max_step_tilt, 0, 1.0);
  g.step_tolerance = w.number("step_tolerance", g.step_tolerance, 0, kInf);
  return g;
}

}  // namespace

ControllerModule wall_slide_controller_module() {
  ControllerModule m;
  m.name = "wall-slide";
  m.description =
      "the contact controller inside the wall-traversal law (W1-W10): slides the tip while the planned brake "
      "mu_s(t) is released (section 10.1)";
  m.keys = {"release_below", "kp", "kd", "max_roll", "roll_kp", "roll_kd", "yaw_kp", "yaw_kd", "vertical_kp",
            "vertical_kd", "max_contact_pitch", "contact_pitch_kp", "contact_pitch_kd", "step_gain", "step_offset",
            "max_step_tilt", "step_tolerance"};
  m.parse = [](const MapReader* c, Scenario& s) -> std::any {
    return read_wall_slide(c, s, plant_of(s).slip == SlipFreedom::wall_plane);
  };
  m.make = [](const Scenario& s) -> std::unique_ptr<Controller> {
    const PlantModule& plant = plant_of(s);
    const bool vertical = plant.slip == SlipFreedom::wall_plane;
    const auto& contact = *find_controller("contact");  // the core's contact controller, inside
    return std::make_unique<WallSlideController>(
        contact.make(s), s.vehicle.contact_distance, vertical ? &s.controller.model : nullptr,
        options_or_default<WallSlideConfig>(s.controller.options, "controller wall-slide"),
        plant.static_friction ? plant.static_friction(s) : Schedule(kDefaultStaticFriction));
  };
  m.needs_slip = true;
  return m;
}

WallSlideController::WallSlideController(std::unique_ptr<Controller> inner, double arm_length, const VehicleParams* model,
                                         const WallSlideConfig& gains, Schedule brake)
    : inner_(std::move(inner)),
      r_(arm_length),
      tip_weight_(model ? model->end_effector_mass * kGravity : std::numeric_limits<double>::quiet_NaN()),
      weight_(model ? (model->mass + model->end_effector_mass) * kGravity : std::numeric_limits<double>::quiet_NaN()),
      g_(gains),
      brake_(std::move(brake)) {}

Command WallSlideController::update(double t, const Measurement& y, const Setpoints& sp) {
  const bool vertical = !std::isnan(weight_);
  const double s_theta = std::sin(y.contact_pitch), c_theta = std::cos(y.contact_pitch);
  const Trig trig{s_theta, c_theta, tilt_of(y)};
  const double tip_z = y.z - r_ * s_theta, tip_z_rate = y.vz - r_ * c_theta * y.contact_pitch_rate;  // W3
  const double theta_hold = vertical ? -std::atan(tip_weight_ / std::max(sp.force, 0.1)) : 0.0;       // W7's first term
  const bool stepping = vertical && g_.step_gain > 0;
  const bool released = brake_(t) < g_.release_below;
  if (!released || stepping) {
    if (!vertical) return inner_->update(t, y, sp);
    const double error = sp.altitude - tip_z;  // W10: the step's tilt, towards the target
    const double step = !stepping || std::abs(error) <= g_.step_tolerance
                            ? 0.0
                            : -std::copysign(std::min(g_.step_offset + g_.step_gain * std::abs(error), g_.max_step_tilt), error);
    Setpoints held = sp;
    held.altitude = tip_z + r_ * std::sin(theta_hold + step);  // W9: ride at the angle that carries the tip
    if (!released) return inner_->update(t, y, held);
    Command c = inner_->update(t, y, held);
    slide_along(y, sp, trig, c);
    return c;
  }
  Command c = inner_->update(t, y, sp);
  slide_along(y, sp, trig, c);
  if (vertical) {
    const double lift = g_.vertical_kp * (sp.altitude - tip_z) - g_.vertical_kd * tip_z_rate;
    const double theta_sp = theta_hold + std::clamp(lift, -g_.max_contact_pitch, g_.max_contact_pitch);  // W7
    const double hold = g_.contact_pitch_kp * (theta_sp - y.contact_pitch) - g_.contact_pitch_kd * y.contact_pitch_rate;
    c.thrust = (weight_ + std::clamp(hold, -0.4 * weight_, 0.4 * weight_)) / trig.tilt;  // W8
  }
  return c;
}

void WallSlideController::slide_along(const Measurement& y, const Setpoints& sp, const Trig& trig, Command& c) const {
  const double s_theta = trig.s_theta, c_theta = trig.c_theta;
  const double s_psi = std::sin(y.contact_yaw), c_psi = std::cos(y.contact_yaw);
  const double tip = y.y + r_ * c_theta * s_psi;                                                                       // W1
  const double tip_rate = y.vy + r_ * c_theta * c_psi * y.contact_yaw_rate - r_ * s_theta * s_psi * y.contact_pitch_rate;  // W2
  const double roll_sp = -std::clamp(g_.kp * (sp.lateral - tip) - g_.kd * tip_rate, -g_.max_roll, g_.max_roll);  // W4
  c.torque_roll = g_.roll_kp * (roll_sp - y.roll) - g_.roll_kd * y.roll_rate;                                   // W5
  c.torque_yaw = -(g_.yaw_kp * y.contact_yaw + g_.yaw_kd * y.contact_yaw_rate) / trig.tilt;                         // W6
}

}  // namespace wallpush::sliding
