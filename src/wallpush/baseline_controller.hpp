// wallpush/baseline_controller.hpp: the free-flight controller of the preliminary experiments
// (report section 2): a world-frame position PD whose setpoint lies slightly into the wall,
// and the free-flight attitude PD, with no knowledge of the contact.
//
// Position loop (W frame), desired force on the centre of mass:
//   F = m (kp_p (p_sp - p) - kd_p v) + [0, 0, m g],
//   p_sp = p_rest + [F_sp / (m kp_p), y_sp, z_sp]   (the offset into the wall that, at rest,
//                                                  makes the position loop push with F_sp)
// Attitude setpoints in the heading frame (yaw psi): F_h = Rz(-psi) F,
//   theta_sp = atan2(F_h,x, F_h,z),  phi_sp = -asin(F_h,y / |F|),  T = |F|
//   (in this model thrust at roll phi pushes along -y: F_y' = -S_phi T, eq. 5)
// Attitude PD: tau_phi = kp_a (phi_sp - phi) - kd_a phi',  likewise pitch (eq. 27 gains),
//   tau_psi = kp_y (psi_sp - psi) - kd_y psi',  psi_sp = Psi_sp (facing the wall).
#pragma once

#include "wallpush/controller.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// Free-flight gains, SI units.
struct BaselineGains {
  double position_kp = 2.0;  ///< 1/s^2 (acceleration per metre of error; 1.4 rad/s)
  double position_kd = 2.0;  ///< 1/s (damping ratio 0.7)
  double attitude_kp = 12.9; ///< roll and pitch, N m/rad (eq. 27)
  double attitude_kd = 2.0;  ///< roll and pitch, N m s/rad (eq. 27)
  double yaw_kp = 0.5;       ///< N m/rad
  double yaw_kd = 0.2;       ///< N m s/rad
};

/// The section 2 baseline: position and attitude control as in free flight.
class BaselineController : public Controller {
 public:
  BaselineController(const VehicleParams& model, const BaselineGains& gains, double period);
  std::string name() const override { return "baseline"; }
  double period() const override { return period_; }
  Command update(double t, const Measurement& y, const Setpoints& sp) override;

 private:
  VehicleParams model_;
  BaselineGains g_;
  double period_;
};

/// Registry entry (registry.hpp): `controller.type: baseline`, keys `baseline:` (BaselineGains);
/// it uses no contact-yaw gains and is not meant to hold a push (section 2).
ControllerModule baseline_controller_module();

}  // namespace wallpush
