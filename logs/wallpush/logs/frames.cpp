// wallpush/logs/frames.cpp: quaternion_to_euler, euler_to_quaternion and their inverses (Eigen).
#include "wallpush/logs/frames.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace wallpush::logs {

namespace {
/// A of the frame convention (F2): W = A * frame.
Eigen::Matrix3d frame_matrix(const std::string& frame) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  if (frame == "frd") A = Eigen::Vector3d(1, -1, -1).asDiagonal();  // NED/FRD -> x, -y, -z
  else if (frame == "motive") A << 1, 0, 0, 0, 0, -1, 0, 1, 0;      // x = X, y = -Z, z = Y (up)
  return A;
}
}  // namespace

void quaternion_to_euler(const QuaternionMap& q, double w, double x, double y, double z, double* roll,
                         double* pitch, double* yaw) {
  // Divided by the largest component first: the squared norm of 1e200 (or 1e-200) components
  // overflows (underflows) and normalized() would return them unchanged.
  const double m = std::max({std::abs(w), std::abs(x), std::abs(y), std::abs(z)});
  Eigen::Matrix3d R = Eigen::Quaterniond(w / m, x / m, y / m, z / m).normalized().toRotationMatrix();
  const Eigen::Matrix3d A = frame_matrix(q.frame);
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


std::array<double, 4> euler_to_frame_quaternion(const QuaternionMap& q, double roll, double pitch, double yaw) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw + q.wall_yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();  // F1
  const Eigen::Matrix3d A = frame_matrix(q.frame);
  const Eigen::Quaterniond f(Eigen::Matrix3d(A.transpose() * R * A));  // F2
  return {f.w(), f.x(), f.y(), f.z()};
}

std::array<double, 3> quaternion_to_euler_yxz(const std::array<double, 4>& q) {
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return {std::atan2(R(0, 2), R(2, 2)), std::asin(std::clamp(-R(1, 2), -1.0, 1.0)), std::atan2(R(1, 0), R(1, 1))};  // F3
}

std::array<double, 3> w_to_motive(const std::array<double, 3>& p) { return {p[0], p[2], -p[1]}; }
std::array<double, 3> motive_to_w(const std::array<double, 3>& p) { return {p[0], -p[2], p[1]}; }

double contact_pitch_from_position(const std::array<double, 3>& body, const std::array<double, 3>& contact) {
  const auto b = motive_to_w(body), c = motive_to_w(contact);
  const double dx = b[0] - c[0], dy = b[1] - c[1], dz = b[2] - c[2];
  return std::atan2(dz, std::hypot(dx, dy));  // F4
}

}  // namespace wallpush::logs
