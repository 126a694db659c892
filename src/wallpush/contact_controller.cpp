// wallpush/contact_controller.cpp: eqs. 11, 19, 27, 28 and the altitude loop (see header).
#include "wallpush/contact_controller.hpp"

#include "wallpush/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wallpush {

ContactLaw contact_law_of(const VehicleParams& model, const ContactGains& g) {
  if (!g.K.allFinite() || !g.N.allFinite())
    throw std::invalid_argument("the contact controller's gains K and N are unset or not finite: design them "
                                "(design_contact_yaw, resolve_gains) or give them");
  ContactLaw law{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 4; ++j) law.K[i][j] = g.K(i, j);
    for (int j = 0; j < 2; ++j) law.N[i][j] = g.N(i, j);
  }
  law.pitch_kp = g.pitch_kp;
  law.pitch_kd = g.pitch_kd;
  law.altitude_kp = g.altitude_kp;
  law.altitude_kd = g.altitude_kd;
  law.model_weight = model.mass * kGravity;
  return law;
}

ContactController::ContactController(const VehicleParams& model, const ContactGains& gains, double period)
    : model_(model), g_(gains), law_(contact_law_of(model, gains)), period_(period) {}

Command ContactController::update(double, const Measurement& y, const Setpoints& sp) {
  return contact_law(law_, y.contact_yaw, y.contact_yaw_rate, y.roll, y.roll_rate, y.pitch, y.pitch_rate, y.z, y.vz,
                     pitch_for_force(model_, sp.force), sp.contact_yaw, sp.altitude);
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
    thrust_ = contact_law(law_, y.contact_yaw, y.contact_yaw_rate, y.roll, y.roll_rate, y.pitch, y.pitch_rate, y.z,
                          y.vz, 0.0, sp.contact_yaw, sp.altitude)
                  .thrust;  // the torque form's thrust (its feed-forward), eq. 28 leaves it
  }
  Command c;  // inner proportional rate loops (fig. 13)
  c.thrust = thrust_;
  c.torque_roll = inner_.roll_rate * (roll_rate_sp_ - y.roll_rate);
  c.torque_yaw = inner_.yaw_rate * (yaw_rate_sp_ - y.yaw_rate);
  c.torque_pitch = inner_.pitch_rate * (pitch_rate_sp_ - y.pitch_rate);
  return c;
}

}  // namespace wallpush

// ---- registry entries --------------------------------------------------------------------

namespace wallpush {

ControllerModule contact_controller_module() {
  ControllerModule m;
  m.name = "contact";
  m.description = "the report's contact controller, torque form (fig. 9, eq. 19)";
  m.make = [](const Scenario& s) -> std::unique_ptr<Controller> {
    return std::make_unique<ContactController>(s.controller.model, s.controller.gains, 1.0 / s.controller.rate);
  };
  return m;
}

ControllerModule contact_rate_controller_module() {
  ControllerModule m;
  m.name = "contact-rate";
  m.description = "the contact controller in rate-setpoint form with inner rate loops (section 7.1, eq. 28)";
  m.keys = {"inner_rate", "rate_loop"};
  m.parse = [](const MapReader* c, Scenario& s) -> std::any {
    ContactRateOptions o;
    if (!c) return o;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    o.inner_rate = c->positive("inner_rate", o.inner_rate);
    check_whole_period(*c, "inner_rate", 1.0 / o.inner_rate, s.time_step, "the inner rate loop");
    const double ratio = o.inner_rate / s.controller.rate;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || ratio < 1 - 1e-9)
      c->fail("inner_rate", "must be a whole multiple of rate (" + format_number(s.controller.rate) + " Hz)");
    if (c->has("rate_loop")) {
      const MapReader g = c->map("rate_loop");
      o.rate_loop.roll_rate = g.number("roll_rate", 0, 0, kInf);
      o.rate_loop.yaw_rate = g.number("yaw_rate", 0, 0, kInf);
      o.rate_loop.pitch_rate = g.number("pitch_rate", 0, 0, kInf);
      g.finish();
    } else c->node("rate_loop");
    return o;
  };
  m.check_gains = [](const Scenario& s) {
    const auto& K = s.controller.gains.K;
    if (K(0, 3) == 0 || K(1, 1) == 0)
      throw InputError(s.file, 0, "controller.K", "the rate form divides by K4 and K6 (eq. 28): they must not be zero");
  };
  m.make = [](const Scenario& s) -> std::unique_ptr<Controller> {
    const auto o = options_or_default<ContactRateOptions>(s.controller.options, "contact-rate");
    return std::make_unique<ContactRateController>(s.controller.model, s.controller.gains, 1.0 / s.controller.rate,
                                                   1.0 / o.inner_rate, o.rate_loop);
  };
  return m;
}

}  // namespace wallpush
