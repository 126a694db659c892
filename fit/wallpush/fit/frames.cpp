// wallpush/fit/frames.cpp: quaternion_to_euler, euler_to_quaternion (Eigen).
#include "wallpush/fit/frames.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace wallpush::fit {

void quaternion_to_euler(const QuaternionMap& q, double w, double x, double y, double z, double* roll,
                         double* pitch, double* yaw) {
  // Divided by the largest component first: the squared norm of 1e200 (or 1e-200) components
  // overflows (underflows) and normalized() would return them unchanged.
  const double m = std::max({std::abs(w), std::abs(x), std::abs(y), std::abs(z)});
  Eigen::Matrix3d R = Eigen::Quaterniond(w / m, x / m, y / m, z / m).normalized().toRotationMatrix();
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  if (q.frame == "frd") A = Eigen::Vector3d(1, -1, -1).asDiagonal();  // NED/FRD -> x, -y, -z
  else if (q.frame == "motive") A << 1, 0, 0, 0, 0, -1, 0, 1, 0;      // x = X, y = -Z, z = Y (up)
  R = A * R * A.transpose();
  *yaw = std::atan2(R(1, 0), R(0, 0)) - q.wall_yaw;
  *yaw = std::remainder(*yaw, 2 * std::numbers::pi);
  *pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  *roll = std::atan2(R(2, 1), R(2, 2));
}

std::array<double, 4> euler_to_quaternion(std::string_view order, const std::array<double, 3>& angles) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t i = 0; i < 3 && i < order.size(); ++i) {
    const Eigen::Vector3d axis = order[i] == 'X' ? Eigen::Vector3d::UnitX()
                                 : order[i] == 'Y' ? Eigen::Vector3d::UnitY()
                                                   : Eigen::Vector3d::UnitZ();
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angles[i], axis));  // intrinsic: about the moved axes
  }
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace wallpush::fit
