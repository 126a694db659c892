// wallpush/vehicle.cpp: derived inertias and validation of the vehicle (report section 3).
#include "wallpush/vehicle.hpp"

#include <cmath>

namespace wallpush {

Inertias inertias(const VehicleParams& v) {
  const double m_arm = v.arm_mass, l = v.arm_length;
  const double l_diag = l / std::sqrt(2.0);
  // Section 3, as printed: 4 (1/2 * 3/4 m_arm l^2 + 1/4 m_arm l^2) with l -> l/sqrt2 for roll.
  const double i_roll = 4.0 * (0.5 * 0.75 * m_arm * l_diag * l_diag + 0.25 * m_arm * l_diag * l_diag);
  const double i_yaw = 4.0 * (0.5 * 0.75 * m_arm * l * l + 0.25 * m_arm * l * l);
  Inertias I{};
  I.roll = v.inertia.roll.value_or(i_roll);
  I.pitch = v.inertia.pitch.value_or(i_roll);
  I.yaw = v.inertia.yaw.value_or(i_yaw);
  const double mr2 = v.mass * v.contact_distance * v.contact_distance;
  I.contact_yaw = v.inertia.contact_yaw.value_or(I.yaw + mr2);
  I.contact_pitch = v.inertia.contact_pitch.value_or(I.pitch + mr2);
  return I;
}

double max_pitch(const VehicleParams& v) {
  return std::acos(v.mass * kGravity / (4.0 * v.max_motor_thrust));
}

double pitch_for_force(const VehicleParams& v, double force) {
  return std::atan(force / (v.mass * kGravity));
}

namespace {
bool positive(double x) { return std::isfinite(x) && x > 0.0; }
}  // namespace

std::string vehicle_problem(const VehicleParams& v) {
  if (!positive(v.mass)) return "mass: must be a positive number of kg";
  if (!positive(v.arm_mass)) return "arm_mass: must be a positive number of kg";
  if (!(4.0 * v.arm_mass < v.mass)) return "arm_mass: four rotor arms must weigh less than the vehicle's mass";
  if (!positive(v.arm_length)) return "arm_length: must be a positive number of m";
  if (!positive(v.contact_distance)) return "contact_distance: must be a positive number of m";
  if (!positive(v.max_motor_thrust)) return "max_motor_thrust: must be a positive number of N";
  if (!(4.0 * v.max_motor_thrust > v.mass * kGravity))
    return "max_motor_thrust: four motors (" + std::to_string(4.0 * v.max_motor_thrust) +
           " N) cannot carry the weight m g = " + std::to_string(v.mass * kGravity) + " N: hover is infeasible";
  if (!positive(v.yaw_moment_coefficient)) return "yaw_moment_coefficient: must be a positive number of m";
  if (!positive(v.end_effector_mass)) return "end_effector_mass: must be a positive number of kg";
  const auto check = [](const std::optional<double>& x, const char* key) -> std::string {
    if (x && !positive(*x)) return std::string("inertia.") + key + ": must be a positive number of kg m^2";
    return {};
  };
  for (auto [x, k] : {std::pair{&v.inertia.roll, "roll"}, {&v.inertia.pitch, "pitch"}, {&v.inertia.yaw, "yaw"},
                      {&v.inertia.contact_yaw, "contact_yaw"}, {&v.inertia.contact_pitch, "contact_pitch"}})
    if (auto p = check(*x, k); !p.empty()) return p;
  // The inertias the section 3 formulas derive from valid masses and lengths can still under-
  // or overflow (arm_length 1e-200 m gives a roll inertia of 0, and a division by it).
  const Inertias I = inertias(v);
  for (auto [x, k] : {std::pair{I.roll, "roll"}, {I.pitch, "pitch"}, {I.yaw, "yaw"}, {I.contact_yaw, "contact_yaw"},
                      {I.contact_pitch, "contact_pitch"}})
    if (!positive(x))
      return std::string("inertia.") + k + ": the " + k + " inertia derived from the masses and lengths is " +
             std::to_string(x) + " kg m^2, not a positive finite number: give inertia." + k + " or other masses and lengths";
  if (v.friction) {
    const auto& f = *v.friction;
    if (!(std::isfinite(f.static_coefficient) && f.static_coefficient >= 0))
      return "friction.static: must be a number >= 0";
    if (!(std::isfinite(f.kinetic_coefficient) && f.kinetic_coefficient >= 0))
      return "friction.kinetic: must be a number >= 0";
    if (f.kinetic_coefficient > f.static_coefficient)
      return "friction.kinetic: mu_k must not exceed mu_s (" + std::to_string(f.static_coefficient) + ")";
  }
  return {};
}

std::optional<VehicleParams> builtin_vehicle(const std::string& name) {
  if (name == "report") return VehicleParams{};
  return std::nullopt;
}

}  // namespace wallpush
