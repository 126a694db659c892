// wallpush/sliding/friction.hpp: the wall friction of the plants whose tip slips (spring2d,
// spring3d): their `friction:` block and the vehicle's identified coefficients.
#pragma once

#include "wallpush/schedule.hpp"
#include "wallpush/vehicle.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::sliding {

/// The `friction:` block of a plant that models slip: `static` and
/// `kinetic` (schedules of mu_s, mu_k in [0, 10], dimensionless; mu_k <= mu_s at every
/// breakpoint) and `stick_velocity` (m/s, > 0). Reads the block when the root has it (else
/// marks it read); the arguments hold the defaults and receive the values.
void read_wall_friction(const MapReader& root, Schedule& mu_static, Schedule& mu_kinetic, double& stick_velocity);
/// The vehicle's identified friction coefficients (`vehicle.friction`) as constant schedules,
/// when it gives them; otherwise the arguments keep their defaults.
void vehicle_wall_friction(const VehicleParams& v, Schedule& mu_static, Schedule& mu_kinetic);

}  // namespace wallpush::sliding
