// wallpush/types.hpp: the values that flow between plant, controller and loop.
//
// Frames (used everywhere in wallpush):
//   wall frame W: origin at the end-effector's rest point on the wall, x = wall normal pointing
//     INTO the wall, y = lateral (along the wall, to the vehicle's left when it faces the wall),
//     z = up. The wall is the plane x = 0; the vehicle is at x < 0.
//   body frame: x forward (towards the wall at zero yaw), y left, z up (thrust axis).
//   contact frame x'y'z' (report fig. 3): x' along the arm from the centre of mass to the
//     contact point, rotated from W by contact yaw Psi about z and contact pitch Theta about y'.
// Angles in rad, rates in rad/s, forces in N, torques in N m, lengths in m.
#pragma once

namespace wallpush {

/// What the motors deliver (or what a controller asks for): collective thrust along body z and
/// body torques, on scalar T (double for Command; the lock-step kernel's lanes). SI: N and N m.
template <class T>
struct CommandOf {
  T thrust = T(0);        ///< T, N
  T torque_roll = T(0);   ///< tau_phi about body x, N m
  T torque_pitch = T(0);  ///< tau_theta about body y, N m
  T torque_yaw = T(0);    ///< tau_psi about body z, N m
};
/// A command in doubles: what flows between controller, mixer and plant.
using Command = CommandOf<double>;

/// Angular-acceleration disturbance added to the four equations of motion during one plant
/// step (report section 6.1), rad/s^2. Modelled as an external force at the centre of mass
/// (a gust) for the contact axes: it moves the vehicle but is not itself felt by the wall.
struct AngularDisturbance {
  double contact_yaw = 0.0;    ///< added to Psi_ddot
  double contact_pitch = 0.0;  ///< added to Theta_ddot
  double roll = 0.0;           ///< added to phi_ddot
  double pitch = 0.0;          ///< added to theta_ddot
};

/// Force the vehicle exerts on the wall, in the wall frame W, N.
struct WallForce {
  double normal = 0.0;    ///< along +x (into the wall); positive when pushing
  double lateral = 0.0;   ///< along +y
  double vertical = 0.0;  ///< along +z
};

/// What a controller can measure (motion capture and IMU): the report's "all states are
/// measurable" (section 5), plus the centre of mass position for free-flight controllers.
struct Measurement {
  double contact_yaw = 0.0, contact_yaw_rate = 0.0;      ///< Psi (rad), rad/s
  double contact_pitch = 0.0, contact_pitch_rate = 0.0;  ///< Theta (rad), rad/s
  double roll = 0.0, roll_rate = 0.0;                    ///< phi (rad), rad/s
  double pitch = 0.0, pitch_rate = 0.0;                  ///< theta (rad), rad/s
  double yaw = 0.0, yaw_rate = 0.0;  ///< body yaw psi from the wall normal (rad), rad/s
  double x = 0.0, y = 0.0, z = 0.0;  ///< centre of mass in W, m
  double vx = 0.0, vy = 0.0, vz = 0.0;  ///< its velocity in W, m/s
};

/// The four angles the loop watches every step (cheap to read from any plant state), rad. The
/// loop reads the pitch only for the divergence rule |pitch| > pi/2 (divergence.hpp).
struct MonitoredAngles {
  double contact_yaw, contact_pitch, roll, pitch;
};

/// Setpoints at one instant, from the scenario's schedules.
struct Setpoints {
  double force = 0.0;        ///< F_sp, wall normal force, N
  double contact_yaw = 0.0;  ///< Psi_sp, rad
  double altitude = 0.0;     ///< z_sp, centre-of-mass height above the contact point, m
  double lateral = 0.0;      ///< y_sp, centre-of-mass position along the wall, m (wall sliding)
};

}  // namespace wallpush
