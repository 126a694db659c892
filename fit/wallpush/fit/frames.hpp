// wallpush/fit/frames.hpp: attitude quaternions of the mapped streams (flu, frd, motive frame
// conventions) as the simulator's roll, pitch and contact yaw.
#pragma once

#include <array>
#include <string_view>

#include "wallpush/fit/mapping.hpp"

namespace wallpush::fit {

/// Euler angles (ZYX: yaw psi, pitch theta, roll phi) of a body in W from a quaternion in the
/// given frame convention; yaw is relative to q.wall_yaw, in (-pi, pi]. The quaternion need not
/// be normalised (any non-zero scale, even near the double range).
void quaternion_to_euler(const QuaternionMap& q, double w, double x, double y, double z, double* roll,
                         double* pitch, double* yaw);

/// The unit quaternion {w, x, y, z} of Euler angles (rad) about the axes `order` (three of
/// 'X', 'Y', 'Z', e.g. "YXZ"), intrinsic: R = R_order[0](a[0]) R_order[1](a[1]) R_order[2](a[2]),
/// each rotation about the axes the previous ones moved (Motive's "relative" Euler angles).
std::array<double, 4> euler_to_quaternion(std::string_view order, const std::array<double, 3>& angles);

}  // namespace wallpush::fit
