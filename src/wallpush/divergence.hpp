// wallpush/divergence.hpp: the rule that ends a run as diverged, written once for the scalar
// loop (simulation.hpp) and the lock-step kernel (detail/lockstep_batch.hpp).
//
// After each plant step, with the limit L = `divergence_angle` (rad), the first that holds:
//   |Psi| > L -> contact_yaw,  |Theta| > L -> contact_pitch,  |phi| > L -> roll,
//   |theta| > pi/2 -> pitch (the vehicle turned over towards or away from the wall).
// (A non-finite state is caught before this rule, as a numerical failure.)
#pragma once

#include <numbers>

namespace wallpush {

/// Why a run diverged (none while it holds).
enum class Divergence : int { none = 0, contact_yaw, contact_pitch, roll, pitch };

/// The quantity's name in summary.json and runs.csv ("" for none).
constexpr const char* divergence_name(Divergence d) {
  constexpr const char* names[] = {"", "contact_yaw", "contact_pitch", "roll", "pitch"};
  return names[static_cast<int>(d)];
}

/// The pitch beyond which the vehicle has turned over, rad.
inline constexpr double kPitchDivergence = std::numbers::pi / 2;

/// The rule's four tests, each true when its quantity left its bound.
struct DivergenceTests {
  bool contact_yaw, contact_pitch, roll, pitch;
  /// The rule above for contact yaw, contact pitch, roll and pitch (rad) with the limit L.
  static constexpr DivergenceTests of(double contact_yaw, double contact_pitch, double roll, double pitch,
                                      double limit) {
    const auto mag = [](double v) { return v < 0 ? -v : v; };
    return {mag(contact_yaw) > limit, mag(contact_pitch) > limit, mag(roll) > limit, mag(pitch) > kPitchDivergence};
  }
  /// Whether any holds, branch-free (the lock-step kernel's test of all its lanes).
  constexpr bool any() const { return contact_yaw | contact_pitch | roll | pitch; }
  /// The first that holds, in the rule's order.
  constexpr Divergence first() const {
    return contact_yaw     ? Divergence::contact_yaw
           : contact_pitch ? Divergence::contact_pitch
           : roll          ? Divergence::roll
           : pitch         ? Divergence::pitch
                           : Divergence::none;
  }
};

/// The rule above for contact yaw, contact pitch, roll and pitch (rad): why the run diverged.
constexpr Divergence divergence_of(double contact_yaw, double contact_pitch, double roll, double pitch,
                                   double limit) {
  return DivergenceTests::of(contact_yaw, contact_pitch, roll, pitch, limit).first();
}

}  // namespace wallpush
