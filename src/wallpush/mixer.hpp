// wallpush/mixer.hpp: the X-quadrotor mixer and motor saturation.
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
// is M f_clipped: what the plant receives is what the motors can give. Inverse of M:
//   f0 = T/4 - r - p + y,  f1 = T/4 + r + p + y,  f2 = T/4 + r - p - y,  f3 = T/4 - r + p - y,
//   r = tau_phi / (4 a), p = tau_theta / (4 a), y = tau_psi / (4 c).
// Written once (mix_deliver) on a generic scalar for the Mixer (double) and the lock-step kernel.
#pragma once

#include <array>
#include <limits>

#include "wallpush/contact_law.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// The mixer's constants: a = l_arm / sqrt 2 (m), c (m), and the motor range [lo, hi] (N):
/// [0, f_max] with saturation, (-inf, inf) without (nothing is ever clipped).
struct MixerCoefficients {
  double a, c, lo, hi;
};

/// Motor thrusts f0..f3 (N) that produce u exactly (the inverse of M above).
template <class T>
[[gnu::always_inline]] inline std::array<T, 4> mix_motors(const MixerCoefficients& m, const CommandOf<T>& u) {
  const T tt = u.thrust / T(4.0), rr = u.torque_roll / T(4.0 * m.a), pp = u.torque_pitch / T(4.0 * m.a),
          yy = u.torque_yaw / T(4.0 * m.c);
  return {tt - rr - pp + yy, tt + rr + pp + yy, tt + rr - pp - yy, tt - rr + pp - yy};
}

/// Thrust and torques M f of motor thrusts f (N).
template <class T>
[[gnu::always_inline]] inline CommandOf<T> unmix_motors(const MixerCoefficients& m, const std::array<T, 4>& f) {
  return {f[0] + f[1] + f[2] + f[3], T(m.a) * (-f[0] + f[1] + f[2] - f[3]), T(m.a) * (-f[0] + f[1] - f[2] + f[3]),
          T(m.c) * (f[0] + f[1] - f[2] - f[3])};
}

/// The command the motors deliver for command u: each motor clipped to [lo, hi]; `clipped` is
/// set to true when one was (the delivered command is then M f_clipped, else u itself).
template <class T, class Bool>
[[gnu::always_inline]] inline CommandOf<T> mix_deliver(const MixerCoefficients& m, const CommandOf<T>& u,
                                                       Bool& clipped) {
  const std::array<T, 4> f = mix_motors(m, u);
  const auto clamp = [&m](const T& v) {
    const T up = v < T(m.lo) ? T(m.lo) : v;
    return T(m.hi) < up ? T(m.hi) : up;
  };
  const std::array<T, 4> c{clamp(f[0]), clamp(f[1]), clamp(f[2]), clamp(f[3])};
  const bool any = (c[0] != f[0]) | (c[1] != f[1]) | (c[2] != f[2]) | (c[3] != f[3]);
  clipped = any;
  const CommandOf<T> d = unmix_motors(m, c);  // field by field: a blend, no branch, in the kernel
  return {any ? d.thrust : u.thrust, any ? d.torque_roll : u.torque_roll, any ? d.torque_pitch : u.torque_pitch,
          any ? d.torque_yaw : u.torque_yaw};
}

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
  /// The constants mix_deliver uses.
  MixerCoefficients coefficients() const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {a_, c_, saturation_ ? 0.0 : -inf, saturation_ ? f_max_ : inf};
  }

 private:
  double a_, c_, f_max_;
  bool saturation_;
};

}  // namespace wallpush
