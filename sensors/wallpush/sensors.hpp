// wallpush/sensors.hpp: umbrella header of wallpush::sensors, the simulator's sensor model and lab-
// log writer.
#pragma once

#include "wallpush/sensors/lab_log_layouts.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"
