// wallpush/rigid_plant.cpp: measurement and wall force of the rigid plant.
#include "wallpush/rigid_plant.hpp"

#include <cmath>

namespace wallpush {

RigidPlant::RigidPlant(const VehicleParams& vehicle, Integrator integrator)
    : coeff_(rigid_coefficients(vehicle)), integrator_(integrator) {}

Measurement RigidPlant::measure(const State& x) const {
  Measurement y;
  y.contact_yaw = x[kContactYaw];
  y.contact_yaw_rate = x[kContactYawRate];
  y.contact_pitch = x[kContactPitch];
  y.contact_pitch_rate = x[kContactPitchRate];
  y.roll = x[kRoll];
  y.roll_rate = x[kRollRate];
  y.pitch = x[kPitch];
  y.pitch_rate = x[kPitchRate];
  y.yaw = x[kContactYaw];
  y.yaw_rate = x[kContactYawRate];
  double p[3], v[3];
  rigid_com_state(x, coeff_.contact_distance, p, v);
  y.x = p[0], y.y = p[1], y.z = p[2];
  y.vx = v[0], y.vy = v[1], y.vz = v[2];
  return y;
}

WallForce RigidPlant::wall_force(const State& x, const Command& u) const {
  const auto a = rigid_accelerations(x[kRoll], x[kPitch], x[kContactPitch], u.thrust, u.torque_roll,
                                     u.torque_pitch, u.torque_yaw, coeff_);
  double f[3];
  rigid_wall_force(x[kContactYaw], x[kContactYawRate], a.contact_yaw, x[kContactPitch], x[kContactPitchRate],
                   a.contact_pitch, x[kRoll], x[kPitch], u.thrust, coeff_, f);
  return {f[0], f[1], f[2]};
}

}  // namespace wallpush
