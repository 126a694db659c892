// wallpush/sim2d/wall_slide_controller.hpp: a simple, replaceable wall-traversal controller
// (report section 10.1) around the full contact controller.
//
// The brake is planned, not sensed: the controller is given the scenario's mu_s(t) schedule (the
// same one the plant uses, as if the controller commanded the brake; Command is unchanged) and
// slides only while mu_s(t) < release_below.
//   brake on : the contact controller, unchanged (it needs the sticking contact: roll turns the
//              vehicle about the contact point, eq. 8).
//   released : the tip slides, so roll no longer turns the vehicle about it; the lateral thrust
//              moves the whole vehicle instead. With the tip sliding, a compressed arm at contact
//              yaw Psi puts the torque r N (S_Psi - mu_k C_Psi sign v) on the vehicle's yaw,
//              unstable with gradient r N (3.6 N m/rad at 7.27 N), so yaw is held by the yaw
//              torque with yaw_kp > r N; thrust and pitch torque stay the contact controller's.
//     y_tip  = y + r S_Psi,  y_tip' = y' + r C_Psi Psi'          (tip estimate)
//     phi_sp = -clamp(kp (y_sp - y_tip) - kd y_tip', -max_roll, max_roll)   (F_y' = -S_phi T)
//     tau_phi = roll_kp (phi_sp - phi) - roll_kd phi'
//     tau_psi = -(yaw_kp Psi + yaw_kd Psi') / (C_theta C_phi)     (eq. 3's projection undone)
#pragma once

#include <memory>

#include "wallpush/controller.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::sim2d {

/// `wall_slide:` (plant: spring2d): the gains of the wall-slide controller wrapped around the
/// contact controller. Released brake = mu_s(t) of the
/// scenario's friction schedule below `release_below` (the controller plans the brake).
struct WallSlideConfig {
  bool enabled = false;       ///< true when the scenario has a `wall_slide:` block
  double release_below = 0.3; ///< mu_s under which the brake counts as released (slide mode)
  double kp = 1.5;            ///< roll setpoint per m of lateral tip error, rad/m
  double kd = 1.0;            ///< roll setpoint per m/s of tip velocity, rad s/m
  double max_roll = 0.03;     ///< largest |roll setpoint| while sliding, rad
  double roll_kp = 3.0;       ///< roll PD while sliding, N m/rad
  double roll_kd = 0.4;       ///< N m s/rad
  double yaw_kp = 6.0;        ///< contact-yaw hold while sliding, N m/rad (> N r: see the header)
  double yaw_kd = 0.8;        ///< N m s/rad
};


class WallSlideController : public Controller {
 public:
  /// `inner`: the contact controller to wrap; `arm_length`: r, m; `brake`: mu_s(t).
  WallSlideController(std::unique_ptr<Controller> inner, double arm_length, const WallSlideConfig& gains,
                      Schedule brake);
  std::string name() const override { return "wall-slide+" + inner_->name(); }
  double period() const override { return inner_->period(); }
  void reset() override { inner_->reset(); }
  Command update(double t, const Measurement& y, const Setpoints& sp) override;

 private:
  std::unique_ptr<Controller> inner_;
  double r_;
  WallSlideConfig g_;
  Schedule brake_;
};

}  // namespace wallpush::sim2d
