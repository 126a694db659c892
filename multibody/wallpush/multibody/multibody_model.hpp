// wallpush/multibody/multibody_model.hpp: the exact rigid-body dynamics of the pushing vehicle
// (issue 12), written once on a generic scalar T (double, Ceres jets, lanes) like
// rigid_model.hpp, which keeps the report's decoupled approximation beside it.
//
// Mechanism. W: origin at the contact point, x into the wall, z up, gravity -g e_z. A massless
// rigid arm of length r turns freely about the contact point; the vehicle (mass m, principal
// inertias I = diag(I_roll, I_pitch, I_yaw) about its centre of mass) sits on the arm's end on
// the pitch servo, a free hinge about the arm's y axis. Generalised coordinates
// q = [Psi, Theta, rho, s] (rad): contact yaw, contact pitch, the arm's roll about its own axis,
// the servo angle.
//   (M1) R_arm = Rz(Psi) Ry(Theta) Rx(rho),   R = R_arm Ry(s)        (vehicle orientation)
//   (M2) p = -r u,  u = Rz(Psi) Ry(Theta) e_x = [C_Theta C_Psi, C_Theta S_Psi, -S_Theta]
// Joint axes in W and the partial angular velocities:
//   (M3) a1 = e_z, a2 = Rz(Psi) e_y, a3 = u, a4 = R_arm e_y
//        w1 = Psi' a1, w2 = w1 + Theta' a2, w3 = w2 + rho' a3, w = w3 + s' a4
//   (M4) alpha = sum_i q_i'' a_i + alpha_b,  alpha_b = Theta' (w1 x a2) + rho' (w2 x a3) + s' (w3 x a4)
// Centre of mass (rho and s do not move it):
//   (M5) p' = w2 x p,  a_com = sum_i q_i'' Jv_i + a_b,  Jv_1 = a1 x p, Jv_2 = a2 x p, Jv_3 = Jv_4 = 0,
//        a_b = Theta' (w1 x a2) x p + w2 x (w2 x p)
// Kane's equations (d'Alembert projected on each coordinate), with thrust T along the body z
// axis at the centre of mass, body torques tau_b and gravity:
//   (M6) F = T R e_z - m g e_z,  tau_W = R tau_b,  I_W = R I R^T
//   (M7) sum_j M_ij q_j'' = f_i,  M_ij = m Jv_i . Jv_j + a_i . I_W a_j
//        f_i = Jv_i . (F - m a_b) + a_i . (tau_W - I_W alpha_b - w x I_W w)
// evaluated in the body frame (b_i = R^T a_i, I diagonal). The disturbance is a gust at the
// centre of mass that accelerates each coordinate by w_i (rad/s^2), as the rigid plant's:
//   (M8) q'' = M^-1 f + w
// and the wall feels it only through the motion it causes: the force on the wall is the
// contact point's reaction, without the disturbance's own inertial term,
//   (M9) F_wall = F - m a_com(q'' = M^-1 f).
// What controllers measure: the vehicle's ZYX Euler angles R = Rz(psi) Ry(theta) Rx(phi),
//   (M10) theta = -asin(R_20), phi = atan2(R_21, R_22), psi = atan2(R_10, R_00)
// and their rates from the body angular velocity w_b = R^T w = [p, q, r]:
//   (M11) phi' = p + (q S_phi + r C_phi) tan(theta), theta' = q C_phi - r S_phi,
//         psi' = (q S_phi + r C_phi) / C_theta.
// The report's model (rigid_model.hpp, eqs. 8, 15, 18) is (M7) with the Euler kinematic
// coupling of roll and contact yaw, the inertia projections and the moment of the pushing
// force about the contact point dropped.
#pragma once

#include <array>
#include <cmath>

#include "wallpush/fast_math.hpp"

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

/// A 3-vector and a row-major 3x3 matrix on T.
template <class T>
using Vec3 = std::array<T, 3>;
template <class T>
using Mat3 = std::array<T, 9>;

