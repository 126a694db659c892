// wallpush/spring3d/spring3d_model.hpp: the 3-D spring plant's equations, the
// report's spring model (eqs. 33-37) on the exact multibody dynamics of multibody_model.hpp,
// written once on a generic scalar T.
//
// Mechanism. W as in types.hpp: the wall is the plane x = 0, x into the wall, z up. The
// end-effector (tip) is a point mass m_e at p_e; the vehicle (mass m, inertias I) sits on a
// massless arm of variable length l from the tip, an axial spring-damper (eqs. 33-35) with rest
// length r; the arm's direction and the vehicle's attitude are the multibody plant's (M1):
//   (S1) q = [Psi, Theta, rho, s, l, x_e, y_e, z_e]; u = Rz(Psi) Ry(Theta) e_x (tip minus
//        centre of mass over l), p = -l u (centre of mass from the tip), R as in (M1).
// With l = r and p_e = 0 it is the multibody plant (M1-M14), to which it converges as k grows.
// Kane's equations, written as the multibody plant's with the tip as a moving base:
//   (S2) the rotations, as (M7) with r -> l and the base acceleration a_e and the Coriolis term
//        of the arm's extension a_x = -2 l' (w2 x u) added to a_com:
//          M q_rot'' = f + Jv^T F_e,  F_e = -m (a_e + a_x)      (Jv_3 = Jv_4 = 0)
//   (S3) the arm:  l'' = u . a_e - (u . F + k (l - r) + c l') / m + l (|w2|^2 - (w2 . u)^2)
//        (F = T R e_z - m g e_z; the last term is the centripetal pull of the turning arm)
//   (S4) the force of the arm on the tip (the vehicle's Newton equation, the arm massless):
//          F_arm = F - m a_com,  a_com = a_e + Jv_1 Psi'' + Jv_2 Theta'' - l'' u + a_b + a_x
//   (S5) (S2)-(S4) are linear in a_e: F_arm = F_0 - (M_a - m_e I) a_e, with the tip's apparent
//        mass M_a = (m + m_e) I - m u u^T - m^2 J H J^T (J = [Jv_1 Jv_2], H the top-left 2x2
//        block of M^-1) and F_0 = F_arm at a_e = 0;
//   (S6) the tip:  M_a a_e = F_0 - m_e g e_z + F_c   (F_c: the wall's force on the tip).
// The wall (eqs. 37-38 in 3-D), by contact mode:
//   (S7) stuck:   a_e = 0, F_c = -(F_0 - m_e g e_z); it holds while N = -F_c,x > 0 and
//                 |F_c,t| <= mu_s N (t: the y, z components);
//        sliding: a_e,x = 0, F_c = -N [1, mu_k d_y, mu_k d_z] with d the unit sliding direction
//                 in the wall plane (the tip's velocity at the start of the step): (S6) is three
//                 linear equations in a_e,y, a_e,z and N;
//        lifted:  F_c = 0, a_e = M_a^-1 (F_0 - m_e g e_z).
//   (S8) the force on the wall is -F_c (WallForce), N.
// The disturbance accelerates the four rotations by w (M8), after (S2)-(S7): the wall feels it
// only through the motion it causes, as on the rigid and multibody plants.
// Mode changes (spring3d_plant.cpp) are events between sub-steps: stuck -> sliding when
// |F_c,t| > mu_s N (d: the direction in which (S7)'s sliding acceleration points along d,
// found by Newton's method from -F_c,t / |F_c,t|; M_a is anisotropic), -> lifted when N <= 0;
// sliding -> stuck when the in-plane velocity reverses, or is below stick_velocity and slowing
// down (the tip's in-plane velocity set to
// zero, the vehicle's velocities changed by the same linear map as (S5), an impulse at the
// tip); lifted -> stuck or sliding when the tip reaches x = 0 (a plastic impact: x_e' -> 0).
//
// The planar constraint (`planar: {enabled: true}`, sim2d's plane; spring3d_plant.hpp), for the
// comparison with sim2d (report section 10.2 seen from above). Two ideal (workless: Theta' = 0,
// z_e' = 0) constraints:
//   (S9)  Theta = 0, Theta' = 0 (contact pitch held at 0): the arm and hence the centre of
//         mass p_e - l u stay in the horizontal plane; the rotations' row and column 2 of (S2)
//         are dropped (Theta'' = 0), Jv_2 leaves (S4) and (S5): M_a = (m + m_e) I - m u u^T
//         - m^2 H_PsiPsi Jv_1 Jv_1^T, H_PsiPsi the Psi entry of the reduced M^-1;
//   (S10) z_e = z_e0, z_e' = 0 (the tip on a lateral rail): a_e,z = 0 and F_c,z is the rail's
//         vertical reaction, unknown in every mode; the cone (S7) becomes sim2d's lateral
//         Coulomb law (eqs. 37-38): stuck while |F_c,y| <= mu_s N, sliding
//         F_c = [-N, -mu_k N d_y, F_c,z] with d = (+-1, 0), unknowns a_e,y, N, F_c,z; lifted
//         F_c = [0, 0, F_c,z], unknowns a_e,x, a_e,y, F_c,z;
//   (S11) the arm's roll rho and the servo s stay free: at Theta = 0, rho is the vehicle's roll
//         about the horizontal arm and s its pitch, which sim2d integrates with the rigid model
//         (its lateral thrust -S_phi T is what the contact controller steers with); holding rho
//         too left the controller without its yaw loop (measured: the slide twice sim2d's).
// With (S9)-(S10) the translational mechanism is exactly sim2d's: a centre of mass m and a tip
// m_e in the horizontal plane, joined by the axial spring-damper (S3) along u = [C_Psi, S_Psi, 0]
// (sim2d's eqs. 32-35), the arm rigid in yaw relative to the vehicle (sim2d's wheel joint), the
// tip on the wall x = 0 with sim2d's two-coefficient lateral friction. The rotations stay the
// exact ones ((M7) without Theta), where sim2d keeps the rigid model's decoupled ones; the yaw
// inertia about the centre of mass differs:
//   (S12) a1 . I_W a1 = I_roll S_s^2 + I_yaw C_s^2 (rho = 0, s the vehicle's pitch) against
//         sim2d's I_psi = I_yaw: 0.0499 against 0.056 kg m^2 at the report's 0.49 rad; equal at
//         every pitch when I_roll = I_yaw (tests/spring3d/test_spring3d_planar.cpp).
// The contact-pitch disturbance is dropped (the constraint takes it).
#pragma once

