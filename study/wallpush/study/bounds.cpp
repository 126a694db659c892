// wallpush/study/bounds.cpp: static_bounds (B1-B5) from the rigid model's wall force.
#include "wallpush/study/bounds.hpp"

#include <cmath>

#include "wallpush/registry.hpp"
#include "wallpush/rigid_model.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush::study {

StaticBounds static_bounds(const Scenario& s) {
  StaticBounds b;
  const VehicleParams& v = s.vehicle;
  b.max_pitch = max_pitch(v);
  b.actuator_force = v.mass * kGravity * std::tan(b.max_pitch);
  const double f_sp = s.setpoints.force.max();
  const double theta = pitch_for_force(s.controller.model, f_sp);
  b.actuator_margin = b.max_pitch - theta;
  const auto c = rigid_coefficients(v);
  const double psi = s.setpoints.contact_yaw(s.setpoints.contact_yaw.last_change_time());
  const double thrust = v.mass * kGravity / std::cos(theta);
  double f[3];
  rigid_wall_force(psi, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, theta, thrust, c, f);
  const PlantModule& plant = plant_of(s);
  b.mu_static = plant.static_friction ? plant.static_friction(s).min()
                : s.vehicle.friction             ? s.vehicle.friction->static_coefficient
                                                 : kDefaultStaticFriction;
  b.friction_margin = b.mu_static * f[0] - std::hypot(f[1], f[2]);  // (B3)
  const double f_tip_z = f[2] - v.end_effector_mass * kGravity;      // (B5)
  b.mu_lateral = std::abs(f[1]) / f[0];                               // (B4)
  b.mu_vertical = std::abs(f_tip_z) / f[0];
  b.lateral_margin = b.mu_static * f[0] - std::abs(f[1]);
  b.vertical_margin = b.mu_static * f[0] - std::abs(f_tip_z);
  return b;
}

}  // namespace wallpush::study
