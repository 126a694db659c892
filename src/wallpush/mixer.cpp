// wallpush/mixer.cpp: inversion of the X mixer (see mixer.hpp for the layout).
#include "wallpush/mixer.hpp"

#include <cmath>

namespace wallpush {

Mixer::Mixer(const VehicleParams& v, bool saturation)
    : a_(v.arm_length / std::sqrt(2.0)), c_(v.yaw_moment_coefficient), f_max_(v.max_motor_thrust),
      saturation_(saturation) {}

std::array<double, 4> Mixer::motor_thrusts(const Command& u) const {
  return mix_motors(coefficients(), u);
}

Command Mixer::from_motors(const std::array<double, 4>& f) const {
  return unmix_motors(coefficients(), f);
}

Command Mixer::deliver(const Command& u, bool* saturated) const {
  bool clipped = false;
  const Command d = mix_deliver(coefficients(), u, clipped);
  if (saturated) *saturated = clipped;
  return d;
}

}  // namespace wallpush
