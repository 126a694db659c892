// wallpush/rigid_model.hpp: the report's rigid fixed-contact-point model (section 4), written
// once on a generic scalar so the plant (double), the identification (Ceres jets) and the
// lock-step Monte Carlo (arrays) evaluate the very same equations.
//
// States: contact yaw Psi, contact pitch Theta, roll phi, pitch theta and their rates.
// Inputs: thrust T, body torques tau_phi, tau_theta, tau_psi; disturbance w (rad/s^2).
//   eq. 8 :  I_Psi   Psi''   = -S_theta tau_phi + C_theta S_phi tau_theta
//                              + C_theta C_phi tau_psi + S_phi T r              (+ I_Psi w_Psi)
//   eq. 15:  I_phi   phi''   = tau_phi                                          (+ I_phi w_phi)
//   pitch :  I_theta theta'' = tau_theta                                        (+ ...)
//   eq. 18:  I_Theta Theta'' = r C_Theta (C_phi C_theta T - m g)                (+ ...)
// Wall force (W frame), the arm being a rigid link: the vehicle's translational balance
//   m a_com = F_thrust + F_gravity + F_gust + F_contact,  F_on_wall = -F_contact, so
//   F_on_wall = Rz(Psi) [S_theta C_phi T, -S_phi T, C_theta C_phi T]^T (eq. 5 rotated to W)
//               - [0, 0, m g]^T - m a_com(Psi, Theta; accelerations without w),
// with the centre of mass on the sphere p = -r u,  u = [C_Theta C_Psi, C_Theta S_Psi, -S_Theta]
// (u points from the centre of mass to the contact point; positive Theta puts the centre of
// mass above the contact point, z = r S_Theta). The gust that produces w cancels its own
// inertial term, so the wall feels the disturbance only through the motion it causes.
#pragma once

#include <array>
#include <cmath>

#include "wallpush/fast_math.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// Index of each entry of the rigid state vector (the order of timeseries.csv):
/// [Psi, Psi', Theta, Theta', phi, phi', theta, theta'], rad and rad/s.
enum RigidIndex : int {
  kContactYaw = 0,
  kContactYawRate,
  kContactPitch,
  kContactPitchRate,
  kRoll,
  kRollRate,
  kPitch,
  kPitchRate,
  kRigidStateSize
};

/// Constants of the rigid model on scalar type T (double, ceres::Jet, arrays).
template <class T>
struct RigidCoefficients {
  T mass;              ///< m, kg
  T contact_distance;  ///< r, m
  T gravity;           ///< g, m/s^2
  T inertia_roll;      ///< I_phi, kg m^2
  T inertia_pitch;     ///< I_theta, kg m^2
  T inertia_contact_yaw;    ///< I_Psi, kg m^2
  T inertia_contact_pitch;  ///< I_Theta, kg m^2
};

/// Coefficients of the report's model for a vehicle (section 3 inertias unless overridden).
inline RigidCoefficients<double> rigid_coefficients(const VehicleParams& v) {
  const Inertias I = inertias(v);
  return {v.mass, v.contact_distance, kGravity, I.roll, I.pitch, I.contact_yaw, I.contact_pitch};
}

/// Angular accelerations of the four rigid-model axes, rad/s^2.
template <class T>
struct RigidAccelerations {
  T contact_yaw, contact_pitch, roll, pitch;
};

/// Eqs. 8, 15, 18 and the pitch equation, without disturbance. Only roll, pitch and contact
/// pitch enter (the model is invariant in Psi). Inputs in N and N m.
template <class T>
[[gnu::always_inline]] inline RigidAccelerations<T> rigid_accelerations(const T& roll, const T& pitch, const T& contact_pitch,
                                          const T& thrust, const T& tau_roll, const T& tau_pitch,
                                          const T& tau_yaw, const RigidCoefficients<T>& c) {
  T s_phi, c_phi, s_th, c_th;
  model_sincos(roll, s_phi, c_phi);
  model_sincos(pitch, s_th, c_th);
  RigidAccelerations<T> a;
  a.contact_yaw = (-s_th * tau_roll + c_th * s_phi * tau_pitch + c_th * c_phi * tau_yaw +
                   s_phi * thrust * c.contact_distance) /
                  c.inertia_contact_yaw;                                       // eq. 8
  a.roll = tau_roll / c.inertia_roll;                                          // eq. 15
  a.pitch = tau_pitch / c.inertia_pitch;                                       // I_theta theta'' = tau_theta
  a.contact_pitch = c.contact_distance * model_cos(contact_pitch) *
                    (c_phi * c_th * thrust - c.mass * c.gravity) / c.inertia_contact_pitch;  // eq. 18
  return a;
}

