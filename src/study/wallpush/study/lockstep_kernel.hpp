// wallpush/study/lockstep_kernel.hpp: the interface between the lock-step kernel's own
// translation unit (lockstep_rigid.cpp, compiled for a wider instruction set) and the rest.
// Plain data only: no Eigen, no library types, so nothing compiled for the wide instruction
// set is shared with (or changes the layout seen by) the other translation units.
#pragma once

#include <cstdint>

namespace wallpush::study::kernel {

inline constexpr int kWidth = 8;  ///< lanes per batch (= kLanes)

/// The rigid state's layout (= wallpush::RigidIndex, checked in lockstep.cpp).
enum Index : int {
  kContactYaw = 0,
  kContactYawRate,
  kContactPitch,
  kContactPitchRate,
  kRoll,
  kRollRate,
  kPitch,
  kPitchRate,
  kRigidStateSize
};

/// Everything one batch needs, resolved from the scenario (SI units).
struct Params {
  double mass, contact_distance, gravity, inertia_roll, inertia_pitch, inertia_contact_yaw, inertia_contact_pitch;
  double h;                     ///< plant step, s
  std::int64_t n_ctrl, n_steps; ///< plant steps per controller update, steps per run
  const double* theta_sp;       ///< eq. 11 pitch setpoint at each controller update, rad
  const double* yaw_sp;         ///< contact-yaw setpoint at each update, rad
  const double* altitude_sp;    ///< altitude setpoint at each update, m
  std::int64_t n_table;         ///< entries of the three tables; later updates hold the last one
  double model_mg;              ///< controller's m g, N
  double K[2][4], N[2][2];      ///< eq. 19 gains
  double pitch_kp, pitch_kd, altitude_kp, altitude_kd;
  bool saturation;
  double mix_a, mix_c, f_max;   ///< mixer: arm / sqrt 2 (m), yaw moment coefficient (m), N per motor
  bool noise;
  double sigma[4];              ///< per-sample sigma: contact yaw, contact pitch, roll, pitch
  bool rk4;
  double divergence_angle;
  bool track_settling;
  double t_change, yaw_after, band;
  double initial[8];
};

/// One lane's results.
struct LaneResult {
  bool stable;
  int reason;  ///< 0 non-finite state, 1 contact_yaw, 2 contact_pitch, 3 roll, 4 pitch
  std::int64_t steps, updates, saturated_updates, force_samples;
  double max_yaw, max_roll, max_contact_pitch, last_outside;
  double force_sum, force_min, force_max, first_saturation;  ///< first_saturation NaN if none
};

/// Runs kWidth lanes (seeds[kWidth]) to the end or until every lane diverged.
void run_batch(const Params& p, const std::uint64_t* seeds, LaneResult* out);

/// The kernel's own sin and cos (rad) of n values, as run_batch evaluates them (for tests).
void sincos(const double* x, double* s, double* c, int n);

/// True when this CPU has the kernel's instruction set.
bool cpu_supported();

}  // namespace wallpush::study::kernel
