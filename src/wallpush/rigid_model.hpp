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

#include <cmath>

#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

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
RigidAccelerations<T> rigid_accelerations(const T& roll, const T& pitch, const T& contact_pitch,
                                          const T& thrust, const T& tau_roll, const T& tau_pitch,
                                          const T& tau_yaw, const RigidCoefficients<T>& c) {
  using std::cos;
  using std::sin;
  const T s_phi = sin(roll), c_phi = cos(roll);
  const T s_th = sin(pitch), c_th = cos(pitch);
  RigidAccelerations<T> a;
  a.contact_yaw = (-s_th * tau_roll + c_th * s_phi * tau_pitch + c_th * c_phi * tau_yaw +
                   s_phi * thrust * c.contact_distance) /
                  c.inertia_contact_yaw;                                       // eq. 8
  a.roll = tau_roll / c.inertia_roll;                                          // eq. 15
  a.pitch = tau_pitch / c.inertia_pitch;                                       // I_theta theta'' = tau_theta
  a.contact_pitch = c.contact_distance * cos(contact_pitch) *
                    (c_phi * c_th * thrust - c.mass * c.gravity) / c.inertia_contact_pitch;  // eq. 18
  return a;
}

/// Acceleration of the centre of mass in W (m/s^2) for p = -r u(Psi, Theta), from the contact
/// angles, their rates and their accelerations.
template <class T>
void rigid_com_acceleration(const T& psi, const T& psi_rate, const T& psi_acc, const T& th,
                            const T& th_rate, const T& th_acc, const T& r, T out[3]) {
  using std::cos;
  using std::sin;
  const T cP = cos(psi), sP = sin(psi), cT = cos(th), sT = sin(th);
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
  using std::cos;
  using std::sin;
  T a[3];
  rigid_com_acceleration(psi, psi_rate, psi_acc, th, th_rate, th_acc, c.contact_distance, a);
  const T fx = sin(pitch) * cos(roll) * thrust;  // eq. 5, contact-yaw frame
  const T fy = -sin(roll) * thrust;
  const T fz = cos(pitch) * cos(roll) * thrust - c.mass * c.gravity;
  const T cP = cos(psi), sP = sin(psi);
  out[0] = cP * fx - sP * fy - c.mass * a[0];
  out[1] = sP * fx + cP * fy - c.mass * a[1];
  out[2] = fz - c.mass * a[2];
}

}  // namespace wallpush
