// wallpush/study/lockstep.cpp: the sweep's lock-step entry, through the plant's registered
// kernel (wallpush/lockstep.hpp).
#include "wallpush/study/lockstep.hpp"

#include "wallpush/registry.hpp"

namespace wallpush::study {

bool lockstep_supported(const Scenario& s) {
  static const bool cpu = kernel::cpu_supported();
  const PlantModule* p = find_plant(s.plant);
  return cpu && p && p->lockstep && s.controller.type == "contact";
}

std::vector<RunEvents> run_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds) {
  const std::vector<RunSummary> runs = plant_of(s).lockstep(s, seeds);
  std::vector<RunEvents> out(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    out[k].summary = runs[k];
    out[k].first_saturation = runs[k].first_saturation_at;
  }
  return out;
}

}  // namespace wallpush::study
