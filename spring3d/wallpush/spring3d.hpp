// wallpush/spring3d.hpp: umbrella header of wallpush::spring3d, the 3-D spring contact plant
// (plant: spring3d): its model and plant.
#pragma once

#include "wallpush/spring3d/spring3d_model.hpp"
#include "wallpush/spring3d/spring3d_plant.hpp"
