// wallpush/mixer.hpp: the X-quadrotor mixer and motor saturation (issue: actuators).
//
// Motors at (+-a, +-a) in the body frame, a = l_arm / sqrt(2), numbered
//   0: front-right (+a,-a), spin s=+1     1: rear-left (-a,+a), s=+1
//   2: front-left  (+a,+a), s=-1          3: rear-right (-a,-a), s=-1
// Each motor i gives thrust f_i >= 0 along body z and a drag torque s_i c f_i about body z
// (c = yaw_moment_coefficient, m). Then
//   [T, tau_phi, tau_theta, tau_psi]^T = M f,   M = [1 1 1 1; y_i; -x_i; c s_i]
//   (tau_phi = sum y_i f_i, tau_theta = -sum x_i f_i: thrust at the rear pitches the nose
//    towards the wall).
// The command is inverted exactly, each f_i clipped to [0, f_max], and the delivered command
// is M f_clipped: what the plant receives is what the motors can give.
#pragma once

#include <array>

#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// Maps thrust and torques to four motor thrusts and back, with optional clipping.
class Mixer {
 public:
  Mixer(const VehicleParams& v, bool saturation);

  /// Motor thrusts (N) that produce the command exactly (may lie outside [0, f_max]).
  std::array<double, 4> motor_thrusts(const Command& c) const;

  /// The command the motors deliver: motor thrusts clipped to [0, f_max] when saturation is
  /// on (else the command itself). `saturated` is set when any motor was clipped.
  Command deliver(const Command& c, bool* saturated) const;

  /// Thrust and torques produced by the given motor thrusts.
  Command from_motors(const std::array<double, 4>& f) const;

  double max_motor_thrust() const { return f_max_; }
  bool saturation() const { return saturation_; }

 private:
  double a_, c_, f_max_;
  bool saturation_;
};

}  // namespace wallpush
