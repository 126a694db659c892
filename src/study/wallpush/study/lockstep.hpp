// wallpush/study/lockstep.hpp: Monte Carlo repeats of one rigid-plant scenario run in lock-step,
// kLanes states at once in structure-of-arrays form, so the compiler vectorises the plant step,
// the disturbance and the monitoring over the lanes (libmvec's vector sin/cos/log).
//
// Same equations as the scalar loop (simulation.hpp): the rigid model of rigid_model.hpp, the
// torque-form contact controller (eqs. 11, 19, 27 and the altitude PD), the X mixer with motor
// clipping, the divergence rules and the summary statistics. The disturbance differs in its
// stream only: per lane a xoshiro256++ engine seeded by splitmix64 from the run's seed, and a
// Box-Muller normal transform (four normals per plant step, one per axis).
// A partial batch is padded with copies of its first seed, so every run goes through the same
// code and a run's result depends only on its seed, never on the batch it ran in.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "wallpush/scenario.hpp"
#include "wallpush/study/records.hpp"

namespace wallpush::study {

/// Lanes run together (two AVX2 or one AVX-512 vector of doubles).
inline constexpr int kLanes = 8;

/// True when run_lockstep handles the scenario: rigid plant, `contact` controller, Euler or RK4,
/// and a CPU with the kernel's instruction set. Gains must be resolved (resolve_gains).
bool lockstep_supported(const Scenario& s);

/// Runs the scenario once per seed (the seed replaces s.seed); results in the order of `seeds`.
std::vector<RunEvents> run_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds);

}  // namespace wallpush::study
