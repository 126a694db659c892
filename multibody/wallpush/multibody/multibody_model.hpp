// wallpush/multibody/multibody_model.hpp: the exact rigid-body dynamics of the pushing vehicle,
// written once on a generic scalar T (double, Ceres jets, lanes) like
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
//   (M10) C_theta = sqrt(R_21^2 + R_22^2), theta = atan2(-R_20, C_theta), phi = atan2(R_21, R_22),
//         psi = atan2(R_10, R_00)   (theta = -asin(R_20), better conditioned near pi/2)
// and their rates from the body angular velocity w_b = R^T w = [p, q, r], with
// S_phi = R_21 / C_theta, C_phi = R_22 / C_theta, tan(theta) = -R_20 / C_theta:
//   (M11) phi' = p + (q S_phi + r C_phi) tan(theta), theta' = q C_phi - r S_phi,
//         psi' = (q S_phi + r C_phi) / C_theta.
// Evaluation in the body frame (the mechanism is symmetric about the vertical, so Psi enters
// no body-frame quantity and only Theta, rho and s need their sines and cosines):
//   (M12) b_i = R^T a_i:  b1 = [-C_s S_Theta - S_s C_rho C_Theta, S_rho C_Theta, -S_s S_Theta + C_s C_rho C_Theta]
//         (R's last row), b2 = [S_s S_rho, C_rho, -C_s S_rho], b3 = [C_s, 0, S_s], b4 = e_y;
//         p_b = R^T p = -r b3
//   (M13) w1b = Psi' b1, w2b = w1b + Theta' b2, w3b = w2b + rho' b3, w_b = w3b + s' b4;
//         alpha_b (body) = Theta' (w1b x b2) + rho' (w2b x b3) + s' (w3b x b4);
//         Jb_1 = b1 x p_b, Jb_2 = b2 x p_b;  a_b (body) = Theta' (w1b x b2) x p_b + w2b x (w2b x p_b);
//         F_b = T e_z - m g b1   (cross products commute with the rotation R^T)
//   (M14) M = L D L^T (no square roots: M is symmetric positive definite), then
//         L y = f, D z = y, L^T q'' = z;   a_com = R (q1'' Jb_1 + q2'' Jb_2 + a_b), F_wall = R (F_b - m a_com,b).
//         (spring3d's system, several right-hand sides; the plant and its kernel solve by M15-M18.)
// The structure of M (body frame, b3 = [C_s, 0, S_s], b4 = e_y, I = diag(I_r, I_p, I_y)), which
// the plant's solve uses instead of M14 (one reciprocal and one division by I_p, no M formed):
//   (M15) Jv_1 . Jv_1 = r^2 (1 - (e_z . u)^2) = r^2 C_Theta^2, Jv_1 . Jv_2 = 0, Jv_2 . Jv_2 = r^2 (a2 . u = 0):
//         m Jv_i . Jv_j = A diag(C_Theta^2, 1), A = m r^2, P = I_r I_y (per vehicle);
//         M_34 = b3 . I e_y = 0, M_44 = I_p, M_i4 = I_p b_i,y (i = 1, 2).
//   (M16) s'' first (row 4): s'' = f_4 / I_p - b1_y q1'' - b2_y q2''; in rows 1-3 it removes
//         I_p b_i,y b_j,y from M_ij and b_i,y f_4 from f_i:
//         f'_i = b_i,x tq_x + b_i,z tq_z + Jb_i . F  (tq = tau_b - I alpha_b - w x I w, F = F_b - m a_b:
//         f_i = b_i . tq + Jb_i . F of M7), eps = f_3 = C_s tq_x + S_s tq_z;
//         in the xz plane with e = (C_s, S_s), n = (-S_s, C_s): E = e.Ie = I_r C_s^2 + I_y S_s^2,
//         K = e.In = (I_y - I_r) S_s C_s, and (b_i . n) = c_i: c_1 = C_rho C_Theta, c_2 = -S_rho,
//         (b_i . e) = a_i . u: -S_Theta, 0;  M_i3 = E (b_i . e) + K c_i: M_13 = K c_1 - E S_Theta, M_23 = K c_2.
//   (M17) rho'' next (row 3): Schur complement of E, I' - I'e e^T I' / E = (det I' / E) n n^T
//         (I' = diag(I_r, I_y), det I' = P), so with G_i = E f'_i - M_i3 eps
//         E M'' = A E diag(C_Theta^2, 1) + P c c^T,  det(E M'') = D = A E C_Theta^2 (A E + P),
//         q1'' = ((A E + P c_2^2) G_1 - P c_1 c_2 G_2) / D,  q2'' = ((A E C_Theta^2 + P c_1^2) G_2 - P c_1 c_2 G_1) / D;
//         1 / D and 1 / E from one reciprocal rho = 1 / (D E): 1 / D = rho E, 1 / E = rho D.
//   (M18) rho'' = (eps - M_13 q1'' - M_23 q2'') / E, then s'' by M16.
// The report's model (rigid_model.hpp, eqs. 8, 15, 18) is (M7) with the Euler kinematic
// coupling of roll and contact yaw, the inertia projections and the moment of the pushing
// force about the contact point dropped.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "wallpush/fast_math.hpp"
#include "wallpush/multibody/multibody_kinematics.hpp"
#include "wallpush/multibody/small_algebra.hpp"

