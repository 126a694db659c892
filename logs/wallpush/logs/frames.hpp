// wallpush/logs/frames.hpp: attitude quaternions of the mapped streams (flu, frd, motive frame
// conventions) as the simulator's roll, pitch and contact yaw.
#pragma once

#include <array>
#include <string_view>

#include "wallpush/logs/mapping.hpp"

namespace wallpush::logs {

/// Euler angles (ZYX: yaw psi, pitch theta, roll phi) of a body in W from a quaternion in the
/// given frame convention; yaw is relative to q.wall_yaw, in (-pi, pi]. The quaternion need not
/// be normalised (any non-zero scale, even near the double range).
void quaternion_to_euler(const QuaternionMap& q, double w, double x, double y, double z, double* roll,
                         double* pitch, double* yaw);

/// The unit quaternion {w, x, y, z} of Euler angles (rad) about the axes `order` (three of
/// 'X', 'Y', 'Z', e.g. "YXZ"), intrinsic: R = R_order[0](a[0]) R_order[1](a[1]) R_order[2](a[2]),
/// each rotation about the axes the previous ones moved (Motive's "relative" Euler angles).
std::array<double, 4> euler_to_quaternion(std::string_view order, const std::array<double, 3>& angles);

// Writing attitudes and positions as an instrument does (the lab-log writer's real layouts), the
// inverses of the conversions above, and the contact pitch a motion-capture position gives:
//   F1  R_W = Rz(yaw + wall_yaw) Ry(pitch) Rx(roll)            (W: x wall normal, z up)
//   F2  R_F = A^T R_W A,  p_F = A^T p_W                         (A of the frame: flu I;
//       frd diag(1, -1, -1); motive [[1,0,0],[0,0,-1],[0,1,0]], x = X, y = -Z, z = Y)
//   F3  R = Ry(a) Rx(b) Rz(c) (intrinsic YXZ, Motive's "YXZ"):
//       b = asin(-R_12), a = atan2(R_02, R_22), c = atan2(R_10, R_11)
//   F4  the rigid model's centre of mass p = c - r u, u = [C_Theta C_Psi, C_Theta S_Psi, -S_Theta]
//       (rigid_model.hpp), so with d = p - c in W:  Theta = atan2(d_z, hypot(d_x, d_y))

/// The quaternion {w, x, y, z} of roll, pitch and yaw (rad) in q's frame convention (F1, F2):
/// quaternion_to_euler of it gives the angles back.
std::array<double, 4> euler_to_frame_quaternion(const QuaternionMap& q, double roll, double pitch, double yaw);

/// Intrinsic Y-X-Z Euler angles {a, b, c} (rad) of a unit quaternion {w, x, y, z} (F3), the
/// inverse of euler_to_quaternion("YXZ", ...).
std::array<double, 3> quaternion_to_euler_yxz(const std::array<double, 4>& q);

/// A point in W (x wall normal, z up) in Motive's Y-up frame, and back (F2), m.
std::array<double, 3> w_to_motive(const std::array<double, 3>& p);
std::array<double, 3> motive_to_w(const std::array<double, 3>& p);

/// The contact pitch Theta (rad) of a centre of mass at `body` with the contact point at
/// `contact`, both in Motive's frame, m (F4).
double contact_pitch_from_position(const std::array<double, 3>& body, const std::array<double, 3>& contact);

}  // namespace wallpush::logs