/// Acceleration of the centre of mass in W (m/s^2) for p = -r u(Psi, Theta), from the contact
/// angles, their rates and their accelerations.
template <class T>
void rigid_com_acceleration(const T& psi, const T& psi_rate, const T& psi_acc, const T& th,
                            const T& th_rate, const T& th_acc, const T& r, T out[3]) {
  T cP, sP, cT, sT;
  model_sincos(psi, sP, cP);
  model_sincos(th, sT, cT);
  // Derivatives of u = [cT cP, cT sP, -sT]:
  //   u_P = [-cT sP, cT cP, 0], u_T = [-sT cP, -sT sP, -cT],
  //   u_PP = [-cT cP, -cT sP, 0], u_PT = [sT sP, -sT cP, 0], u_TT = [-cT cP, -cT sP, sT].
  const T pp = psi_rate * psi_rate, pt = T(2) * psi_rate * th_rate, tt = th_rate * th_rate;
  const T ux = -cT * sP * psi_acc - sT * cP * th_acc - cT * cP * pp + sT * sP * pt - cT * cP * tt;
  const T uy = cT * cP * psi_acc - sT * sP * th_acc - cT * sP * pp - sT * cP * pt - cT * sP * tt;
  const T uz = -cT * th_acc + sT * tt;
  out[0] = -r * ux;
  out[1] = -r * uy;
  out[2] = -r * uz;
}

/// The force the vehicle exerts on the wall in W (see the formula block above), N.
template <class T>
void rigid_wall_force(const T& psi, const T& psi_rate, const T& psi_acc, const T& th,
                      const T& th_rate, const T& th_acc, const T& roll, const T& pitch,
                      const T& thrust, const RigidCoefficients<T>& c, T out[3]) {
  T a[3];
  rigid_com_acceleration(psi, psi_rate, psi_acc, th, th_rate, th_acc, c.contact_distance, a);
  T s_th, c_th, s_phi, c_phi, sP, cP;
  model_sincos(pitch, s_th, c_th);
  model_sincos(roll, s_phi, c_phi);
  model_sincos(psi, sP, cP);
  const T fx = s_th * c_phi * thrust;  // eq. 5, contact-yaw frame
  const T fy = -s_phi * thrust;
  const T fz = c_th * c_phi * thrust - c.mass * c.gravity;
  out[0] = cP * fx - sP * fy - c.mass * a[0];
  out[1] = sP * fx + cP * fy - c.mass * a[1];
  out[2] = fz - c.mass * a[2];
}

/// Time derivative of the rigid state under the held command (N, N m) and disturbance (rad/s^2):
///   x' = [Psi', Psi''+w_Psi, Theta', Theta''+w_Theta, phi', phi''+w_phi, theta', theta''+w_theta]
/// with the accelerations of rigid_accelerations (eqs. 8, 15, 18, pitch). `x[i]` reads entry i of
/// the state (RigidIndex order), `out(i, v)` receives entry i of the derivative: the scalar plant
/// passes arrays, the lock-step kernel a view of one lane of its batch.
template <class T, class X, class Out>
[[gnu::always_inline]] inline void rigid_derivative(const X& x, const T& thrust, const T& tau_roll, const T& tau_pitch,
                                                    const T& tau_yaw, const T w[4], const RigidCoefficients<T>& c,
                                                    Out&& out) {
  const auto a = rigid_accelerations<T>(x[kRoll], x[kPitch], x[kContactPitch], thrust, tau_roll, tau_pitch, tau_yaw, c);
  out(kContactYaw, T(x[kContactYawRate]));
  out(kContactYawRate, a.contact_yaw + w[0]);
  out(kContactPitch, T(x[kContactPitchRate]));
  out(kContactPitchRate, a.contact_pitch + w[1]);
  out(kRoll, T(x[kRollRate]));
  out(kRollRate, a.roll + w[2]);
  out(kPitch, T(x[kPitchRate]));
  out(kPitchRate, a.pitch + w[3]);
}

/// Centre of mass position p = -r u(Psi, Theta) and velocity p' = -r (u_P Psi' + u_T Theta') in W
/// (m, m/s), from the rigid state: what a controller measures of it.
template <class T, class X>
[[gnu::always_inline]] inline void rigid_com_state(const X& x, const T& r, T p[3], T v[3]) {
  T cP, sP, cT, sT;
  model_sincos(T(x[kContactYaw]), sP, cP);
  model_sincos(T(x[kContactPitch]), sT, cT);
  const T dP = x[kContactYawRate], dT = x[kContactPitchRate];
  p[0] = -r * cT * cP;
  p[1] = -r * cT * sP;
  p[2] = r * sT;
  v[0] = -r * (-cT * sP * dP - sT * cP * dT);
  v[1] = -r * (cT * cP * dP - sT * sP * dT);
  v[2] = r * cT * dT;
}

}  // namespace wallpush