#include <array>
#include <cmath>

#include "wallpush/multibody/multibody_model.hpp"

namespace wallpush::spring3d {

using multibody::Mat3;
using multibody::Vec3;

/// Index of each entry of the spring3d state: the multibody plant's eight, then the arm length
/// and the tip's position on/off the wall with their rates. rad, rad/s, m, m/s.
enum Spring3dIndex : int {
  kArmLength = multibody::kMultibodyStateSize,  ///< l, m
  kArmLengthRate,                               ///< l', m/s
  kTipX,                                        ///< x_e, m (0 on the wall, < 0 lifted)
  kTipXRate,
  kTipY,                                        ///< y_e, m
  kTipYRate,
  kTipZ,                                        ///< z_e, m
  kTipZRate,
  kSpring3dStateSize
};

/// How the tip meets the wall over a sub-step (S7).
enum class ContactMode : int { stuck = 0, sliding = 1, lifted = 2 };

/// Constants of the spring3d model on scalar type T.
template <class T>
struct Spring3dCoefficients {
  multibody::MultibodyCoefficients<T> body;  ///< vehicle mass, inertias, g; contact_distance = r
  T ee_mass;                                 ///< m_e, kg
  T stiffness;                               ///< k, N/m (eq. 34)
  T damping;                                 ///< c, N s/m
  bool planar = false;                       ///< (S9), (S10): contact pitch and the tip's height held
};

/// (S9): contact pitch held in (M7): its row and column replaced by the identity's and f_2 = 0,
/// so that the LDL^T solve gives Theta'' = 0 and the reduced system's solution in Psi, rho, s;
/// Jv_2 leaves (S4), (S5) and the tip's impulses.
template <class T>
void hold_contact_pitch(multibody::MultibodyBodySystem<T>& s) {
  for (int j = 0; j < 4; ++j) s.M[1][j] = s.M[j][1] = T(0);
  s.M[1][1] = T(1);
  s.f[1] = T(0);
  s.Jb[1] = {T(0), T(0), T(0)};
}

/// What (S2)-(S8) give at one state in one mode.
template <class T>
struct Spring3dAccelerations {
  std::array<T, 4> qdd;     ///< Psi'', Theta'', rho'', s'' without the disturbance, rad/s^2
  T ldd;                    ///< l'', m/s^2
  Vec3<T> a_e;              ///< the tip's acceleration in W, m/s^2
  Vec3<T> contact;          ///< F_c, the wall's force on the tip in W, N (the force on the wall is -F_c)
  Mat3<T> R;                ///< the vehicle's orientation (M1)
  Vec3<T> u_b;              ///< u in the body frame (b3 of M12)
  std::array<T, 4> h0, h1;  ///< the first two columns of M^-1 (for impulses at the tip)
  Vec3<T> J0, J1;           ///< Jv_1, Jv_2 in the body frame, m
};

/// Solves the 3x3 system A z = b (row-major A) by Cramer's rule; A is well conditioned here
/// (an apparent mass, or its sliding variant with N's column), kg and dimensionless entries.
template <class T>
Vec3<T> solve3(const Mat3<T>& A, const Vec3<T>& b) {
  const T c00 = A[4] * A[8] - A[5] * A[7], c01 = A[5] * A[6] - A[3] * A[8], c02 = A[3] * A[7] - A[4] * A[6];
  const T det = A[0] * c00 + A[1] * c01 + A[2] * c02;
  const T inv = T(1) / det;
  const T c10 = A[2] * A[7] - A[1] * A[8], c11 = A[0] * A[8] - A[2] * A[6], c12 = A[1] * A[6] - A[0] * A[7];
  const T c20 = A[1] * A[5] - A[2] * A[4], c21 = A[2] * A[3] - A[0] * A[5], c22 = A[0] * A[4] - A[1] * A[3];
  return {(c00 * b[0] + c10 * b[1] + c20 * b[2]) * inv, (c01 * b[0] + c11 * b[1] + c21 * b[2]) * inv,
          (c02 * b[0] + c12 * b[1] + c22 * b[2]) * inv};
}

/// (S5): the tip's apparent mass in W, M_a = R M_b R^T, column j = R M_b r_j with r_j = R^T e_j
/// (R's row j), and M_b v = (m + m_e) v - m u (u . v) - m^2 J H J^T v (never formed: three
/// products; H = the top-left 2x2 of M^-1), kg.
template <class T>
struct TipApparentMass {
  const Mat3<T>& R;
  const Vec3<T>& u;         ///< the arm's direction b3 in the body frame
  const Vec3<T>& J0;        ///< Jv_1 in the body frame, m
  const Vec3<T>& J1;        ///< Jv_2 in the body frame, m
  T m, m_e;                 ///< vehicle and tip mass, kg
  T H00, H01, H11;          ///< entries of M^-1
  T m2 = m * m;             ///< kg^2