template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
/// R v and R^T v.
template <class T>
inline Vec3<T> mul(const Mat3<T>& R, const Vec3<T>& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
template <class T>
inline Vec3<T> mul_transposed(const Mat3<T>& R, const Vec3<T>& v) {
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}

/// The kinematics of (M1)-(M5) at one state: axes, rotation, angular velocities.
template <class T>
struct MultibodyKinematics {
  Mat3<T> R;                 ///< vehicle orientation (M1)
  Vec3<T> a1, a2, a3, a4;    ///< joint axes in W (M3)
  Vec3<T> w1, w2, w3, w;     ///< partial angular velocities, rad/s (M3)
  Vec3<T> p, v;              ///< centre of mass and its velocity in W (M2, M5)
};

/// (M1)-(M5) from the state x (x[i] in MultibodyIndex order).
template <class T, class X>
MultibodyKinematics<T> multibody_kinematics(const X& x, const T& r) {
  T sP, cP, sT, cT, sR, cR, sS, cS;
  model_sincos(T(x[kPsi]), sP, cP);
  model_sincos(T(x[kTheta]), sT, cT);
  model_sincos(T(x[kRho]), sR, cR);
  model_sincos(T(x[kServo]), sS, cS);
  MultibodyKinematics<T> k;
  // R2 = Rz(Psi) Ry(Theta): columns u = R2 e_x, a2 = R2 e_y, n = R2 e_z.
  const Vec3<T> u{cT * cP, cT * sP, -sT}, y2{-sP, cP, T(0)}, n2{sT * cP, sT * sP, cT};
  // R_arm = R2 Rx(rho): columns u, y3 = C_rho y2 + S_rho n2, z3 = -S_rho y2 + C_rho n2.
  Vec3<T> y3, z3;
  for (int i = 0; i < 3; ++i) {
    y3[i] = cR * y2[i] + sR * n2[i];
    z3[i] = cR * n2[i] - sR * y2[i];
  }
  // R = R_arm Ry(s): columns xb = C_s u - S_s z3, yb = y3, zb = S_s u + C_s z3.
  for (int i = 0; i < 3; ++i) {
    k.R[3 * i + 0] = cS * u[i] - sS * z3[i];
    k.R[3 * i + 1] = y3[i];
    k.R[3 * i + 2] = sS * u[i] + cS * z3[i];
  }
  k.a1 = {T(0), T(0), T(1)};
  k.a2 = y2;
  k.a3 = u;
  k.a4 = y3;
  const T qd[4] = {T(x[kPsiRate]), T(x[kThetaRate]), T(x[kRhoRate]), T(x[kServoRate])};
  for (int i = 0; i < 3; ++i) {
    k.w1[i] = qd[0] * k.a1[i];
    k.w2[i] = k.w1[i] + qd[1] * k.a2[i];
    k.w3[i] = k.w2[i] + qd[2] * k.a3[i];
    k.w[i] = k.w3[i] + qd[3] * k.a4[i];
    k.p[i] = -r * u[i];
  }
  k.v = cross(k.w2, k.p);
  return k;
}

/// Generalised accelerations q'' = M^-1 f of (M7) (no disturbance) and the centre of mass
/// acceleration they give (M5), for thrust T (N) and body torques (N m).
template <class T>
struct MultibodyAccelerations {
  std::array<T, 4> qdd;  ///< Psi'', Theta'', rho'', s'', rad/s^2
  Vec3<T> a_com;         ///< m/s^2 in W
};

template <class T, class X>
MultibodyAccelerations<T> multibody_accelerations(const X& x, const T& thrust, const T& tau_x, const T& tau_y,
                                                  const T& tau_z, const MultibodyCoefficients<T>& c,
                                                  const MultibodyKinematics<T>& k) {
  const T qd[4] = {T(x[kPsiRate]), T(x[kThetaRate]), T(x[kRhoRate]), T(x[kServoRate])};
  const Vec3<T>* a[4] = {&k.a1, &k.a2, &k.a3, &k.a4};
  // (M4), (M5): the velocity-dependent parts of alpha and a_com.
  const Vec3<T> d2 = cross(k.w1, k.a2), d3 = cross(k.w2, k.a3), d4 = cross(k.w3, k.a4);
  Vec3<T> alpha_b, a_b;
  const Vec3<T> d2p = cross(d2, k.p), w2p = cross(k.w2, cross(k.w2, k.p));
  for (int i = 0; i < 3; ++i) {
    alpha_b[i] = qd[1] * d2[i] + qd[2] * d3[i] + qd[3] * d4[i];
    a_b[i] = qd[1] * d2p[i] + w2p[i];
  }
  const Vec3<T> Jv[2] = {cross(k.a1, k.p), cross(k.a2, k.p)};
  // Body frame: b_i = R^T a_i, w_b, alpha_b in the body, I diagonal.
  const Vec3<T> I{c.inertia_roll, c.inertia_pitch, c.inertia_yaw};
  Vec3<T> b[4];
  for (int i = 0; i < 4; ++i) b[i] = mul_transposed(k.R, *a[i]);
  const Vec3<T> wb = mul_transposed(k.R, k.w), alb = mul_transposed(k.R, alpha_b);
  const Vec3<T> Iwb{I[0] * wb[0], I[1] * wb[1], I[2] * wb[2]};
  const Vec3<T> gyro = cross(wb, Iwb);
  const Vec3<T> torque_b{tau_x - I[0] * alb[0] - gyro[0], tau_y - I[1] * alb[1] - gyro[1],
                         tau_z - I[2] * alb[2] - gyro[2]};
  // (M6) F = T R e_z - m g e_z.
  const Vec3<T> F{thrust * k.R[2], thrust * k.R[5], thrust * k.R[8] - c.mass * c.gravity};
  Vec3<T> Fb;
  for (int i = 0; i < 3; ++i) Fb[i] = F[i] - c.mass * a_b[i];
  // (M7).
  T M[4][4], f[4];
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) {
      T mij = b[i][0] * I[0] * b[j][0] + b[i][1] * I[1] * b[j][1] + b[i][2] * I[2] * b[j][2];
      if (i < 2 && j < 2) mij = mij + c.mass * dot(Jv[i], Jv[j]);
      M[i][j] = mij;
      M[j][i] = mij;
    }
    f[i] = dot(b[i], torque_b);
    if (i < 2) f[i] = f[i] + dot(Jv[i], Fb);
  }
  // Cholesky M = L L^T (M is symmetric positive definite: the arm's r > 0 and I > 0).
  using std::sqrt;
  T L[4][4] = {};
  for (int j = 0; j < 4; ++j) {
    T d = M[j][j];
    for (int kk = 0; kk < j; ++kk) d = d - L[j][kk] * L[j][kk];
    L[j][j] = sqrt(d);  // std::sqrt for double, ADL for jets
    for (int i = j + 1; i < 4; ++i) {
      T s = M[i][j];
      for (int kk = 0; kk < j; ++kk) s = s - L[i][kk] * L[j][kk];
      L[i][j] = s / L[j][j];
    }
  }
  T y[4];
  for (int i = 0; i < 4; ++i) {
    T s = f[i];
    for (int kk = 0; kk < i; ++kk) s = s - L[i][kk] * y[kk];
    y[i] = s / L[i][i];
  }
  MultibodyAccelerations<T> out;
  for (int i = 3; i >= 0; --i) {
    T s = y[i];
    for (int kk = i + 1; kk < 4; ++kk) s = s - L[kk][i] * out.qdd[kk];
    out.qdd[i] = s / L[i][i];
  }
  for (int i = 0; i < 3; ++i) out.a_com[i] = out.qdd[0] * Jv[0][i] + out.qdd[1] * Jv[1][i] + a_b[i];
  return out;
}

