// wallpush/mixer.cpp: inversion of the X mixer (see mixer.hpp for the layout).
#include "wallpush/mixer.hpp"

#include <algorithm>
#include <cmath>

namespace wallpush {

Mixer::Mixer(const VehicleParams& v, bool saturation)
    : a_(v.arm_length / std::sqrt(2.0)), c_(v.yaw_moment_coefficient), f_max_(v.max_motor_thrust),
      saturation_(saturation) {}

std::array<double, 4> Mixer::motor_thrusts(const Command& u) const {
  // Closed-form inverse of M for the layout in mixer.hpp:
  //   T = f0+f1+f2+f3, tau_phi = a(-f0 + f1 + f2 - f3), tau_theta = a(-f0 + f1 - f2 + f3),
  //   tau_psi = c(f0 + f1 - f2 - f3).
  const double t = u.thrust / 4.0, r = u.torque_roll / (4.0 * a_), p = u.torque_pitch / (4.0 * a_),
               y = u.torque_yaw / (4.0 * c_);
  return {t - r - p + y, t + r + p + y, t + r - p - y, t - r + p - y};
}

Command Mixer::from_motors(const std::array<double, 4>& f) const {
  return {f[0] + f[1] + f[2] + f[3], a_ * (-f[0] + f[1] + f[2] - f[3]), a_ * (-f[0] + f[1] - f[2] + f[3]),
          c_ * (f[0] + f[1] - f[2] - f[3])};
}

Command Mixer::deliver(const Command& u, bool* saturated) const {
  if (saturated) *saturated = false;
  if (!saturation_) return u;
  auto f = motor_thrusts(u);
  bool clipped = false;
  for (double& fi : f) {
    const double c = std::clamp(fi, 0.0, f_max_);
    clipped |= (c != fi);
    fi = c;
  }
  if (saturated) *saturated = clipped;
  return clipped ? from_motors(f) : u;
}

}  // namespace wallpush
