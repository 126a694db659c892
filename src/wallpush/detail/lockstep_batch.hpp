// wallpush/detail/lockstep_batch.hpp: the lock-step loop, kWidth runs of one scenario at once in
// structure-of-arrays form, written once for every plant. Include it only from a plant's kernel
// file (lockstep_rigid.cpp, multibody_lockstep.cpp), compiled on its own with -O3
// -fno-math-errno for the instruction set WALLPUSH_KERNEL_ARCH (wallpush_kernel_source in
// cmake/wallpushKernel.cmake; no -ffast-math: the divergence test needs NaN and infinity; no
// FMA contraction). Everything here lives in an unnamed namespace, so no code compiled for the
// wide instruction set is shared with the other translation units.
//
// Per step k, for every lane still running (the scalar loop's order, simulation.hpp):
//   every n_ctrl steps: y = model.measure(x), u = mix_deliver(contact_law(y, setpoints)),
//                       the wall normal force of u at x (statistics);
//   w = the lane's noise sample (noise.hpp: xoshiro256++ on GCC vectors, Box-Muller with
//       fast_math.hpp's log, sin and cos);  x <- integrate_step(model.derivative)  (integrator.hpp);
//   model.angles(x) -> the maxima, the settling band and the divergence rule (divergence.hpp).
// A model supplies kStateSize and, on Lane (each loop over the lanes vectorises), derivative,
// angles, measure (the contact law's inputs, kLawInputs) and wall_normal, each evaluating the
// same templates as the plant's own step, angles, measure and wall_force; optionally
// derivative_at_state (with kReusesAngles), the derivative at the batch's current state reusing
// what angles() last computed of it (the loop calls angles() on every state the batch takes,
// the initial one included). A lane computes the same
// bits as the scalar loop with the same seed (tests Lockstep.*EqualsTheScalarLoopBitForBit*).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "wallpush/fast_math.hpp"
#include "wallpush/lockstep_kernel.hpp"
#include "wallpush/noise.hpp"

namespace wallpush::kernel {
namespace {

constexpr int W = kWidth;
inline double dmin(double a, double b) { return b < a ? b : a; }
inline double dmax(double a, double b) { return a < b ? b : a; }
inline double dabs(double a) { return a < 0 ? -a : a; }

/// A double of the kernel file, whose sin, cos, sqrt and atan2 (found by the templates'
/// unqualified calls) are fast_math.hpp's: the templates instantiated on it stay local to it.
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
inline Lane sqrt(Lane a) { return std::sqrt(a.v); }
inline Lane atan2(Lane y, Lane x) { return fast_atan2(y.v, x.v); }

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

/// Lane j of a batch's states as the model templates read a state (x[i]); entry i of lane j
/// is at [i * W + j].
struct LaneView {
  const double* x;
  int j;
  double operator[](int i) const { return x[i * W + j]; }
};

/// What a model's measure gives the contact law, in this order: Psi, Psi', phi, phi', theta,
/// theta' (rad, rad/s), the centre of mass height z and its rate (m, m/s): the plant's
/// Measurement fields contact_yaw, contact_yaw_rate, roll, roll_rate, pitch, pitch_rate, z, vz.
constexpr int kLawInputs = 8;

/// The held command of every lane, delivered by the mixer (N, N m).
struct LaneCommands {
  alignas(64) double T[W], tr[W], tp[W], ty[W];
};

/// kWidth lanes of one scenario on `model`: their states, held commands, noise engines and
/// statistics, and the phases of a step on all of them (run_batch composes them).
template <class Model>
struct Batch {
  static constexpr int N = Model::kStateSize;
  static_assert(N <= kMaxStateSize);
  using Lanes = std::array<double, N * W>;
  static constexpr bool kReuses = requires { Model::kReusesAngles; };  // it has derivative_at_state

  const BatchParams& P;
  const Model& model;
  alignas(64) Lanes x;
  LaneCommands u{};
  alignas(64) double max_yaw[W], max_roll[W], max_cp[W], last_outside[W];
  alignas(64) double w[4][W];  // disturbance of this step
  LaneEngines eng{};
  bool stable[W], finite[W];
  std::int64_t steps[W];
  RunTally tally[W];  // the force and saturation statistics (run_statistics.hpp, R3-R4)
  Divergence reason[W];
  int n_active = W;
  alignas(64) double un[4][W], nn[4][W];
  alignas(64) double act[W], f_now[W], clip[W];  // act: 1 while the lane runs
  alignas(64) double ym[kLawInputs][W];          // the contact law's inputs of every lane
  alignas(64) double ang[4][W], out_flag[W];     // angles of the new states; 1: the lane stops

