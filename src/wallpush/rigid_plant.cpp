// wallpush/rigid_plant.cpp: measurement and wall force of the rigid plant.
#include "wallpush/rigid_plant.hpp"

#include <cmath>

namespace wallpush {

std::string_view integrator_name(Integrator i) { return i == Integrator::euler ? "euler" : "rk4"; }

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
  const double r = coeff_.contact_distance;
  const double cP = std::cos(x[kContactYaw]), sP = std::sin(x[kContactYaw]);
  const double cT = std::cos(x[kContactPitch]), sT = std::sin(x[kContactPitch]);
  const double dP = x[kContactYawRate], dT = x[kContactPitchRate];
  // p = -r [cT cP, cT sP, -sT];  p' = -r (u_P Psi' + u_T Theta')
  y.x = -r * cT * cP;
  y.y = -r * cT * sP;
  y.z = r * sT;
  y.vx = -r * (-cT * sP * dP - sT * cP * dT);
  y.vy = -r * (cT * cP * dP - sT * sP * dT);
  y.vz = r * cT * dT;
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
