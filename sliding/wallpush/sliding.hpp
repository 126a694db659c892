// wallpush/sliding.hpp: umbrella header of wallpush::sliding, what the plants whose tip slips
// share: the friction block, their options, slip metrics and plots, and the wall-slide controller.
#pragma once

#include "wallpush/sliding/friction.hpp"
#include "wallpush/sliding/slip_plant.hpp"
#include "wallpush/sliding/slip_tally.hpp"
#include "wallpush/sliding/wall_slide.hpp"
