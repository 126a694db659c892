// wallpush/study/lockstep_rigid.cpp: the lock-step rigid Monte Carlo kernel (see lockstep.hpp).
// Compiled on its own with -O3 and -fno-math-errno for the instruction set WALLPUSH_KERNEL_ARCH
// (no -ffast-math: the divergence test needs NaN and infinity). The loops over the lanes are
// written so that GCC vectorises them: log comes from glibc's libmvec through the SIMD
// declaration below (declared under another name, same symbol); sin and cos are the branch-free
// lane_sincos below (a Cody-Waite reduction to [-pi/4, pi/4] and the Taylor series, within
// 2 ulp), about three times cheaper than libmvec's pair, and inlined so that the sin and cos of
// one angle share their reduction. The rigid model's templates (rigid_model.hpp) are evaluated
// on the scalar type Lane, whose sin and cos are these; results agree with the scalar plant's
// std::sin / std::cos run to within 1e-9 (test Lockstep.EqualsTheScalarLoopWithoutDisturbance).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "wallpush/rigid_model.hpp"
#include "wallpush/study/lockstep_kernel.hpp"

extern "C" {
__attribute__((simd("notinbranch"), const, nothrow)) double wallpush_simd_log(double) __asm__("log");
}

namespace wallpush::study::kernel {

namespace {

constexpr int W = kWidth;
inline double dmin(double a, double b) { return b < a ? b : a; }
inline double dmax(double a, double b) { return a < b ? b : a; }
inline double dabs(double a) { return a < 0 ? -a : a; }

/// sin and cos of x (rad), branch-free so that loops over lanes vectorise: x = k pi/2 + r with
/// |r| <= pi/4 (k by the round-to-nearest shift, which vectorises where nearbyint does not; pi/2 in two
/// parts, accurate for |x| < 1e6), the Taylor series of sin r to
/// r^15 and cos r to r^16 (truncation below 5e-17), then the quadrant k mod 4 swaps and signs
/// them. NaN or infinite x gives NaN.
inline void lane_sincos(double x, double& s, double& c) {
  constexpr double two_over_pi = 0.63661977236758134308;
  constexpr double pio2_hi = 1.5707963267948966192, pio2_lo = 6.123233995736766036e-17;
  constexpr double round_shift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double k = (x * two_over_pi + round_shift) - round_shift;
  const double r = (x - k * pio2_hi) - k * pio2_lo;
  const double z = r * r;
  // Horner in z with the coefficients (-1)^n / (2n+1)! and (-1)^n / (2n)!.
  constexpr auto fact = [](int n) { double f = 1; for (int i = 2; i <= n; ++i) f *= i; return f; };
  constexpr double s3 = -1 / fact(3), s5 = 1 / fact(5), s7 = -1 / fact(7), s9 = 1 / fact(9), s11 = -1 / fact(11),
                   s13 = 1 / fact(13), s15 = -1 / fact(15);
  constexpr double c2 = -1 / fact(2), c4 = 1 / fact(4), c6 = -1 / fact(6), c8 = 1 / fact(8), c10 = -1 / fact(10),
                   c12 = 1 / fact(12), c14 = -1 / fact(14), c16 = 1 / fact(16);
  const double sr = r + r * z * (s3 + z * (s5 + z * (s7 + z * (s9 + z * (s11 + z * (s13 + z * s15))))));
  const double cr = 1.0 + z * (c2 + z * (c4 + z * (c6 + z * (c8 + z * (c10 + z * (c12 + z * (c14 + z * c16)))))));
  const double q = k - 4.0 * std::floor(k * 0.25);  // k mod 4, in {0, 1, 2, 3}
  // Single comparisons only (GCC does not vectorise this loop body with | of bools).
  const double odd = q >= 2.0 ? q - 2.0 : q;                  // 1 in quadrants 1 and 3
  const double s0 = odd == 1.0 ? cr : sr, c0 = odd == 1.0 ? sr : cr;
  s = q >= 2.0 ? -s0 : s0;                                    // quadrants 2, 3
  c = (q - 0.5) * (q - 2.5) < 0.0 ? -c0 : c0;                 // quadrants 1, 2
}
inline double lane_sin(double x) {
  double s, c;
  lane_sincos(x, s, c);
  return s;
}
inline double lane_cos(double x) {
  double s, c;
  lane_sincos(x, s, c);
  return c;
}

/// A double whose sin and cos (found by the templates' unqualified calls) are lane_sincos's.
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
inline Lane sin(Lane a) { return lane_sin(a.v); }
inline Lane cos(Lane a) { return lane_cos(a.v); }


inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// kWidth 64-bit lanes as one GCC vector (one zmm register with AVX-512, two ymm with AVX2):
/// the engines' shifts, rotations and xors are written once for all lanes, so the generator
/// does not depend on the auto-vectoriser's cost model (which keeps the per-lane loop scalar).
typedef std::uint64_t U64xW __attribute__((vector_size(8 * W)));
typedef double F64xW __attribute__((vector_size(8 * W)));

inline U64xW rotl(U64xW x, int k) { return (x << k) | (x >> (64 - k)); }

/// Per-lane xoshiro256++ engines (lane j's stream depends only on its seed).
struct LaneEngines {
  U64xW s0, s1, s2, s3;
  void seed(int j, std::uint64_t seed) {
    std::uint64_t z = seed;
    s0[j] = mix64(z++);
    s1[j] = mix64(z++);
    s2[j] = mix64(z++);
    s3[j] = mix64(z++);
  }
  /// Uniform in (0, 1] per lane (52 random bits).
  void uniform(double* out) {
    const U64xW r = rotl(s0 + s3, 23) + s0;
    const U64xW t = s1 << 17;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = rotl(s3, 45);
    const U64xW one = (r >> 12) | 0x3FF0000000000000ULL;
    const F64xW u = 2.0 - std::bit_cast<F64xW>(one);
    __builtin_memcpy(out, &u, sizeof u);
  }
};

/// Box-Muller: two uniforms in (0, 1] -> two standard normals, per lane.
inline void box_muller(const double* u1, const double* u2, double* n1, double* n2) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
#pragma GCC unroll 1  // a loop, not 8 scalar calls: the vectoriser then calls libmvec's log
  for (int j = 0; j < W; ++j) {
    const double r = std::sqrt(-2.0 * wallpush_simd_log(u1[j]));
    double sn, cs;
    lane_sincos(two_pi * u2[j], sn, cs);
    n1[j] = r * cs;
    n2[j] = r * sn;
  }
}

/// The state of W lanes: index (RigidIndex) major.
struct Batch {
  alignas(64) double x[kRigidStateSize][W];
  alignas(64) double T[W], tr[W], tp[W], ty[W];  // delivered command
  alignas(64) double max_yaw[W], max_roll[W], max_cp[W], last_outside[W];
  alignas(64) double w[4][W];  // disturbance of this step
};

/// d/dt of the state for lanes j (with the held command and disturbance), written to k.
[[gnu::always_inline]] inline void derivative(const RigidCoefficients<Lane>& cl, const Batch& b, const double (*x)[W], double (*k)[W]) {
  for (int j = 0; j < W; ++j) {
    const auto a = rigid_accelerations<Lane>(x[kRoll][j], x[kPitch][j], x[kContactPitch][j], b.T[j], b.tr[j],
                                             b.tp[j], b.ty[j], cl);
    k[kContactYaw][j] = x[kContactYawRate][j];
    k[kContactYawRate][j] = a.contact_yaw.v + b.w[0][j];
    k[kContactPitch][j] = x[kContactPitchRate][j];
    k[kContactPitchRate][j] = a.contact_pitch.v + b.w[1][j];
    k[kRoll][j] = x[kRollRate][j];
    k[kRollRate][j] = a.roll.v + b.w[2][j];
    k[kPitch][j] = x[kPitchRate][j];
    k[kPitchRate][j] = a.pitch.v + b.w[3][j];
  }
}

}  // namespace