  /// Every lane at P.initial with its seed's engine.
  Batch(const BatchParams& params, const Model& m, const std::uint64_t* seeds) : P(params), model(m) {
    for (int j = 0; j < W; ++j) {
      eng.seed(j, seeds[j]);
      for (int k = 0; k < N; ++k) x[k * W + j] = P.initial[k];
      max_yaw[j] = max_roll[j] = max_cp[j] = 0;
      last_outside[j] = P.settling.t_change;
      stable[j] = finite[j] = true;
      reason[j] = Divergence::none;
      steps[j] = P.n_steps;
      for (auto& wa : w) wa[j] = 0;
      act[j] = 1.0;
    }
    if constexpr (kReuses) {
      for (int j = 0; j < W; ++j) {  // what derivative_at_state reuses, at the initial states
        Lane a[4];
        model.angles(LaneView{x.data(), j}, a);
      }
    }
  }

  /// The wall normal force of every lane's state under its held command, N, into f_now.
  void wall_normal() {
    for (int j = 0; j < W; ++j)
      f_now[j] = model.wall_normal(LaneView{x.data(), j}, Lane(u.T[j]), Lane(u.tr[j]), Lane(u.tp[j]), Lane(u.ty[j])).v;
  }

  /// The derivative of every lane under the held command and disturbance. At the batch's own
  /// states (the first stage of each step) a model may reuse what its angles() computed there
  /// (derivative_at_state: the same bits, computed once).
  Lanes derivative(const Lanes& xs) const {
    Lanes d;
    if constexpr (kReuses) {
      if (&xs == &x) {
        for (int j = 0; j < W; ++j) {
          const Lane wl[4] = {w[0][j], w[1][j], w[2][j], w[3][j]};
          model.derivative_at_state(LaneView{xs.data(), j}, Lane(u.T[j]), Lane(u.tr[j]), Lane(u.tp[j]), Lane(u.ty[j]),
                                    wl, [&d, j](int i, Lane v) { d[i * W + j] = v.v; });
        }
        return d;
      }
    }
    for (int j = 0; j < W; ++j) {
      const Lane wl[4] = {w[0][j], w[1][j], w[2][j], w[3][j]};
      model.derivative(LaneView{xs.data(), j}, Lane(u.T[j]), Lane(u.tr[j]), Lane(u.tp[j]), Lane(u.ty[j]), wl,
                       [&d, j](int i, Lane v) { d[i * W + j] = v.v; });
    }
    return d;
  }

  /// A controller update at step k (time t, s): the contact law and the mixer on every running
  /// lane (on doubles: their selects if-convert), then the statistics of the new commands.
  void control(std::int64_t k, double t) {
    const std::int64_t u_i = k / P.n_ctrl < P.n_table ? k / P.n_ctrl : P.n_table - 1;
    const double theta_sp = P.theta_sp[u_i], yaw_sp = P.yaw_sp[u_i], alt_sp = P.altitude_sp[u_i];
    for (int j = 0; j < W; ++j) {  // the measurement, on Lane (vectorised)
      Lane y[kLawInputs];
      model.measure(LaneView{x.data(), j}, y);
      for (int i = 0; i < kLawInputs; ++i) ym[i][j] = y[i].v;
    }
    for (int j = 0; j < W; ++j) {
      const Command c = contact_law<double>(P.law, ym[0][j], ym[1][j], ym[2][j], ym[3][j], ym[4][j], ym[5][j], ym[6][j],
                                            ym[7][j], theta_sp, yaw_sp, alt_sp);
      bool clipped = false;
      const Command d = mix_deliver(P.mixer, c, clipped);
      const bool on = act[j] != 0;
      u.T[j] = on ? d.thrust : u.T[j];
      u.tr[j] = on ? d.torque_roll : u.tr[j];
      u.tp[j] = on ? d.torque_pitch : u.tp[j];
      u.ty[j] = on ? d.torque_yaw : u.ty[j];
      clip[j] = on & clipped ? 1.0 : 0.0;
    }
    wall_normal();
    for (int j = 0; j < W; ++j) {
      if (act[j] == 0) continue;
      tally[j].add_update(t, clip[j] != 0);
      tally[j].add_force(f_now[j]);
    }
  }

