// wallpush/contact_controller.hpp: the report's full 3-D contact controller (section 5,
// fig. 9), in torque form and in the rate-setpoint form of section 7.1.
//
// The torque form is contact_law() of contact_law.hpp (one source with the lock-step kernel).
// Contact-yaw controller, eq. 19 (LQR gains K 2x4, N 2x2 from the design step):
//   [tau_phi, tau_psi]^T = N [Psi_sp, Psi_sp]^T - K [Psi, Psi', phi, phi']^T
// Pitch controller (force), eqs. 11 and 27:
//   theta_sp = arctan(F_sp / (m g)),  tau_theta = kp_theta (theta_sp - theta) - kd_theta theta'
// Contact-pitch controller (section 5.2): altitude PD with gravity feed-forward that
// compensates the attitude, in newtons (the report's eq. 26 gains are in the flight
// controller's normalised units, see report-notes):
//   T = (m g + kp_z (z_sp - z) - kd_z z') / (C_theta C_phi)
// Rate form, eq. 28 (outer loop at `rate`), closed by proportional inner rate loops at
// `inner_rate` with gains k_roll_rate, k_yaw_rate, k_pitch_rate:
//   phi'_sp = (N11 Psi_sp - K1 Psi - K2 Psi' - K3 phi) / K4
//   psi'_sp = (N22 Psi_sp - K5 Psi - K7 phi - K8 phi') / K6
//   theta'_sp = kp_theta (theta_sp - theta) / kd_theta
//   tau_phi = k_roll_rate (phi'_sp - phi'), tau_psi = k_yaw_rate (psi'_sp - psi'),
//   tau_theta = k_pitch_rate (theta'_sp - theta')
// With k_roll_rate = K4, k_yaw_rate = K6, k_pitch_rate = kd_theta and psi' = Psi' (rigid arm)
// this is algebraically the torque form.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "wallpush/contact_law.hpp"
#include "wallpush/controller.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// Gains of the contact controller, SI units.
struct ContactGains {
  /// eq. 19: rows tau_phi, tau_psi; N m/rad, N m s/rad. Unset (NaN) until designed
  /// (design_contact_yaw, resolve_gains) or given: a controller refuses unset gains.
  Eigen::Matrix<double, 2, 4> K = Eigen::Matrix<double, 2, 4>::Constant(std::numeric_limits<double>::quiet_NaN());
  /// eq. 25 setpoint scaling, N m/rad; unset (NaN) like K.
  Eigen::Matrix2d N = Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double pitch_kp = 12.9;         ///< eq. 27, N m/rad
  double pitch_kd = 2.0;          ///< eq. 27, N m s/rad
  /// Altitude (contact-pitch) PD, N/m and N s/m. Chosen by pole placement on eq. 18
  /// linearised with the feed-forward: Theta'' = -(r^2/I_Theta)(kp_z Theta + kd_z Theta'),
  /// I_Theta/r^2 = 1.512 kg for the report's vehicle; kp_z = 54 N/m, kd_z = 18 N s/m give a
  /// critically damped pair at 6 rad/s (omega h = 0.12 at 50 Hz), which holds the contact pitch
  /// within about 0.01 rad rms under the report's 20 dBW disturbance.
  double altitude_kp = 54.0;
  double altitude_kd = 18.0;
};

/// Gains and rate of the inner proportional rate loops of the rate form (section 7.1).
struct RateLoopGains {
  double roll_rate = 0.0;   ///< N m s/rad; 0 means K4
  double yaw_rate = 0.0;    ///< N m s/rad; 0 means K6
  double pitch_rate = 0.0;  ///< N m s/rad; 0 means pitch_kd
};

/// `controller:` keys of type contact-rate (its module's options).
struct ContactRateOptions {
  double inner_rate = 1000.0;  ///< inner rate-loop rate, Hz (a whole multiple of `rate`)
  RateLoopGains rate_loop;     ///< `rate_loop:` gains
};

/// The contact law's plain constants for gains g and the controller's vehicle model.
ContactLaw contact_law_of(const VehicleParams& model, const ContactGains& g);

/// Torque-form contact controller (fig. 9), updated every `period` seconds.
class ContactController : public Controller {
 public:
  /// `model`: the controller's idea of the vehicle (mass for eq. 11 and the feed-forward).
  /// Throws std::invalid_argument when the gains K or N are unset or not finite.
  ContactController(const VehicleParams& model, const ContactGains& gains, double period);
  std::string name() const override { return "contact"; }
  double period() const override { return period_; }
  Command update(double t, const Measurement& y, const Setpoints& sp) override;
  const ContactGains& gains() const { return g_; }
  /// The controller's vehicle model (its mass gives eq. 11 and the thrust feed-forward).
  const VehicleParams& model() const { return model_; }

 protected:
  VehicleParams model_;
  ContactGains g_;
  ContactLaw law_;  ///< g_ as contact_law() takes it
  double period_;
};

/// Rate-setpoint form (eq. 28) with inner proportional rate loops. period() is the inner loop
/// period; the outer law runs every `outer_every` inner updates.
class ContactRateController : public ContactController {
 public:
  ContactRateController(const VehicleParams& model, const ContactGains& gains, double outer_period,
                        double inner_period, const RateLoopGains& inner);
  std::string name() const override { return "contact-rate"; }
  double period() const override { return inner_period_; }
  void reset() override { count_ = 0; }
  Command update(double t, const Measurement& y, const Setpoints& sp) override;

 private:
  double inner_period_;
  long outer_every_;
  long count_ = 0;
  RateLoopGains inner_;
  double roll_rate_sp_ = 0, yaw_rate_sp_ = 0, pitch_rate_sp_ = 0, thrust_ = 0;
};

/// Registry entries (registry.hpp): `controller.type: contact` (no keys of its own) and
/// `contact-rate` (keys inner_rate, rate_loop: ContactRateOptions).
ControllerModule contact_controller_module();
ControllerModule contact_rate_controller_module();

}  // namespace wallpush