  /// M_b v, N for v in m/s^2.
  Vec3<T> body(const Vec3<T>& v) const {
    using multibody::dot;
    const T uv = dot(u, v), j0 = dot(J0, v), j1 = dot(J1, v);
    const T c0 = m2 * (H00 * j0 + H01 * j1), c1 = m2 * (H01 * j0 + H11 * j1);
    Vec3<T> r;
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) r[i] = (m + m_e) * v[i] - m * u[i] * uv - c0 * J0[i] - c1 * J1[i];
    return r;
  }
  /// Column j of M_a.
  Vec3<T> column(int j) const { return multibody::mul(R, body(Vec3<T>{R[3 * j], R[3 * j + 1], R[3 * j + 2]})); }
};

/// (S6), (S7), (S10): the tip's acceleration a_e and the wall's force F_c in the sliding and
/// lifted modes, from M_a a_e = b + F_c with the mode's constraints (sliding: a_e,x = 0 and
/// F_c = -n (1, mu_k d_y, mu_k d_z), n the third unknown; lifted: F_c = 0; planar: a_e,z = 0 with
/// the rail's F_c,z the third unknown).
template <class T>
void solve_tip(const TipApparentMass<T>& Ma, const Vec3<T>& b, ContactMode mode, bool planar, const T& mu_k,
               const T& d_y, const T& d_z, Spring3dAccelerations<T>& out) {
  const Vec3<T> M1 = Ma.column(1), M2 = Ma.column(2);
  if (planar) {
    if (mode == ContactMode::lifted) {
      const Vec3<T> M0 = Ma.column(0);
      const Vec3<T> z = solve3(Mat3<T>{M0[0], M1[0], T(0), M0[1], M1[1], T(0), M0[2], M1[2], T(-1)}, b);
      out.a_e = {z[0], z[1], T(0)};
      out.contact = {T(0), T(0), z[2]};
    } else {
      const Vec3<T> z = solve3(Mat3<T>{M1[0], T(1), T(0), M1[1], mu_k * d_y, T(0), M1[2], T(0), T(-1)}, b);
      out.a_e = {T(0), z[0], T(0)};
      out.contact = {-z[1], -z[1] * mu_k * d_y, z[2]};
    }
  } else if (mode == ContactMode::lifted) {
    const Vec3<T> M0 = Ma.column(0);
    out.a_e = solve3(Mat3<T>{M0[0], M1[0], M2[0], M0[1], M1[1], M2[1], M0[2], M1[2], M2[2]}, b);
    out.contact = {T(0), T(0), T(0)};
  } else {
    const Mat3<T> A{M1[0], M2[0], T(1), M1[1], M2[1], mu_k * d_y, M1[2], M2[2], mu_k * d_z};
    const Vec3<T> z = solve3(A, b);
    out.a_e = {T(0), z[0], z[1]};
    out.contact = {-z[2], -z[2] * mu_k * d_y, -z[2] * mu_k * d_z};
  }
}