/// Time derivative of the multibody state under held inputs and the disturbance w (M8): `out(i, v)`
/// receives entry i (MultibodyIndex order).
template <class T, class X, class Out>
void multibody_derivative(const X& x, const T& thrust, const T& tau_x, const T& tau_y, const T& tau_z, const T w[4],
                          const MultibodyCoefficients<T>& c, Out&& out) {
  const MultibodyKinematics<T> k = multibody_kinematics<T>(x, c.contact_distance);
  const MultibodyAccelerations<T> a = multibody_accelerations<T>(x, thrust, tau_x, tau_y, tau_z, c, k);
  out(kPsi, T(x[kPsiRate]));
  out(kPsiRate, a.qdd[0] + w[0]);
  out(kTheta, T(x[kThetaRate]));
  out(kThetaRate, a.qdd[1] + w[1]);
  out(kRho, T(x[kRhoRate]));
  out(kRhoRate, a.qdd[2] + w[2]);
  out(kServo, T(x[kServoRate]));
  out(kServoRate, a.qdd[3] + w[3]);
}

/// (M9): the force on the wall in W, N.
template <class T>
Vec3<T> multibody_wall_force(const T& thrust, const MultibodyCoefficients<T>& c, const MultibodyKinematics<T>& k,
                             const MultibodyAccelerations<T>& a) {
  return {thrust * k.R[2] - c.mass * a.a_com[0], thrust * k.R[5] - c.mass * a.a_com[1],
          thrust * k.R[8] - c.mass * c.gravity - c.mass * a.a_com[2]};
}

/// (M10), (M11): ZYX Euler angles of R (roll, pitch, yaw) and their rates from w in W.
template <class T>
struct EulerZyx {
  T roll, pitch, yaw;                 ///< rad
  T roll_rate, pitch_rate, yaw_rate;  ///< rad/s
};

template <class T>
EulerZyx<T> euler_zyx(const Mat3<T>& R, const Vec3<T>& w) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::tan;
  EulerZyx<T> e;
  e.pitch = -asin(R[6]);
  e.roll = atan2(R[7], R[8]);
  e.yaw = atan2(R[3], R[0]);
  const Vec3<T> wb = mul_transposed(R, w);
  const T sr = sin(e.roll), cr = cos(e.roll);
  const T qs = wb[1] * sr + wb[2] * cr;
  e.roll_rate = wb[0] + qs * tan(e.pitch);
  e.pitch_rate = wb[1] * cr - wb[2] * sr;
  e.yaw_rate = qs / cos(e.pitch);
  return e;
}

}  // namespace wallpush::multibody
