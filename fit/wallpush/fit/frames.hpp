// wallpush/fit/frames.hpp: attitude quaternions of the mapped streams (flu, frd, motive frame
// conventions) as the simulator's roll, pitch and contact yaw.
#pragma once

#include "wallpush/fit/mapping.hpp"

namespace wallpush::fit {

/// Euler angles (ZYX: yaw psi, pitch theta, roll phi) of a body in W from a quaternion in the
/// given frame convention; yaw is relative to q.wall_yaw, in (-pi, pi]. The quaternion need not
/// be normalised (any non-zero scale, even near the double range).
void quaternion_to_euler(const QuaternionMap& q, double w, double x, double y, double z, double* roll,
                         double* pitch, double* yaw);

}  // namespace wallpush::fit
