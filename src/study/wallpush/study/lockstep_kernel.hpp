// wallpush/study/lockstep_kernel.hpp: the interface between the lock-step kernel's own
// translation unit (lockstep_rigid.cpp, compiled for a wider instruction set) and the rest.
// Plain data only: no Eigen, no library types, so nothing compiled for the wide instruction
// set is shared with (or changes the layout seen by) the other translation units. The state's
// layout, the contact law's and the mixer's constants are the core's own plain structs.
#pragma once

#include <cstdint>

#include "wallpush/contact_law.hpp"
#include "wallpush/mixer.hpp"
#include "wallpush/divergence.hpp"
#include "wallpush/integrator.hpp"
#include "wallpush/rigid_model.hpp"

namespace wallpush::study::kernel {

inline constexpr int kWidth = 8;  ///< lanes per batch (= kLanes)

/// Everything one batch needs, resolved from the scenario (SI units).
struct Params {
  RigidCoefficients<double> model;  ///< the plant's rigid model (mass, r, g, inertias)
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
  double divergence_angle;
  bool track_settling;
  double t_change, yaw_after, band;
  double initial[kRigidStateSize];
};

/// One lane's results.
struct LaneResult {
  bool stable;
  bool finite;        ///< false: the state became non-finite (a failure, before any divergence)
  Divergence reason;  ///< why it diverged (divergence.hpp), none if it did not
  std::int64_t steps, updates, saturated_updates, force_samples;
  double max_yaw, max_roll, max_contact_pitch, last_outside;
  double force_sum, force_min, force_max, first_saturation;  ///< first_saturation NaN if none
};

/// Runs kWidth lanes (seeds[kWidth]) to the end or until every lane diverged.
void run_batch(const Params& p, const std::uint64_t* seeds, LaneResult* out);

/// True when this CPU has the kernel's instruction set.
bool cpu_supported();

}  // namespace wallpush::study::kernel
