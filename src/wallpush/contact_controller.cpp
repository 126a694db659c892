// wallpush/contact_controller.cpp: eqs. 11, 19, 27, 28 and the altitude loop (see header).
#include "wallpush/contact_controller.hpp"

#include <algorithm>
#include <cmath>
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
