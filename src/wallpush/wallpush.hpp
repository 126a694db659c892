// wallpush/wallpush.hpp: the core's umbrella header: the vehicle, the rigid model and plant, the
// controllers and their LQR design, scenarios and the registry, the simulation loop, run summaries
// and output files.
#pragma once

#include "wallpush/contact_controller.hpp"
#include "wallpush/baseline_controller.hpp"
#include "wallpush/controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/lqr.hpp"
#include "wallpush/output.hpp"
#include "wallpush/plant_outputs.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/simulation.hpp"
#include "wallpush/vehicle.hpp"

