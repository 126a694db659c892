// wallpush/sliding/wall_slide.hpp: a simple, replaceable wall-traversal controller (report
// section 10.1, generalised to the wall plane) around the full contact controller, registered
// as `controller.type: wall-slide` (its gains are keys of the `controller:` block) for the
// plants whose tip slips (PlantModule::slip: spring2d along the wall, spring3d on the plane).
//
// The brake is planned, not sensed: the controller is given the scenario's mu_s(t) schedule (the
// same one the plant uses, as if the controller commanded the brake; Command is unchanged) and
// slides only while mu_s(t) < release_below. The targets are the tip's: setpoints.lateral is
// the tip's y and, while sliding, setpoints.altitude the tip's z (with the brake on it is the
// centre of mass's height, as for the contact controller).
//   brake on : the contact controller, unchanged (it needs the sticking contact: roll turns the
//              vehicle about the contact point, eq. 8).
//   released, along the wall (y): the tip slides, so roll no longer turns the vehicle about it;
//              the lateral thrust moves the whole vehicle, and the arm, stiff in yaw, the tip.
//              With the tip sliding, a compressed arm at contact yaw Psi puts the torque
//              r N (S_Psi - mu_k C_Psi sign v) on the vehicle's yaw, unstable with gradient r N
//              (3.6 N m/rad at 7.27 N), so yaw is held by the yaw torque with yaw_kp > r N.
//   released, up the wall (z; spring3d): the arm turns freely on the servo hinge in the
//              vertical plane, so it pushes the tip only along itself: with compression C the
//              tip feels -C S_Theta vertically (Theta > 0: the vehicle above the tip). A pushed
//              stick on a slippery wall falls away: with the vehicle still, a tip of mass m_e
//              leaves Theta = 0 at the rate sqrt(C / (m_e r)) (12 rad/s at 2.4 N), faster than
//              the contact controller's altitude loop (6 rad/s). So while sliding the thrust
//              holds the contact pitch itself (W8; its stiffness cp_kp, N/rad, must exceed
//              the fall's M C / m_e), at the angle that carries the
//              tip's weight m_e g at the force setpoint (tan Theta = -m_e g / F_sp), tilted by
//              the tip's height error (W7): quasi-statically the tip's balance keeps Theta at
//              that angle, so W7's tilt is an altitude PD on the tip of stiffness
//              cp_kp vertical_kp (N/m).
//     y_tip  = y + r C_Theta S_Psi                                  (W1, tip estimate)
//     y_tip' = vy + r C_Theta C_Psi Psi' - r S_Theta S_Psi Theta'   (W2)
//     z_tip  = z - r S_Theta,  z_tip' = vz - r C_Theta Theta'       (W3)
//     phi_sp = -clamp(kp (y_sp - y_tip) - kd y_tip', -max_roll, max_roll)   (W4, F_y' = -S_phi T)
//     tau_phi = roll_kp (phi_sp - phi) - roll_kd phi'                        (W5)
//     tau_psi = -(yaw_kp Psi + yaw_kd Psi') / (C_theta C_phi)  (W6, eq. 3's projection undone)
//     Theta_sp = -atan(m_e g / F_sp)
//                + clamp(vertical_kp (z_sp - z_tip) - vertical_kd z_tip', -max_contact_pitch, max_contact_pitch)   (W7)
//     T = ((m + m_e) g + clamp(cp_kp (Theta_sp - Theta) - cp_kd Theta', +-0.4 (m + m_e) g)) / (C_theta C_phi)   (W8)
//   brake on (spring3d): the contact controller with its altitude setpoint at
//     z_tip + r S(-atan(m_e g / F_sp))                                       (W9)
//   so the vehicle always rides at the angle that carries the tip's weight and the release
//   finds the tip balanced (released at Theta = 0, an unsupported tip falls at ~g).
//   W7-W8 do not carry the tip up (spring3d/README.md): with the tip sliding, a thrust change dT
//   (body pitch p, tan p ~ F / (M g)) compresses the arm by S_p dT, which pushes the tip up by
//   S_p |S_Theta| dT: at the balance (|S_Theta| ~ m_e g / F) the tip accelerates by about as
//   much as the vehicle (C_p dT / M), so the thrust has no first-order authority over Theta.
//   With the brake on the tip is held and the thrust turns the vehicle about it as usual.
// Stepping (spring3d, `step_gain` > 0; W7-W8 off): the brake is released in short pulses (the
//   scenario's schedule), and the contact controller rides the vehicle at the tilted angle
//     e = z_sp - z_tip;  tilt = 0 if |e| <= step_tolerance, else
//     tilt = -sgn(e) min(step_offset + step_gain |e|, max_step_tilt)                        (W10)
//     altitude setpoint = z_tip + r S(-atan(m_e g / F_sp) + tilt)   (W9 with W10's tilt)
//   both with the brake on and released; W1-W6 act while released. Tilted below the tip
//   (tilt < 0), the arm pushes the tip up by about C |tilt|; with the brake on the tip holds,
//   released it slides up until the brake stops it; the step shrinks with e.
// The pitch torque stays the contact controller's (eq. 27: the force), and so does the thrust
// along the wall only (spring2d).
// On the planar spring2d plant (seen from above: no height) W7-W8 and W10 are off (`vertical`
// false; their keys are refused) and W1-W6, with Theta = Theta' = 0, are section 10.1's controller.
#pragma once

