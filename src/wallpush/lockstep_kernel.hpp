// wallpush/lockstep_kernel.hpp: the plain-data interface between a plant's lock-step kernel
// (its own translation unit, compiled for a wider instruction set: lockstep_batch.hpp) and the
// rest. No Eigen, no library types: nothing compiled for the wide instruction set is shared
// with (or changes the layout seen by) the other translation units. The contact law's and the
// mixer's constants are the core's own plain structs.
#pragma once

#include <atomic>
#include <cstdint>

#include "wallpush/contact_law.hpp"
#include "wallpush/divergence.hpp"
#include "wallpush/integrator.hpp"
#include "wallpush/mixer.hpp"
#include "wallpush/rigid_model.hpp"
#include "wallpush/run_statistics.hpp"
#include "wallpush/types.hpp"

namespace wallpush::kernel {

inline constexpr int kWidth = 8;            ///< lanes per batch (two AVX2 or one AVX-512 vector of doubles)
inline constexpr int kMaxStateSize = 16;    ///< the largest plant state a kernel takes

/// Everything one batch needs apart from the plant's own model, resolved from the scenario (SI).
struct BatchParams {
  double h;                     ///< plant step, s
  std::int64_t n_ctrl, n_steps; ///< plant steps per controller update, steps per run
  const double* theta_sp;       ///< eq. 11 pitch setpoint at each controller update, rad
  const double* yaw_sp;         ///< contact-yaw setpoint at each update, rad
  const double* altitude_sp;    ///< altitude setpoint at each update, m
  std::int64_t n_table;         ///< entries of the three tables; later updates hold the last one
  ContactLaw law;               ///< the torque-form contact law (contact_law.hpp)
  MixerCoefficients mixer;      ///< the X mixer with the motor range (mixer.hpp)
  bool noise;
  double sigma[4];              ///< per-sample sigma: contact yaw, contact pitch, roll, pitch
  Integrator integrator;
  double divergence_angle;      ///< rad (divergence.hpp)
  SettlingBand settling;        ///< the settling band (run_statistics.hpp, R2)
  double initial[kMaxStateSize];  ///< the plant's initial state (its own index order)
  /// Polled every 1024 steps: set, the batch stops where it is (its lanes' results are then
  /// partial, for the caller to discard). Null: never (interrupt.hpp's request, by batch_params).
  const std::atomic<bool>* stop;
};

/// One lane's results.
struct LaneResult {
  bool stable;
  bool finite;        ///< false: the state became non-finite (a failure, before any divergence)
  Divergence reason;  ///< why it diverged (divergence.hpp), none if it did not
  std::int64_t steps;
  RunTally tally;     ///< the lane's statistics (run_statistics.hpp)
};

/// The rigid plant's kernel (lockstep_rigid.cpp): kWidth lanes, seeds[kWidth], to the end or
/// until every lane diverged.
void rigid_batch(const BatchParams& p, const RigidCoefficients<double>& model, const std::uint64_t* seeds,
                 LaneResult* out);

/// True when this CPU has the kernels' instruction set (they are all compiled for one).
bool cpu_supported();

}  // namespace wallpush::kernel
