// wallpush/study/lockstep_rigid.cpp: the lock-step rigid Monte Carlo kernel (see lockstep.hpp).
// Compiled on its own with -O3 -fno-math-errno for the instruction set WALLPUSH_KERNEL_ARCH
// (no -ffast-math: the divergence test needs NaN and infinity; no FMA contraction). Every
// equation is the core's, evaluated lane by lane in loops that GCC vectorises: the rigid model
// and its derivative (rigid_model.hpp), the integrators (integrator.hpp), the contact law
// (contact_law.hpp), the mixer (mixer.hpp), the divergence rule (divergence.hpp) and the noise
// stream (noise.hpp: xoshiro256++ per lane on GCC vectors, Box-Muller with fast_math.hpp's log,
// sin and cos). They are instantiated on the type Lane below, local to this file, so that no
// code compiled for the wide instruction set is shared with the other translation units. A
// lane computes the same bits as the scalar loop with the same seed (test
// Lockstep.EqualsTheScalarLoopBitForBitWithNoise).
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "wallpush/noise.hpp"
#include "wallpush/study/lockstep_kernel.hpp"

namespace wallpush::study::kernel {

namespace {

constexpr int W = kWidth;
inline double dmin(double a, double b) { return b < a ? b : a; }
inline double dmax(double a, double b) { return a < b ? b : a; }
inline double dabs(double a) { return a < 0 ? -a : a; }

/// A double of this file, whose sin and cos (found by the templates' unqualified calls) are
/// fast_math.hpp's: the templates instantiated on it stay local to this translation unit.
struct Lane {
  double v;
  Lane() = default;
  constexpr Lane(double x) : v(x) {}  // NOLINT: implicit, as the templates write T(2)
};
inline Lane operator+(Lane a, Lane b) { return a.v + b.v; }
inline Lane operator-(Lane a, Lane b) { return a.v - b.v; }
inline Lane operator*(Lane a, Lane b) { return a.v * b.v; }
inline Lane operator/(Lane a, Lane b) { return a.v / b.v; }
inline Lane operator-(Lane a) { return -a.v; }
inline bool operator<(Lane a, Lane b) { return a.v < b.v; }
inline bool operator!=(Lane a, Lane b) { return a.v != b.v; }
inline Lane sin(Lane a) { return fast_sin(a.v); }
inline Lane cos(Lane a) { return fast_cos(a.v); }

/// kWidth 64-bit lanes as one GCC vector (one zmm register with AVX-512, two ymm with AVX2):
/// the engines' shifts, rotations and xors are written once for all lanes (Xoshiro256 of
/// noise.hpp on this type), independent of the auto-vectoriser's cost model.
typedef std::uint64_t U64xW __attribute__((vector_size(8 * W)));
typedef double F64xW __attribute__((vector_size(8 * W)));

/// Per-lane xoshiro256++ engines (lane j's stream is the scalar stream of its seed).
struct LaneEngines {
  Xoshiro256<U64xW> e;
  void seed(int j, std::uint64_t seed) {
    const Xoshiro256<std::uint64_t> s = noise_engine(seed);
    e.s0[j] = s.s0, e.s1[j] = s.s1, e.s2[j] = s.s2, e.s3[j] = s.s3;
  }
  /// Uniform in (0, 1] per lane.
  void uniform(double* out) {
    const F64xW u = unit_uniform<F64xW>(e.next());
    __builtin_memcpy(out, &u, sizeof u);
  }
};

/// The states of W lanes, index (RigidIndex) major: entry i of lane j at [i * W + j]. The
/// integrator steps this whole array at once (its loops vectorise over the lanes).
using Lanes = std::array<double, kRigidStateSize * W>;

/// Lane j of a batch's states as the model templates read a state (x[i]).
struct LaneView {
  const double* x;
  int j;
  double operator[](int i) const { return x[i * W + j]; }
};

/// The state and held values of W lanes.
struct Batch {
  alignas(64) Lanes x;
  alignas(64) double T[W], tr[W], tp[W], ty[W];  // delivered command
  alignas(64) double max_yaw[W], max_roll[W], max_cp[W], last_outside[W];
  alignas(64) double w[4][W];  // disturbance of this step
};

}  // namespace

bool cpu_supported() {
#if defined(__x86_64__) && defined(WALLPUSH_KERNEL_AVX512)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
#elif defined(__x86_64__) && defined(WALLPUSH_KERNEL_AVX2)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return true;
#endif
}

// flatten: everything run_batch calls is inlined into it, so the loops over the lanes see the
// whole model and vectorise.
[[gnu::flatten]] void run_batch(const Params& P, const std::uint64_t* seeds, LaneResult* out) {
  const RigidCoefficients<Lane> cl{P.model.mass,         P.model.contact_distance,    P.model.gravity,
                                   P.model.inertia_roll, P.model.inertia_pitch,       P.model.inertia_contact_yaw,
                                   P.model.inertia_contact_pitch};
  const double h = P.h;
  const std::int64_t n_ctrl = P.n_ctrl, n_steps = P.n_steps, n_table = P.n_table;
  Batch b{};
  LaneEngines eng{};
  bool stable[W], finite[W];
  std::int64_t steps[W], updates[W]{}, sat_updates[W]{}, f_samples[W]{};
  double f_sum[W]{}, f_min[W], f_max[W], first_sat[W];
  Divergence reason[W];
  for (int j = 0; j < W; ++j) {
    eng.seed(j, seeds[j]);
    for (int k = 0; k < kRigidStateSize; ++k) b.x[k * W + j] = P.initial[k];
    b.T[j] = b.tr[j] = b.tp[j] = b.ty[j] = 0;
    b.max_yaw[j] = b.max_roll[j] = b.max_cp[j] = 0;
    b.last_outside[j] = P.t_change;
    stable[j] = finite[j] = true;
    reason[j] = Divergence::none;
    steps[j] = n_steps;
    f_min[j] = std::numeric_limits<double>::infinity();
    f_max[j] = -std::numeric_limits<double>::infinity();
    first_sat[j] = std::numeric_limits<double>::quiet_NaN();
    for (auto& w : b.w) w[j] = 0;
  }
  int n_active = W;
  alignas(64) double u[4][W], n[4][W];
  alignas(64) double act[W], f_now[W], clip[W];  // act: 1 while the lane runs
  for (int j = 0; j < W; ++j) act[j] = 1.0;
  // Wall normal force of the delivered command at the current state, all lanes (vectorised).
  const auto wall_normal = [&] {
    for (int j = 0; j < W; ++j) {
      const LaneView x{b.x.data(), j};
      const auto a = rigid_accelerations<Lane>(x[kRoll], x[kPitch], x[kContactPitch], b.T[j], b.tr[j], b.tp[j], b.ty[j], cl);
      Lane f[3];
      rigid_wall_force<Lane>(x[kContactYaw], x[kContactYawRate], a.contact_yaw, x[kContactPitch], x[kContactPitchRate],
                             a.contact_pitch, x[kRoll], x[kPitch], b.T[j], cl, f);
      f_now[j] = f[0].v;
    }
  };
  // The derivative of every lane under the held command and disturbance.
  const auto derivative = [&](const Lanes& xs) {
    Lanes d;
    for (int j = 0; j < W; ++j) {
      const Lane w[4] = {b.w[0][j], b.w[1][j], b.w[2][j], b.w[3][j]};
      rigid_derivative<Lane>(LaneView{xs.data(), j}, b.T[j], b.tr[j], b.tp[j], b.ty[j], w, cl,
                             [&d, j](int i, Lane v) { d[i * W + j] = v.v; });
    }
    return d;
  };
  const auto add_force = [&](int j) {
    f_sum[j] += f_now[j];
    ++f_samples[j];
    f_min[j] = dmin(f_min[j], f_now[j]);
    f_max[j] = dmax(f_max[j], f_now[j]);
  };
  std::int64_t k = 0;
  for (; k < n_steps && n_active > 0; ++k) {
    const double t = static_cast<double>(k) * h;
    if (k % n_ctrl == 0) {
      // The contact law and the mixer, all lanes.
      const std::int64_t u_i = k / n_ctrl < n_table ? k / n_ctrl : n_table - 1;
      const double theta_sp = P.theta_sp[u_i], yaw_sp = P.yaw_sp[u_i], alt_sp = P.altitude_sp[u_i];
      // On doubles (their selects if-convert; these templates are always inlined, so nothing
      // of them is emitted out of line here).
      for (int j = 0; j < W; ++j) {
        const LaneView x{b.x.data(), j};
        double p[3], v[3];
        rigid_com_state<double>(x, P.model.contact_distance, p, v);
        const Command c = contact_law<double>(P.law, x[kContactYaw], x[kContactYawRate], x[kRoll], x[kRollRate],
                                              x[kPitch], x[kPitchRate], p[2], v[2], theta_sp, yaw_sp, alt_sp);
        bool clipped = false;
        const Command d = mix_deliver(P.mixer, c, clipped);
        const bool on = act[j] != 0;
        b.T[j] = on ? d.thrust : b.T[j];
        b.tr[j] = on ? d.torque_roll : b.tr[j];
        b.tp[j] = on ? d.torque_pitch : b.tp[j];
        b.ty[j] = on ? d.torque_yaw : b.ty[j];
        clip[j] = on & clipped ? 1.0 : 0.0;
      }
      wall_normal();
      for (int j = 0; j < W; ++j) {
        if (act[j] == 0) continue;
        ++updates[j];
        if (clip[j] != 0) {
          ++sat_updates[j];
          if (std::isnan(first_sat[j])) first_sat[j] = t;
        }
        add_force(j);
      }
    }
    if (P.noise) {
      for (auto& ua : u) eng.uniform(ua);
      for (int j = 0; j < W; ++j) box_muller(u[0][j], u[1][j], n[0][j], n[1][j]);
      for (int j = 0; j < W; ++j) box_muller(u[2][j], u[3][j], n[2][j], n[3][j]);
      for (int a = 0; a < 4; ++a)
        for (int j = 0; j < W; ++j) b.w[a][j] = P.sigma[a] * n[a][j];
    }
    const Lanes xt = integrate_step(P.integrator, b.x, derivative, h);
    const double t1 = static_cast<double>(k + 1) * h;
    bool any_out = false;
    alignas(64) double out_flag[W];
    for (int i = 0; i < kRigidStateSize; ++i)
      for (int j = 0; j < W; ++j) b.x[i * W + j] = act[j] != 0 ? xt[i * W + j] : b.x[i * W + j];
    for (int j = 0; j < W; ++j) {
      const bool on = act[j] != 0;
      const LaneView x{b.x.data(), j};
      const double ay = dabs(x[kContactYaw]), ar = dabs(x[kRoll]), ac = dabs(x[kContactPitch]);
      b.max_yaw[j] = on & (ay > b.max_yaw[j]) ? ay : b.max_yaw[j];
      b.max_roll[j] = on & (ar > b.max_roll[j]) ? ar : b.max_roll[j];
      b.max_cp[j] = on & (ac > b.max_cp[j]) ? ac : b.max_cp[j];
      b.last_outside[j] =
          on & P.track_settling & (t1 >= P.t_change) & (dabs(x[kContactYaw] - P.yaw_after) > P.band)
              ? t1
              : b.last_outside[j];
      // NaN iff some entry is not finite (0 * inf = NaN); then the divergence rule, branch-free
      // here (the same comparisons as divergence_of, which names the reason below).
      double sum = 0;
      for (int i = 0; i < kRigidStateSize; ++i) sum += x[i] * 0.0;
      const bool bad = !(sum == 0) | (ay > P.divergence_angle) | (ac > P.divergence_angle) |
                       (ar > P.divergence_angle) | (dabs(x[kPitch]) > std::numbers::pi / 2);
      out_flag[j] = on & bad ? 1.0 : 0.0;
    }
    for (int j = 0; j < W; ++j) any_out |= out_flag[j] != 0;
    if (any_out) {
      for (int j = 0; j < W; ++j) {
        if (out_flag[j] == 0) continue;
        const LaneView x{b.x.data(), j};
        for (int i = 0; i < kRigidStateSize; ++i) finite[j] = finite[j] && std::isfinite(x[i]);
        if (finite[j])
          reason[j] = divergence_of(x[kContactYaw], x[kContactPitch], x[kRoll], x[kPitch], P.divergence_angle);
        act[j] = 0.0;
        stable[j] = false;
        steps[j] = k + 1;
        --n_active;
      }
    }
  }
  wall_normal();  // the final state's force, for the lanes that ran to the end
  for (int j = 0; j < W; ++j) {
    if (stable[j]) add_force(j);
    LaneResult& o = out[j];
    o.stable = stable[j];
    o.finite = finite[j];
    o.reason = reason[j];
    o.steps = steps[j];
    o.updates = updates[j];
    o.saturated_updates = sat_updates[j];
    o.force_samples = f_samples[j];
    o.max_yaw = b.max_yaw[j];
    o.max_roll = b.max_roll[j];
    o.max_contact_pitch = b.max_cp[j];
    o.last_outside = b.last_outside[j];
    o.force_sum = f_sum[j];
    o.force_min = f_min[j];
    o.force_max = f_max[j];
    o.first_saturation = first_sat[j];
  }
}

}  // namespace wallpush::study::kernel
