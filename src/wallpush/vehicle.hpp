// wallpush/vehicle.hpp: the multirotor's physical parameters (report section 3) and the
// inertias derived from them.
//
// Inertia approximations of section 3 (a quarter of each rotor arm's mass at its tip, the rest
// spread uniformly; the manipulator's mass neglected):
//   I_phi   = 4 (1/2 * 3/4 m_arm (l_arm/sqrt2)^2 + 1/4 m_arm (l_arm/sqrt2)^2)    roll
//   I_theta = I_phi                                                            pitch
//   I_psi   = 4 (1/2 * 3/4 m_arm l_arm^2 + 1/4 m_arm l_arm^2)                   yaw
//   I_Psi   = I_psi   + m r^2   (contact yaw, Steiner about the contact point)
//   I_Theta = I_theta + m r^2   (contact pitch)
// (The report's "1/2 * 3/4" is as printed; it reproduces its 0.028 and 0.056 kg m^2.)
#pragma once

#include <optional>
#include <string>

namespace wallpush {

/// Standard gravity, m/s^2 (the report's 9.81).
inline constexpr double kGravity = 9.81;

/// Explicitly given inertias; each absent one is derived by the formulas above.
struct InertiaOverrides {
  std::optional<double> roll;           ///< I_phi, kg m^2
  std::optional<double> pitch;          ///< I_theta, kg m^2
  std::optional<double> yaw;            ///< I_psi, kg m^2
  std::optional<double> contact_yaw;    ///< I_Psi about the contact point, kg m^2
  std::optional<double> contact_pitch;  ///< I_Theta about the contact point, kg m^2
};

/// The default Coulomb friction coefficients of the end effector against the wall
/// (dimensionless): static mu_s (the tangential force stays below mu_s F_n while it sticks) and
/// kinetic mu_k <= mu_s (while it slips). Used by the vehicle, the scenarios' friction
/// schedules and the initial values of `wallpush fit`.
inline constexpr double kDefaultStaticFriction = 0.8, kDefaultKineticFriction = 0.6;

/// End-effector friction against the wall, for plants that model slip (sim2d) and for the
/// vehicle files written by `wallpush fit`. Dimensionless Coulomb coefficients.
struct FrictionCoefficients {
  double static_coefficient = kDefaultStaticFriction;    ///< mu_s
  double kinetic_coefficient = kDefaultKineticFriction;  ///< mu_k <= mu_s
};

/// Plain parameters of the vehicle; defaults are the report's quadrotor (section 3).
struct VehicleParams {
  std::string name = "report";            ///< label for outputs
  double mass = 1.4;                      ///< m, total mass including manipulator, kg
  double arm_mass = 0.2;                  ///< m_arm, one rotor arm with motor, kg
  double arm_length = 0.335;              ///< l_arm, centre to rotor axis, m
  double contact_distance = 0.5;          ///< r, centre of mass to contact point, m
  double max_motor_thrust = 8.5;          ///< per motor, N
  double yaw_moment_coefficient = 0.016;  ///< rotor drag torque per newton of thrust, m (assumed;
                                          ///< the report does not state it)
  double end_effector_mass = 0.033;       ///< manipulator arm and tip, kg (spring plant)
  InertiaOverrides inertia;               ///< given inertias (else derived)
  std::optional<FrictionCoefficients> friction;  ///< identified friction, if known
};

/// The inertias actually used, after derivation. All kg m^2.
struct Inertias {
  double roll;           ///< I_phi
  double pitch;          ///< I_theta
  double yaw;            ///< I_psi
  double contact_yaw;    ///< I_Psi
  double contact_pitch;  ///< I_Theta
};

/// Inertias of section 3, with any override taking precedence.
Inertias inertias(const VehicleParams& v);

/// Eq. 10: the largest pitch at which four motors at full thrust still carry the weight,
/// arccos(m g / (4 f_max)), rad. Requires a feasible hover (see validate).
double max_pitch(const VehicleParams& v);

/// Eq. 11: the pitch setpoint for a wall force F (N): arctan(F / (m g)), rad.
double pitch_for_force(const VehicleParams& v, double force);

/// Checks physical consistency; returns an empty string when valid, otherwise the problem and
/// the key it concerns as "key: problem". (The parser turns it into an InputError.)
std::string vehicle_problem(const VehicleParams& v);

/// The built-in vehicle called `name` ("report"); nullopt if there is none of that name.
std::optional<VehicleParams> builtin_vehicle(const std::string& name);

}  // namespace wallpush
