// wallpush/multibody/multibody_coordinates.hpp: the multibody model's generalised coordinates
// from the angles a lab measures, in closed form on a generic scalar (double, Ceres jets): the
// inverse of (M1) and (M10) of multibody_model.hpp for the arm roll and the servo angle.
//
// Given contact yaw Psi, contact pitch Theta and the vehicle's ZYX Euler roll phi and pitch
// theta (rad), find the arm roll rho, the servo angle s and the Euler yaw psi = Psi + delta with
//   (C1) Rz(Psi) Ry(Theta) Rx(rho) Ry(s) = Rz(psi) Ry(theta) Rx(phi).
// A = Ry(-Theta) Rz(delta) Ry(theta) Rx(phi) equals Rx(rho) Ry(s), whose (0, 1) entry is zero:
//   (C2) a C_delta + b S_delta = c,   a = C_Theta S_theta S_phi,  b = -C_Theta C_phi,
//        c = S_Theta C_theta S_phi;
//        delta = atan2(b, a) + atan2(sqrt(a^2 + b^2 - c^2), c)   (the root that is 0 at phi = 0)
//   (C3) s = atan2(A_02, A_00),  rho = atan2(A_21, A_11),  with
//        A_00 = C_Theta C_delta C_theta + S_Theta S_theta
//        A_02 = C_Theta (C_delta S_theta C_phi + S_delta S_phi) - S_Theta C_theta C_phi
//        A_11 = S_delta S_theta S_phi + C_delta C_phi
//        A_21 = S_Theta (C_delta S_theta S_phi - S_delta C_phi) + C_Theta C_theta S_phi
// At phi = 0: delta = 0, rho = 0, s = theta - Theta. No solution when a^2 + b^2 < c^2 (attitudes
// far from pushing, e.g. |Theta| near pi/2 with a large roll).
#pragma once

#include <cmath>

namespace wallpush::multibody {

/// The coordinates (C1)-(C3) give: rad.
template <class T>
struct MultibodyCoordinates {
  T arm_roll;     ///< rho
  T servo_angle;  ///< s
  T yaw;          ///< the vehicle's ZYX Euler yaw psi
};

/// (C1)-(C3): rho, s and psi from contact yaw, contact pitch and the Euler roll and pitch (rad).
/// False when (C2) has no solution (out is then left unchanged).
template <class T>
bool multibody_coordinates(const T& contact_yaw, const T& contact_pitch, const T& roll, const T& pitch,
                           MultibodyCoordinates<T>* out) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T sT = sin(contact_pitch), cT = cos(contact_pitch);
  const T sp = sin(roll), cp = cos(roll), st = sin(pitch), ct = cos(pitch);
  const T a = cT * st * sp, b = -cT * cp, c = sT * ct * sp;
  const T disc = a * a + b * b - c * c;
  if (!(disc >= T(0))) return false;
  const T delta = atan2(b, a) + atan2(sqrt(disc), c);
  const T sd = sin(delta), cd = cos(delta);
  const T a00 = cT * cd * ct + sT * st;
  const T a02 = cT * (cd * st * cp + sd * sp) - sT * ct * cp;
  const T a11 = sd * st * sp + cd * cp;
  const T a21 = sT * (cd * st * sp - sd * cp) + cT * ct * sp;
  out->arm_roll = atan2(a21, a11);
  out->servo_angle = atan2(a02, a00);
  out->yaw = contact_yaw + delta;
  return true;
}

}  // namespace wallpush::multibody