void sincos(const double* x, double* s, double* c, int n) {
  for (int i = 0; i < n; ++i) lane_sincos(x[i], s[i], c[i]);
}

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
// whole rigid model and vectorise.
[[gnu::flatten]] void run_batch(const Params& P, const std::uint64_t* seeds, LaneResult* out) {
  const RigidCoefficients<Lane> cl{P.mass, P.contact_distance, P.gravity, P.inertia_roll, P.inertia_pitch,
                                   P.inertia_contact_yaw, P.inertia_contact_pitch};
  const double h = P.h, r = P.contact_distance;
  const std::int64_t n_ctrl = P.n_ctrl, n_steps = P.n_steps, n_table = P.n_table;
  {
    Batch b{};
    LaneEngines eng{};
    bool stable[W];
    std::int64_t steps[W], updates[W]{}, sat_updates[W]{}, f_samples[W]{};
    double f_sum[W]{}, f_min[W], f_max[W], first_sat[W];
    int reason[W]{};
    for (int j = 0; j < W; ++j) {
      eng.seed(j, seeds[j]);
      for (int k = 0; k < kRigidStateSize; ++k) b.x[k][j] = P.initial[k];
      b.T[j] = b.tr[j] = b.tp[j] = b.ty[j] = 0;
      b.max_yaw[j] = b.max_roll[j] = b.max_cp[j] = 0;
      b.last_outside[j] = P.t_change;
      stable[j] = true;
      steps[j] = n_steps;
      f_min[j] = std::numeric_limits<double>::infinity();
      f_max[j] = -std::numeric_limits<double>::infinity();
      first_sat[j] = std::numeric_limits<double>::quiet_NaN();
      for (auto& w : b.w) w[j] = 0;
    }
    int n_active = W;
    alignas(64) double u1[W], u2[W], u3[W], u4[W], n1[W], n2[W], n3[W], n4[W];
    alignas(64) double k1[kRigidStateSize][W], k2[kRigidStateSize][W], k3[kRigidStateSize][W], k4[kRigidStateSize][W],
        xt[kRigidStateSize][W];
    alignas(64) double act[W], f_now[W], clip[W];  // act: 1 while the lane runs
    for (int j = 0; j < W; ++j) act[j] = 1.0;
    // Wall normal force of the delivered command at the current state, all lanes (vectorised).
    const auto wall_normal = [&] {
      for (int j = 0; j < W; ++j) {
        const auto a = rigid_accelerations<Lane>(b.x[kRoll][j], b.x[kPitch][j], b.x[kContactPitch][j], b.T[j], b.tr[j],
                                                 b.tp[j], b.ty[j], cl);
        Lane f[3];
        rigid_wall_force<Lane>(b.x[kContactYaw][j], b.x[kContactYawRate][j], a.contact_yaw, b.x[kContactPitch][j],
                               b.x[kContactPitchRate][j], a.contact_pitch, b.x[kRoll][j], b.x[kPitch][j], b.T[j], cl, f);
        f_now[j] = f[0].v;
      }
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
        // Contact controller (contact_controller.cpp) and mixer (mixer.cpp), all lanes.
        const std::int64_t u_i = k / n_ctrl < n_table ? k / n_ctrl : n_table - 1;
        const double theta_sp = P.theta_sp[u_i], yaw_sp = P.yaw_sp[u_i], alt_sp = P.altitude_sp[u_i];
        const double n0 = P.N[0][0] * yaw_sp + P.N[0][1] * yaw_sp;
        const double n1v = P.N[1][0] * yaw_sp + P.N[1][1] * yaw_sp;
        const double lim = P.saturation ? P.f_max : std::numeric_limits<double>::infinity();
        const double lo = P.saturation ? 0.0 : -std::numeric_limits<double>::infinity();
        const auto& G = P;
        for (int j = 0; j < W; ++j) {
          const double psi = b.x[kContactYaw][j], dpsi = b.x[kContactYawRate][j], phi = b.x[kRoll][j],
                       dphi = b.x[kRollRate][j], th = b.x[kPitch][j], dth = b.x[kPitchRate][j];
          const double z = r * lane_sin(b.x[kContactPitch][j]);
          const double vz = r * lane_cos(b.x[kContactPitch][j]) * b.x[kContactPitchRate][j];
          const double tilt = dmax(lane_cos(th) * lane_cos(phi), 0.1);
          const double T = (P.model_mg + G.altitude_kp * (alt_sp - z) - G.altitude_kd * vz) / tilt;
          const double tr = n0 - (G.K[0][0] * psi + G.K[0][1] * dpsi + G.K[0][2] * phi + G.K[0][3] * dphi);
          const double ty = n1v - (G.K[1][0] * psi + G.K[1][1] * dpsi + G.K[1][2] * phi + G.K[1][3] * dphi);
          const double tp = G.pitch_kp * (theta_sp - th) - G.pitch_kd * dth;
          const double tt = T / 4.0, rr = tr / (4.0 * P.mix_a), pp = tp / (4.0 * P.mix_a), yy = ty / (4.0 * P.mix_c);
          const double m0 = tt - rr - pp + yy, m1 = tt + rr + pp + yy, m2 = tt + rr - pp - yy, m3 = tt - rr + pp - yy;
          const double c0 = dmin(dmax(m0, lo), lim), c1 = dmin(dmax(m1, lo), lim), c2 = dmin(dmax(m2, lo), lim),
                       c3 = dmin(dmax(m3, lo), lim);
          const bool clipped = (c0 != m0) | (c1 != m1) | (c2 != m2) | (c3 != m3);
          const bool on = act[j] != 0;
          // Delivered: the motors' clipped thrusts, or the command itself when nothing clipped.
          b.T[j] = !on ? b.T[j] : clipped ? c0 + c1 + c2 + c3 : T;
          b.tr[j] = !on ? b.tr[j] : clipped ? P.mix_a * (-c0 + c1 + c2 - c3) : tr;
          b.tp[j] = !on ? b.tp[j] : clipped ? P.mix_a * (-c0 + c1 - c2 + c3) : tp;
          b.ty[j] = !on ? b.ty[j] : clipped ? P.mix_c * (c0 + c1 - c2 - c3) : ty;
          clip[j] = on && clipped ? 1.0 : 0.0;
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
        eng.uniform(u1), eng.uniform(u2), eng.uniform(u3), eng.uniform(u4);
        box_muller(u1, u2, n1, n2);
        box_muller(u3, u4, n3, n4);
        for (int j = 0; j < W; ++j) {
          b.w[0][j] = P.sigma[0] * n1[j];
          b.w[1][j] = P.sigma[1] * n2[j];
          b.w[2][j] = P.sigma[2] * n3[j];
          b.w[3][j] = P.sigma[3] * n4[j];
        }
      }
      if (!P.rk4) {
        derivative(cl, b, b.x, k1);
        for (int i = 0; i < kRigidStateSize; ++i)
          for (int j = 0; j < W; ++j) xt[i][j] = b.x[i][j] + h * k1[i][j];
      } else {
        derivative(cl, b, b.x, k1);
        for (int i = 0; i < kRigidStateSize; ++i)
          for (int j = 0; j < W; ++j) xt[i][j] = b.x[i][j] + 0.5 * h * k1[i][j];
        derivative(cl, b, xt, k2);
        for (int i = 0; i < kRigidStateSize; ++i)
          for (int j = 0; j < W; ++j) xt[i][j] = b.x[i][j] + 0.5 * h * k2[i][j];
        derivative(cl, b, xt, k3);
        for (int i = 0; i < kRigidStateSize; ++i)
          for (int j = 0; j < W; ++j) xt[i][j] = b.x[i][j] + h * k3[i][j];
        derivative(cl, b, xt, k4);
        for (int i = 0; i < kRigidStateSize; ++i)
          for (int j = 0; j < W; ++j)
            xt[i][j] = b.x[i][j] + (h / 6.0) * (k1[i][j] + 2.0 * k2[i][j] + 2.0 * k3[i][j] + k4[i][j]);
      }
      const double t1 = static_cast<double>(k + 1) * h;
      bool any_out = false;
      alignas(64) double out_flag[W];
      for (int i = 0; i < kRigidStateSize; ++i)
        for (int j = 0; j < W; ++j) b.x[i][j] = act[j] != 0 ? xt[i][j] : b.x[i][j];
      for (int j = 0; j < W; ++j) {
        const bool on = act[j] != 0;
        const double ay = dabs(b.x[kContactYaw][j]), ar = dabs(b.x[kRoll][j]),
                     ac = dabs(b.x[kContactPitch][j]);
        b.max_yaw[j] = on & (ay > b.max_yaw[j]) ? ay : b.max_yaw[j];
        b.max_roll[j] = on & (ar > b.max_roll[j]) ? ar : b.max_roll[j];
        b.max_cp[j] = on & (ac > b.max_cp[j]) ? ac : b.max_cp[j];
        b.last_outside[j] = on & P.track_settling & (t1 >= P.t_change) &
                                    (dabs(b.x[kContactYaw][j] - P.yaw_after) > P.band)
                                ? t1
                                : b.last_outside[j];
        // NaN iff some entry is not finite (0 * inf = NaN).
        const double sum = b.x[0][j] * 0.0 + b.x[1][j] * 0.0 + b.x[2][j] * 0.0 + b.x[3][j] * 0.0 + b.x[4][j] * 0.0 +
                           b.x[5][j] * 0.0 + b.x[6][j] * 0.0 + b.x[7][j] * 0.0;
        const bool bad = !(sum == 0) | (ay > P.divergence_angle) | (ac > P.divergence_angle) | (ar > P.divergence_angle) |
                         (dabs(b.x[kPitch][j]) > std::numbers::pi / 2);
        out_flag[j] = on & bad ? 1.0 : 0.0;
      }
      for (int j = 0; j < W; ++j) any_out |= out_flag[j] != 0;
      if (any_out) {
        for (int j = 0; j < W; ++j) {
          if (out_flag[j] == 0) continue;
          const auto& x = b.x;
          bool finite = true;
          for (int i = 0; i < kRigidStateSize; ++i) finite &= std::isfinite(x[i][j]);
          reason[j] = !finite                                     ? 0
                      : dabs(x[kContactYaw][j]) > P.divergence_angle   ? 1
                      : dabs(x[kContactPitch][j]) > P.divergence_angle ? 2
                      : dabs(x[kRoll][j]) > P.divergence_angle         ? 3
                                                                       : 4;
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
}

}  // namespace wallpush::study::kernel