#include <string_view>

#include <memory>

#include "wallpush/controller.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/schedule.hpp"
#include "wallpush/vehicle.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::sliding {


/// The wall-slide controller's gains (`controller.type: wall-slide`), around the contact
/// controller of the same `controller:` block. Released brake = mu_s(t) of the plant's friction
/// schedule below `release_below` (the controller plans the brake).
struct WallSlideConfig {
  double release_below = 0.3; ///< mu_s under which the brake counts as released (slide mode)
  double kp = 1.5;            ///< roll setpoint per m of lateral tip error, rad/m
  double kd = 1.0;            ///< roll setpoint per m/s of tip velocity, rad s/m
  double max_roll = 0.03;     ///< largest |roll setpoint| while sliding, rad
  double roll_kp = 3.0;       ///< roll PD while sliding, N m/rad
  double roll_kd = 0.4;       ///< N m s/rad
  double yaw_kp = 6.0;        ///< contact-yaw hold while sliding, N m/rad (> N r: see the header)
  double yaw_kd = 0.8;        ///< N m s/rad
  double vertical_kp = 0.135;  ///< contact-pitch tilt per m of vertical tip error, rad/m (W7)
  double vertical_kd = 0.045;  ///< rad s/m
  double max_contact_pitch = 0.05;  ///< largest |W7 tilt| while sliding, rad
  double contact_pitch_kp = 400;   ///< W8 contact-pitch stiffness while sliding, N/rad (> M C / m_e: see the header)
  double contact_pitch_kd = 20;    ///< W8 damping, N s/rad
  double step_gain = 0;        ///< W10 stepping in height: step tilt per m of vertical tip error, rad/m; 0: off (W7-W8)
  double step_offset = 0.1;    ///< W10 tilt at zero error (beyond the released cone, mu_s), rad
  double max_step_tilt = 0.2;  ///< largest |W10 tilt|, rad
  double step_tolerance = 0.002;  ///< W10 tilt is 0 within this vertical tip error, m
};

/// The `controller.type: wall-slide` module: its keys in the `controller:` block (the W-gains;
/// the W7-W8 and W10 keys only on a plant whose tip moves on the wall plane), the contact
/// controller inside, the plant's mu_s(t) as the planned brake. Needs a plant whose tip slips.
ControllerModule wall_slide_controller_module();

/// The wall-slide controller (W1-W10): the contact controller `inner` while mu_s(t) >=
/// release_below (W9, W10), the released-brake slide law otherwise (W1-W8, or W1-W6 and W10).
class WallSlideController : public Controller {
 public:
  /// `inner`: the contact controller to wrap; `arm_length`: r, m; `model`: the controller's
  /// model of the vehicle (its weights for W7-W8), or null on a planar plant (W7-W8 off);
  /// `brake`: mu_s(t).
  WallSlideController(std::unique_ptr<Controller> inner, double arm_length, const VehicleParams* model,
                      const WallSlideConfig& gains, Schedule brake);
  std::string name() const override { return "wall-slide+" + inner_->name(); }
  double period() const override { return inner_->period(); }
  void reset() override { inner_->reset(); }
  Command update(double t, const Measurement& y, const Setpoints& sp) override;

 private:
  std::unique_ptr<Controller> inner_;
  double r_;
  double tip_weight_, weight_;  ///< m_e g and (m + m_e) g of the model, N; NaN: W7-W8 off
  WallSlideConfig g_;
  Schedule brake_;

  /// The measurement's trigonometry that W2-W3, W6 and W8 share, computed once per update.
  struct Trig {
    double s_theta, c_theta;  ///< sin and cos of the contact pitch Theta (W1-W3)
    double tilt;              ///< max(C_theta C_phi, 0.1): the thrust's vertical share (W6, W8)
  };
  /// W1-W6: roll moves the vehicle along the wall, the yaw torque holds contact yaw (into `c`).
  void slide_along(const Measurement& y, const Setpoints& sp, const Trig& trig, Command& c) const;
};

}  // namespace wallpush::sliding
