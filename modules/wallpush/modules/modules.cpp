// wallpush/modules/modules.cpp: one registration line per plant or controller module outside the
// core (the core registers the rigid plant and the contact, contact-rate and baseline
// controllers itself).
#include "wallpush/modules/modules.hpp"

#include <mutex>

#include "wallpush/registry.hpp"
#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/sim2d/spring_plant.hpp"
#include "wallpush/sliding/wall_slide.hpp"
#include "wallpush/spring3d/spring3d_plant.hpp"

namespace wallpush::modules {

void register_modules() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_plant(sim2d::spring_plant_module());
    register_plant(multibody::multibody_plant_module());
    register_plant(spring3d::spring3d_plant_module());
    register_controller(sliding::wall_slide_controller_module());
  });
}

}  // namespace wallpush::modules