namespace wallpush::multibody {

/// Generalised accelerations q'' = M^-1 f of (M7) (no disturbance) and the centre of mass
/// acceleration they give (M5), for thrust T (N) and body torques (N m).
template <class T>
struct MultibodyAccelerations {
  std::array<T, 4> qdd;  ///< Psi'', Theta'', rho'', s'', rad/s^2
  Vec3<T> a_com;         ///< m/s^2: in the body frame from multibody_body_accelerations, in W from multibody_accelerations
};

/// The terms of (M7) in the body frame (M12), (M13) at one state: the mass matrix, the
/// generalised forces and what the centre of mass acceleration is made of.
template <class T>
struct MultibodyBodySystem {
  T M[4][4];        ///< M_ij of (M7), kg m^2
  T f[4];           ///< f_i of (M7), N m
  Vec3<T> Jb[2];    ///< Jb_1, Jb_2 of (M13), m (Jb_3 = Jb_4 = 0)
  Vec3<T> a_b;      ///< velocity-dependent part of a_com in the body frame, m/s^2 (M13)
  Vec3<T> F_b;      ///< thrust and weight in the body frame, T e_z - m g b1, N (M13)
  Vec3<T> torque;   ///< tau_b - I alpha_b - w x I w in the body frame, N m (f_i = b_i . torque + Jb_i . force)
  Vec3<T> force;    ///< F_b - m a_b in the body frame, N
};

/// (M7), (M13): the system M q'' = f in the body frame, for thrust T (N) and body torques (N m).
template <class T, class X>
MultibodyBodySystem<T> multibody_body_system(const X& x, const T& thrust, const T& tau_x, const T& tau_y,
                                             const T& tau_z, const MultibodyCoefficients<T>& c,
                                             const MultibodyBodyKinematics<T>& k) {
  const T qd[4] = {T(x[kPsiRate]), T(x[kThetaRate]), T(x[kRhoRate]), T(x[kServoRate])};
  // b3 = [C_s, 0, S_s], b4 = e_y and p_b = -r b3 have zero entries: the products with them are
  // left out (they would only add zeros), here and in the mass matrix below.
  const T p0 = k.pb[0], p2 = k.pb[2];
  const auto cross_pb = [&](const Vec3<T>& a) -> Vec3<T> {  // a x p_b
    return {a[1] * p2, a[2] * p0 - a[0] * p2, -(a[1] * p0)};
  };
  MultibodyBodySystem<T> s;
  // (M13): the velocity-dependent parts of alpha and a_com.
  const Vec3<T> d2 = cross(k.w1, k.b2);
  const Vec3<T> d3{k.w2[1] * k.b3[2], k.w2[2] * k.b3[0] - k.w2[0] * k.b3[2], -(k.w2[1] * k.b3[0])};  // w2b x b3
  const Vec3<T> d4{-k.w3[2], T(0), k.w3[0]};                                                             // w3b x e_y
  const Vec3<T> d2p = cross_pb(d2), w2p = cross(k.w2, cross_pb(k.w2));
  Vec3<T> alb;
  #pragma GCC unroll 4
  for (int i = 0; i < 3; ++i) {
    alb[i] = qd[1] * d2[i] + qd[2] * d3[i] + qd[3] * d4[i];
    s.a_b[i] = qd[1] * d2p[i] + w2p[i];
  }
  s.Jb[0] = cross_pb(k.b1);
  s.Jb[1] = cross_pb(k.b2);
  const Vec3<T> I{c.inertia_roll, c.inertia_pitch, c.inertia_yaw};
  const Vec3<T> Iwb{I[0] * k.w[0], I[1] * k.w[1], I[2] * k.w[2]};
  const Vec3<T> gyro = cross(k.w, Iwb);
  const Vec3<T> torque_b{tau_x - I[0] * alb[0] - gyro[0], tau_y - I[1] * alb[1] - gyro[1],
                         tau_z - I[2] * alb[2] - gyro[2]};
  // (M13) F_b = T e_z - m g b1, less the velocity-dependent inertial force.
  const T mg = c.mass * c.gravity;
  s.F_b = {-mg * k.b1[0], -mg * k.b1[1], thrust - mg * k.b1[2]};
  const Vec3<T> Fb{s.F_b[0] - c.mass * s.a_b[0], s.F_b[1] - c.mass * s.a_b[1], s.F_b[2] - c.mass * s.a_b[2]};
  s.torque = torque_b;
  s.force = Fb;
  // (M7): M_ij = m Jb_i . Jb_j + b_i . I b_j (the first term for i, j < 2 only), f_i.
  const Vec3<T>& b1 = k.b1;
  const Vec3<T>& b2 = k.b2;
  const T cS = k.b3[0], sS = k.b3[2];
  const Vec3<T> Ib1{I[0] * b1[0], I[1] * b1[1], I[2] * b1[2]}, Ib2{I[0] * b2[0], I[1] * b2[1], I[2] * b2[2]};
  auto& M = s.M;
  M[0][0] = dot(Ib1, b1) + c.mass * dot(s.Jb[0], s.Jb[0]);
  M[0][1] = dot(Ib1, b2) + c.mass * dot(s.Jb[0], s.Jb[1]);
  M[1][1] = dot(Ib2, b2) + c.mass * dot(s.Jb[1], s.Jb[1]);
  M[0][2] = Ib1[0] * cS + Ib1[2] * sS;
  M[1][2] = Ib2[0] * cS + Ib2[2] * sS;
  M[2][2] = I[0] * cS * cS + I[2] * sS * sS;
  M[0][3] = Ib1[1];
  M[1][3] = Ib2[1];
  M[2][3] = T(0);
  M[3][3] = I[1];
  #pragma GCC unroll 4
  for (int i = 0; i < 4; ++i)
    #pragma GCC unroll 4
    for (int j = 0; j < i; ++j) M[i][j] = M[j][i];
  s.f[0] = dot(b1, torque_b) + dot(s.Jb[0], Fb);
  s.f[1] = dot(b2, torque_b) + dot(s.Jb[1], Fb);
  s.f[2] = cS * torque_b[0] + sS * torque_b[2];
  s.f[3] = torque_b[1];
  return s;
}

/// (M15)-(M18): q'' = M^-1 f of the body system s by the closed form of M's structure (what
/// ldlt4_factor, ldlt4_solve give, without forming M; the equations in the formula block).
template <class T>
std::array<T, 4> multibody_solve(const MultibodyBodySystem<T>& s, const MultibodyCoefficients<T>& c,
                                 const MultibodyBodyKinematics<T>& k) {
  const T &sT = k.sT, &cT = k.cT, &sR = k.sR, &cR = k.b2[1], &cS = k.b3[0], &sS = k.b3[2];
  const T Ir = c.inertia_roll, Iy = c.inertia_yaw;
  // (M15) the constants of the vehicle and the arm.
  const T A = c.mass * c.contact_distance * c.contact_distance, P = Ir * Iy;
  // (M16) E, K; eps = f_3; the pitch axis eliminated: f'_1, f'_2.
  const T E = Ir * cS * cS + Iy * sS * sS, K = (Iy - Ir) * sS * cS;
  const T eps = cS * s.torque[0] + sS * s.torque[2];
  const T f0 = k.b1[0] * s.torque[0] + k.b1[2] * s.torque[2] + dot(s.Jb[0], s.force);
  const T f1 = k.b2[0] * s.torque[0] + k.b2[2] * s.torque[2] + dot(s.Jb[1], s.force);
  // (M17) the roll axis eliminated: M_13, M_23, G = E g, the 2x2 system E M'' q = G.
  const T c1 = cR * cT, c2 = -sR;
  const T M02 = K * c1 - E * sT, M12 = K * c2;
  const T G0 = E * f0 - M02 * eps, G1 = E * f1 - M12 * eps;
  const T AE = A * E;
  const T Pc12 = P * c1 * c2;
  const T D = AE * (cT * cT) * (AE + P);
  const T rho = T(1) / (D * E);  // one reciprocal for 1 / D = rho E and 1 / E = rho D
  std::array<T, 4> q;
  q[0] = ((AE + P * c2 * c2) * G0 - Pc12 * G1) * (rho * E);
  q[1] = ((AE * (cT * cT) + P * c1 * c1) * G1 - Pc12 * G0) * (rho * E);
  // (M18) back substitution: rho'', then s''.
  q[2] = (eps - M02 * q[0] - M12 * q[1]) * (rho * D);
  q[3] = s.torque[1] / c.inertia_pitch - k.b1[1] * q[0] - k.b2[1] * q[1];
  return q;
}

/// (M7) in the body frame (M12), (M13), solved by (M15)-(M18): q'' and the centre of mass acceleration in the body frame.
template <class T, class X>
MultibodyAccelerations<T> multibody_body_accelerations(const X& x, const T& thrust, const T& tau_x, const T& tau_y,
                                                       const T& tau_z, const MultibodyCoefficients<T>& c,
                                                       const MultibodyBodyKinematics<T>& k) {
  const MultibodyBodySystem<T> s = multibody_body_system<T>(x, thrust, tau_x, tau_y, tau_z, c, k);
  MultibodyAccelerations<T> out;
  out.qdd = multibody_solve<T>(s, c, k);
  #pragma GCC unroll 4
  for (int i = 0; i < 3; ++i) out.a_com[i] = out.qdd[0] * s.Jb[0][i] + out.qdd[1] * s.Jb[1][i] + s.a_b[i];
  return out;
}

/// (M7) with the centre of mass acceleration in W (a_com = R a_com,b).
template <class T, class X>
MultibodyAccelerations<T> multibody_accelerations(const X& x, const T& thrust, const T& tau_x, const T& tau_y,
                                                  const T& tau_z, const MultibodyCoefficients<T>& c,
                                                  const MultibodyKinematics<T>& k) {
  MultibodyAccelerations<T> a = multibody_body_accelerations<T>(x, thrust, tau_x, tau_y, tau_z, c, k.body);
  a.a_com = mul(k.R, a.a_com);
  return a;
}

/// The sines and cosines of Theta, rho and s at a state: what the body-frame evaluation needs
/// of the angles (a caller that has them already passes them on).
template <class T>
struct MultibodyAngleSines {
  T sT, cT, sR, cR, sS, cS;
};

template <class T, class X>
MultibodyAngleSines<T> multibody_angle_sines(const X& x) {
  MultibodyAngleSines<T> a;
  if constexpr (std::is_same_v<T, double>) {
    // On doubles, a loop of four (the fourth a dummy) that the compiler vectorises two-wide:
    // the same operations on each angle, so the same bits as three calls (the lock-step
    // kernel's lanes and the jets take the three calls below, their loop is over the lanes).
    const double q[4] = {double(x[kTheta]), double(x[kRho]), double(x[kServo]), 0.0};
    double s[4], c[4];
    for (int i = 0; i < 4; ++i) fast_sincos(q[i], s[i], c[i]);
    a = {s[0], c[0], s[1], c[1], s[2], c[2]};
  } else {
    model_sincos(T(x[kTheta]), a.sT, a.cT);
    model_sincos(T(x[kRho]), a.sR, a.cR);
    model_sincos(T(x[kServo]), a.sS, a.cS);
  }
  return a;
}

/// multibody_derivative (below) with the sines and cosines of the state's angles given.
template <class T, class X, class Out>
void multibody_derivative(const X& x, const MultibodyAngleSines<T>& sn, const T& thrust, const T& tau_x,
                          const T& tau_y, const T& tau_z, const T w[4], const MultibodyCoefficients<T>& c, Out&& out) {
  const MultibodyBodyKinematics<T> k =
      multibody_body_kinematics<T>(x, c.contact_distance, sn.sT, sn.cT, sn.sR, sn.cR, sn.sS, sn.cS);
  const MultibodyAccelerations<T> a = multibody_body_accelerations<T>(x, thrust, tau_x, tau_y, tau_z, c, k);
  out(kPsi, T(x[kPsiRate]));
  out(kPsiRate, a.qdd[0] + w[0]);
  out(kTheta, T(x[kThetaRate]));
  out(kThetaRate, a.qdd[1] + w[1]);
  out(kRho, T(x[kRhoRate]));
  out(kRhoRate, a.qdd[2] + w[2]);
  out(kServo, T(x[kServoRate]));
  out(kServoRate, a.qdd[3] + w[3]);
}

/// Time derivative of the multibody state under held inputs and the disturbance w (M8): `out(i, v)`
/// receives entry i (MultibodyIndex order).
template <class T, class X, class Out>
void multibody_derivative(const X& x, const T& thrust, const T& tau_x, const T& tau_y, const T& tau_z, const T w[4],
                          const MultibodyCoefficients<T>& c, Out&& out) {
  multibody_derivative<T>(x, multibody_angle_sines<T>(x), thrust, tau_x, tau_y, tau_z, w, c, out);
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
  using std::sqrt;
  EulerZyx<T> e;
  const T c_pitch = sqrt(R[7] * R[7] + R[8] * R[8]);
  e.pitch = model_atan2(-R[6], c_pitch);
  e.roll = model_atan2(R[7], R[8]);
  e.yaw = model_atan2(R[3], R[0]);
  const Vec3<T> wb = mul_transposed(R, w);
  const T sr = R[7] / c_pitch, cr = R[8] / c_pitch;
  const T qs = wb[1] * sr + wb[2] * cr;
  e.roll_rate = wb[0] + qs * (-R[6] / c_pitch);
  e.pitch_rate = wb[1] * cr - wb[2] * sr;
  e.yaw_rate = qs / c_pitch;
  return e;
}

/// What a controller reads of a state: (M10), (M11) from the body-frame kinematics (b1 is R's
/// last row, w_b the body rates of M13; the yaw angle, which needs Psi, is left to the caller),
/// and the centre of mass height z = r S_Theta (M2) and its rate z' = r C_Theta Theta' (M5).
template <class T>
struct MultibodyLawInputs {
  T roll, roll_rate, pitch, pitch_rate, yaw_rate;  ///< rad, rad/s
  T z, vz;                                         ///< m, m/s
};

template <class T, class X>
MultibodyLawInputs<T> multibody_law_inputs(const X& x, const T& r) {
  using std::sqrt;
  T sT, cT, sR, cR, sS, cS;
  model_sincos(T(x[kTheta]), sT, cT);
  model_sincos(T(x[kRho]), sR, cR);
  model_sincos(T(x[kServo]), sS, cS);
  const MultibodyBodyKinematics<T> k = multibody_body_kinematics<T>(x, r, sT, cT, sR, cR, sS, cS);
  MultibodyLawInputs<T> y;
  const T c_pitch = sqrt(k.b1[1] * k.b1[1] + k.b1[2] * k.b1[2]);
  y.pitch = model_atan2(-k.b1[0], c_pitch);
  y.roll = model_atan2(k.b1[1], k.b1[2]);
  const T sr = k.b1[1] / c_pitch, cr = k.b1[2] / c_pitch;
  const T qs = k.w[1] * sr + k.w[2] * cr;
  y.roll_rate = k.w[0] + qs * (-k.b1[0] / c_pitch);
  y.pitch_rate = k.w[1] * cr - k.w[2] * sr;
  y.yaw_rate = qs / c_pitch;
  y.z = r * sT;
  y.vz = r * cT * T(x[kThetaRate]);
  return y;
}

/// (M10) without the rates: the Euler roll and pitch (rad) of a state, from b1 alone.
template <class T>
void euler_roll_pitch(const MultibodyAngleSines<T>& a, T& roll, T& pitch) {
  using std::sqrt;
  const Vec3<T> b1 = vehicle_vertical_in_body(a.sT, a.cT, a.sR, a.cR, a.sS, a.cS);
  pitch = model_atan2(-b1[0], sqrt(b1[1] * b1[1] + b1[2] * b1[2]));
  roll = model_atan2(b1[1], b1[2]);
}
template <class T, class X>
void euler_roll_pitch(const X& x, T& roll, T& pitch) {
  euler_roll_pitch<T>(multibody_angle_sines<T>(x), roll, pitch);
}

}  // namespace wallpush::multibody