/// (S2)-(S8) at state x (Spring3dIndex order) in `mode`, for thrust (N) and body torques (N m);
/// mu_k and the sliding direction (d_y, d_z) (a unit vector) are read in the sliding mode only.
/// With `contact` false in the stuck mode, only qdd and ldd are computed (what a derivative
/// needs); R, u_b, J0, J1 are set in every mode when `contact` is true, h0 and h1 in the sliding
/// and lifted modes.
template <class T, class X>
Spring3dAccelerations<T> spring3d_accelerations(const X& x, ContactMode mode, const T& mu_k, const T& d_y,
                                                const T& d_z, const T& thrust, const T& tau_x, const T& tau_y,
                                                const T& tau_z, const Spring3dCoefficients<T>& c, bool contact = true) {
  using namespace multibody;
  T sP, cP, sT, cT, sR, cR, sS, cS;
  model_sincos(T(x[kPsi]), sP, cP);
  model_sincos(T(x[kTheta]), sT, cT);
  model_sincos(T(x[kRho]), sR, cR);
  model_sincos(T(x[kServo]), sS, cS);
  const T l = T(x[kArmLength]), ld = T(x[kArmLengthRate]);
  const T m = c.body.mass;
  const MultibodyBodyKinematics<T> k = multibody_body_kinematics<T>(x, l, sT, cT, sR, cR, sS, cS);
  MultibodyBodySystem<T> s = multibody_body_system<T>(x, thrust, tau_x, tau_y, tau_z, c.body, k);
  Spring3dAccelerations<T> out;
  // (S2) the extension's Coriolis term a_x = -2 l' (w2 x u), in the body frame.
  const Vec3<T> w2u = cross(k.w2, k.b3);
  const Vec3<T> a_x{T(-2) * ld * w2u[0], T(-2) * ld * w2u[1], T(-2) * ld * w2u[2]};
  const Vec3<T> Fx{-m * a_x[0], -m * a_x[1], -m * a_x[2]};
  s.f[0] = s.f[0] + dot(s.Jb[0], Fx);
  s.f[1] = s.f[1] + dot(s.Jb[1], Fx);
  if (c.planar) hold_contact_pitch(s);  // (S9)
  const Ldlt4<T> L = ldlt4_factor(s.M);
  const std::array<T, 4> q0 = ldlt4_solve(L, s.f);
  // (S3) at a_e = 0.
  const T w2w2 = dot(k.w2, k.w2), w2u_ = dot(k.w2, k.b3);
  const T l0 = -(dot(k.b3, s.F_b) + c.stiffness * (l - c.body.contact_distance) + c.damping * ld) / m +
               l * (w2w2 - w2u_ * w2u_);
  if (mode == ContactMode::stuck && !contact) {
    out.qdd = q0;
    out.ldd = l0;
    return out;
  }
  out.R = multibody_rotation<T>(sP, cP, sT, cT, sR, cR, sS, cS);
  out.u_b = k.b3;
  out.J0 = s.Jb[0];
  out.J1 = s.Jb[1];
  // (S4) at a_e = 0: F_0 in the body frame, then in W with the tip's weight: b = F_0 - m_e g e_z.
  Vec3<T> F0;
  #pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
    F0[i] = s.F_b[i] - m * (s.a_b[i] + a_x[i] + s.Jb[0][i] * q0[0] + s.Jb[1][i] * q0[1] - l0 * k.b3[i]);
  Vec3<T> b = mul(out.R, F0);
  b[2] = b[2] - c.ee_mass * c.body.gravity;
  if (mode == ContactMode::stuck) {
    out.qdd = q0;
    out.ldd = l0;
    out.a_e = {T(0), T(0), T(0)};
    out.contact = {-b[0], -b[1], -b[2]};
    return out;
  }
  const T e0[4] = {T(1), T(0), T(0), T(0)}, e1[4] = {T(0), T(1), T(0), T(0)};
  out.h0 = ldlt4_solve(L, e0);
  out.h1 = ldlt4_solve(L, e1);
  const TipApparentMass<T> Ma{out.R, k.b3, s.Jb[0], s.Jb[1], m, c.ee_mass, out.h0[0], out.h1[0], out.h1[1]};
  solve_tip(Ma, b, mode, c.planar, mu_k, d_y, d_z, out);
  // (S2), (S3) with the tip's acceleration.
  const Vec3<T> aeb = mul_transposed(out.R, out.a_e);
  const T g0 = -m * dot(s.Jb[0], aeb), g1 = -m * dot(s.Jb[1], aeb);
  #pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) out.qdd[i] = q0[i] + out.h0[i] * g0 + out.h1[i] * g1;
  out.ldd = l0 + dot(k.b3, aeb);
  return out;
}

}  // namespace wallpush::spring3d
