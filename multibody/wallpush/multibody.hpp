// wallpush/multibody.hpp: umbrella header of wallpush::multibody, the exact multibody plant (plant:
// multibody): its model, coordinates, linearisation and plant.
#pragma once

#include "wallpush/multibody/multibody_coordinates.hpp"
#include "wallpush/multibody/multibody_kinematics.hpp"
#include "wallpush/multibody/multibody_linear.hpp"
#include "wallpush/multibody/multibody_model.hpp"
#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/multibody/small_algebra.hpp"
