// wallpush/study/lockstep.hpp: Monte Carlo repeats of one rigid-plant scenario run in lock-step,
// kLanes states at once in structure-of-arrays form, so the compiler vectorises the plant step,
// the disturbance and the monitoring over the lanes (libmvec's vector sin/cos/log).
//
// One source with the scalar loop (simulation.hpp): the kernel evaluates the core's own
// templates, the rigid model (rigid_model.hpp), the integrators (integrator.hpp), the torque-form
// contact law (contact_law.hpp), the X mixer with motor clipping (mixer.hpp), the divergence rule
// (divergence.hpp) and the noise stream (noise.hpp), so a lane gives the scalar loop's summary
// with the same seed, to the bit (tests Lockstep.EqualsTheScalarLoopBitForBitWithNoise and
// SweepCli.TheScalarLoopGivesTheLockstepFilesByteForByte): --no-lockstep changes no file.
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
