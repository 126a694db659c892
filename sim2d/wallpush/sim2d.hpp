// wallpush/sim2d.hpp: umbrella header of wallpush::sim2d, the Box2D spring plant (plant: spring2d).
#pragma once

#include "wallpush/sim2d/spring_plant.hpp"
