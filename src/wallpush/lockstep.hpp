// wallpush/lockstep.hpp: Monte Carlo repeats of one scenario run in lock-step, kLanes states at
// once in structure-of-arrays form, so that the compiler vectorises the plant step, the
// disturbance and the monitoring over the lanes. A plant offers it through
// PlantModule::lockstep (registry.hpp); its kernel is lockstep_batch.hpp's loop on its model.
//
// One source with the scalar loop (simulation.hpp): a kernel evaluates the core's own
// templates, the plant's model, the integrators (integrator.hpp), the torque-form contact law
// (contact_law.hpp), the X mixer with motor clipping (mixer.hpp), the divergence rule
// (divergence.hpp) and the noise stream (noise.hpp), so a lane gives the scalar loop's summary
// with the same seed, to the bit (tests Lockstep.*EqualsTheScalarLoopBitForBit* and
// SweepCli.TheScalarLoopGivesTheLockstepFilesByteForByte): --no-lockstep changes no file.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "wallpush/lockstep_kernel.hpp"
#include "wallpush/simulation.hpp"

namespace wallpush {

struct Scenario;

/// Lanes run together (two AVX2 or one AVX-512 vector of doubles).
inline constexpr int kLanes = kernel::kWidth;

/// The batch parameters of a scenario whose controller is `contact` (gains resolved), its
/// setpoint tables held in `tables`; the plant sets `initial` itself.
kernel::BatchParams batch_params(const Scenario& s, std::vector<double>& tables);

/// Runs the scenario once per seed through `batch` (kLanes lanes at a time; a partial batch is
/// padded with copies of its first seed, so a run's result depends only on its seed) and turns
/// the lanes' results into run summaries, in the order of `seeds`. `plant` names the source of a
/// non-finite state ("plant rigid").
std::vector<RunSummary> run_batches(const Scenario& s, const kernel::BatchParams& p, const std::string& plant,
                                    std::span<const std::uint64_t> seeds,
                                    const std::function<void(const std::uint64_t* seeds, kernel::LaneResult* out)>& batch);

/// The rigid plant's lock-step runs of a scenario (its PlantModule::lockstep).
std::vector<RunSummary> rigid_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds);

}  // namespace wallpush
