// wallpush/divergence.hpp: the rule that ends a run as diverged, written once for the scalar
// loop (simulation.hpp) and the lock-step kernel.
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

/// The rule above for contact yaw, contact pitch, roll and pitch (rad).
constexpr Divergence divergence_of(double contact_yaw, double contact_pitch, double roll, double pitch,
                                   double limit) {
  const auto mag = [](double v) { return v < 0 ? -v : v; };
  return mag(contact_yaw) > limit     ? Divergence::contact_yaw
         : mag(contact_pitch) > limit ? Divergence::contact_pitch
         : mag(roll) > limit          ? Divergence::roll
         : mag(pitch) > std::numbers::pi / 2 ? Divergence::pitch
                                             : Divergence::none;
}

}  // namespace wallpush
