// wallpush/study/lockstep.hpp: the sweep's use of the lock-step kernels (wallpush/lockstep.hpp):
// Monte Carlo repeats of one scenario, kLanes at a time, on any plant whose module offers them
// (PlantModule::lockstep), each run the scalar loop's to the bit with the same seed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "wallpush/lockstep.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/study/records.hpp"

namespace wallpush::study {

using wallpush::kLanes;

/// True when run_lockstep handles the scenario: its plant offers a lock-step kernel, the
/// controller is `contact`, and the CPU has the kernels' instruction set. Gains must be
/// resolved (resolve_gains).
bool lockstep_supported(const Scenario& s);

/// Runs the scenario once per seed (the seed replaces s.seed); results in the order of `seeds`.
std::vector<RunEvents> run_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds);

}  // namespace wallpush::study
