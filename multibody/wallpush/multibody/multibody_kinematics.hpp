// wallpush/multibody/multibody_kinematics.hpp: the state of the exact multibody model, its
// constants, and its kinematics at one state on a generic scalar T: (M1) the rotation
// R = Rz(Psi) Ry(Theta) Rx(rho) Ry(s), (M2)-(M5) the axes, angular velocities and centre of
// mass in W, (M12), (M13) their body-frame form (the equations in multibody_model.hpp's formula
// block).
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "wallpush/fast_math.hpp"
#include "wallpush/multibody/small_algebra.hpp"

namespace wallpush::multibody {

/// Index of each entry of the multibody state [Psi, Psi', Theta, Theta', rho, rho', s, s'],
/// rad and rad/s.
enum MultibodyIndex : int {
  kPsi = 0,
  kPsiRate,
  kTheta,
  kThetaRate,
  kRho,
  kRhoRate,
  kServo,
  kServoRate,
  kMultibodyStateSize
};

/// Constants of the multibody model on scalar type T.
template <class T>
struct MultibodyCoefficients {
  T mass;              ///< m, kg
  T contact_distance;  ///< r, m (contact point to centre of mass)
  T gravity;           ///< g, m/s^2
  T inertia_roll;      ///< I_roll about body x, kg m^2
  T inertia_pitch;     ///< I_pitch about body y, kg m^2
  T inertia_yaw;       ///< I_yaw about body z, kg m^2
};

/// (M3) and its body-frame form: the angular velocities w1 = Psi' a1, w2 = w1 + Theta' a2,
/// w3 = w2 + rho' a3 of the joint axes a1, a2, a3 (in one frame), rad/s; qd = q'.
template <class T>
inline void chain_angular_velocities(const T (&qd)[4], const Vec3<T>& a1, const Vec3<T>& a2, const Vec3<T>& a3,
                                     Vec3<T>& w1, Vec3<T>& w2, Vec3<T>& w3) {
  #pragma GCC unroll 4
  for (int i = 0; i < 3; ++i) {
    w1[i] = qd[0] * a1[i];
    w2[i] = w1[i] + qd[1] * a2[i];
    w3[i] = w2[i] + qd[2] * a3[i];
  }
}

/// The body-frame kinematics of (M12), (M13) at one state: what the accelerations need.
template <class T>
struct MultibodyBodyKinematics {
  Vec3<T> b1, b2, b3;        ///< joint axes 1-3 in the body frame (b4 = e_y) (M12)
  Vec3<T> pb;                ///< centre of mass in the body frame, m (M12)
  Vec3<T> w1, w2, w3, w;     ///< partial angular velocities in the body frame, rad/s (M13)
  T sT, cT, sR;              ///< S_Theta, C_Theta, S_rho (C_rho = b2[1], C_s = b3[0], S_s = b3[2]): what M15-M18 read
};

/// R's last row, the vertical in the body frame b1 of (M12), from the sines and cosines of
/// Theta, rho and s (what the Euler roll and pitch of M10 read).
template <class T>
inline Vec3<T> vehicle_vertical_in_body(const T& sT, const T& cT, const T& sR, const T& cR, const T& sS, const T& cS) {
  const T cRcT = cR * cT;
  return {-(cS * sT) - sS * cRcT, sR * cT, cS * cRcT - sS * sT};
}

/// (M12), (M13) from the state x (x[i] in MultibodyIndex order) and the sines and cosines of
/// Theta, rho and s. The small loops here and in
/// multibody_body_accelerations are unrolled completely (#pragma GCC unroll), so that the
/// lock-step kernel's loop over the lanes is the innermost one and vectorises.
template <class T, class X>
MultibodyBodyKinematics<T> multibody_body_kinematics(const X& x, const T& r, const T& sT, const T& cT, const T& sR,
                                                     const T& cR, const T& sS, const T& cS) {
  MultibodyBodyKinematics<T> k;
  k.sT = sT, k.cT = cT, k.sR = sR;
  k.b1 = vehicle_vertical_in_body(sT, cT, sR, cR, sS, cS);
  k.b2 = {sS * sR, cR, -(cS * sR)};
  k.b3 = {cS, T(0), sS};
  k.pb = {-r * cS, T(0), -r * sS};
  const T qd[4] = {T(x[kPsiRate]), T(x[kThetaRate]), T(x[kRhoRate]), T(x[kServoRate])};
  chain_angular_velocities(qd, k.b1, k.b2, k.b3, k.w1, k.w2, k.w3);
  k.w = {k.w3[0], k.w3[1] + qd[3], k.w3[2]};  // + s' e_y
  return k;
}

/// (M12), (M13) from the state alone.
template <class T, class X>
MultibodyBodyKinematics<T> multibody_body_kinematics(const X& x, const T& r) {
  T sT, cT, sR, cR, sS, cS;
  model_sincos(T(x[kTheta]), sT, cT);
  model_sincos(T(x[kRho]), sR, cR);
  model_sincos(T(x[kServo]), sS, cS);
  return multibody_body_kinematics<T>(x, r, sT, cT, sR, cR, sS, cS);
}

/// (M1) R = Rz(Psi) Ry(Theta) Rx(rho) Ry(s), row-major, from the sines and cosines of the four angles.
template <class T>
Mat3<T> multibody_rotation(const T& sP, const T& cP, const T& sT, const T& cT, const T& sR, const T& cR, const T& sS,
                           const T& cS) {
  // R2 = Rz(Psi) Ry(Theta): columns u = R2 e_x, a2 = R2 e_y, n = R2 e_z.
  const Vec3<T> u{cT * cP, cT * sP, -sT}, y2{-sP, cP, T(0)}, n2{sT * cP, sT * sP, cT};
  // R_arm = R2 Rx(rho): columns u, y3 = C_rho y2 + S_rho n2, z3 = -S_rho y2 + C_rho n2.
  Vec3<T> y3, z3;
  #pragma GCC unroll 4
  for (int i = 0; i < 3; ++i) {
    y3[i] = cR * y2[i] + sR * n2[i];
    z3[i] = cR * n2[i] - sR * y2[i];
  }
  // R = R_arm Ry(s): columns xb = C_s u - S_s z3, yb = y3, zb = S_s u + C_s z3 (its last row is
  // b1 of M12, the same products: u_z = -S_Theta, z3_z = C_rho C_Theta).
  Mat3<T> R;
  #pragma GCC unroll 4
  for (int i = 0; i < 3; ++i) {
    R[3 * i + 0] = cS * u[i] - sS * z3[i];
    R[3 * i + 1] = y3[i];
    R[3 * i + 2] = sS * u[i] + cS * z3[i];
  }
  return R;
}

/// The kinematics of (M1)-(M5) in W at one state (rotation, axes, angular velocities, centre of
/// mass), with the body-frame part of (M12), (M13).
template <class T>
struct MultibodyKinematics {
  Mat3<T> R;                 ///< vehicle orientation (M1)
  Vec3<T> a1, a2, a3, a4;    ///< joint axes in W (M3)
  Vec3<T> w1, w2, w3, w;     ///< partial angular velocities, rad/s (M3)
  Vec3<T> p, v;              ///< centre of mass and its velocity in W (M2, M5)
  MultibodyBodyKinematics<T> body;
};

/// (M1)-(M5), (M12), (M13) from the state x (x[i] in MultibodyIndex order).
template <class T, class X>
MultibodyKinematics<T> multibody_kinematics(const X& x, const T& r) {
  T sP, cP, sT, cT, sR, cR, sS, cS;
  model_sincos(T(x[kPsi]), sP, cP);
  model_sincos(T(x[kTheta]), sT, cT);
  model_sincos(T(x[kRho]), sR, cR);
  model_sincos(T(x[kServo]), sS, cS);
  MultibodyKinematics<T> k;
  k.body = multibody_body_kinematics<T>(x, r, sT, cT, sR, cR, sS, cS);
  k.R = multibody_rotation<T>(sP, cP, sT, cT, sR, cR, sS, cS);
  const Vec3<T> u{cT * cP, cT * sP, -sT};
  k.a1 = {T(0), T(0), T(1)};
  k.a2 = {-sP, cP, T(0)};
  k.a3 = u;
  k.a4 = {k.R[1], k.R[4], k.R[7]};  // R's y column, R_arm e_y
  const T qd[4] = {T(x[kPsiRate]), T(x[kThetaRate]), T(x[kRhoRate]), T(x[kServoRate])};
  chain_angular_velocities(qd, k.a1, k.a2, k.a3, k.w1, k.w2, k.w3);
  #pragma GCC unroll 4
  for (int i = 0; i < 3; ++i) {
    k.w[i] = k.w3[i] + qd[3] * k.a4[i];
    k.p[i] = -r * u[i];
  }
  k.v = cross(k.w2, k.p);
  return k;
}

}  // namespace wallpush::multibody