  /// This step's disturbance of every lane, N m: sigma times two Box-Muller pairs.
  void draw_noise() {
    for (auto& ua : un) eng.uniform(ua);
    for (int j = 0; j < W; ++j) box_muller(un[0][j], un[1][j], nn[0][j], nn[1][j]);
    for (int j = 0; j < W; ++j) box_muller(un[2][j], un[3][j], nn[2][j], nn[3][j]);
    for (int a = 0; a < 4; ++a)
      for (int j = 0; j < W; ++j) w[a][j] = P.sigma[a] * nn[a][j];
  }

  /// One integrator step of every running lane (the stopped ones keep their state).
  void step() {
    const Lanes xt = integrate_step(P.integrator, x, [this](const Lanes& xs) { return derivative(xs); }, P.h);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < W; ++j) x[i * W + j] = act[j] != 0 ? xt[i * W + j] : x[i * W + j];
  }

  /// The angles of the new states (time t1, s): the maxima, the settling band and, branch-free,
  /// the divergence rule; returns whether some running lane stops (out_flag).
  bool monitor(double t1) {
    for (int j = 0; j < W; ++j) {
      Lane a[4];
      model.angles(LaneView{x.data(), j}, a);
      for (int i = 0; i < 4; ++i) ang[i][j] = a[i].v;
    }
    for (int j = 0; j < W; ++j) {
      const bool on = act[j] != 0;
      const double ay = dabs(ang[0][j]), ac = dabs(ang[1][j]), ar = dabs(ang[2][j]);
      max_yaw[j] = on & (ay > max_yaw[j]) ? ay : max_yaw[j];
      max_roll[j] = on & (ar > max_roll[j]) ? ar : max_roll[j];
      max_cp[j] = on & (ac > max_cp[j]) ? ac : max_cp[j];
      last_outside[j] = on & P.settling.outside(t1, ang[0][j]) ? t1 : last_outside[j];
      // NaN iff some entry is not finite (0 * inf = NaN); then the divergence rule's tests,
      // branch-free (divergence_of names the reason in stop_lanes).
      double sum = 0;
      for (int i = 0; i < N; ++i) sum += x[i * W + j] * 0.0;
      const bool bad =
          !(sum == 0) | DivergenceTests::of(ang[0][j], ang[1][j], ang[2][j], ang[3][j], P.divergence_angle).any();
      out_flag[j] = on & bad ? 1.0 : 0.0;
    }
    bool any_out = false;
    for (int j = 0; j < W; ++j) any_out |= out_flag[j] != 0;
    return any_out;
  }

  /// Stops the lanes monitor flagged after step k: why (a non-finite state or divergence_of's
  /// reason) and after how many steps.
  void stop_lanes(std::int64_t k) {
    for (int j = 0; j < W; ++j) {
      if (out_flag[j] == 0) continue;
      for (int i = 0; i < N; ++i) finite[j] = finite[j] && std::isfinite(x[i * W + j]);
      if (finite[j]) reason[j] = divergence_of(ang[0][j], ang[1][j], ang[2][j], ang[3][j], P.divergence_angle);
      act[j] = 0.0;
      stable[j] = false;
      steps[j] = k + 1;
      --n_active;
    }
  }

  /// Every lane's result; the final state's force joins the statistics of the lanes that ran
  /// to the end.
  void write(LaneResult* out) {
    wall_normal();
    for (int j = 0; j < W; ++j) {
      if (stable[j]) tally[j].add_force(f_now[j]);
      LaneResult& o = out[j];
      o.stable = stable[j];
      o.finite = finite[j];
      o.reason = reason[j];
      o.steps = steps[j];
      o.tally = tally[j];
      o.tally.max_yaw = max_yaw[j];  // (R1), (R2)
      o.tally.max_roll = max_roll[j];
      o.tally.max_contact_pitch = max_cp[j];
      o.tally.last_outside = last_outside[j];
    }
  }
};

/// Runs kWidth lanes (seeds[kWidth]) of `model` to the end or until every lane diverged.
template <class Model>
[[gnu::flatten]] void run_batch(const BatchParams& P, const Model& model, const std::uint64_t* seeds, LaneResult* out) {
  Batch<Model> b(P, model, seeds);
  const double h = P.h;
  for (std::int64_t k = 0; k < P.n_steps && b.n_active > 0; ++k) {
    if ((k & 1023) == 0 && P.stop != nullptr && P.stop->load(std::memory_order_relaxed)) break;  // interrupted
    if (k % P.n_ctrl == 0) b.control(k, static_cast<double>(k) * h);
    if (P.noise) b.draw_noise();
    b.step();
    if (b.monitor(static_cast<double>(k + 1) * h)) b.stop_lanes(k);
  }
  b.write(out);
}

}  // namespace
}  // namespace wallpush::kernel
