// wallpush/noise.hpp: the one Gaussian noise stream of every simulation path (the scalar loop,
// the lock-step kernel, single runs and sweeps), fast and seed-determined.
//
// The stream of a run with seed s (documented, so that it can be reproduced elsewhere):
//   engine   xoshiro256++ (Blackman and Vigna 2019) with the state words
//            w_i = splitmix64(s + i), i = 0..3   (splitmix64(z): z += 0x9E3779B97F4A7C15,
//            z = (z ^ z >> 30) 0xBF58476D1CE4E5B9, z = (z ^ z >> 27) 0x94D049BB133111EB, z ^ z >> 31)
//   uniform  u = 2 - bits_to_double(0x3FF0000000000000 | r >> 12)  in (0, 1]   (52 random bits)
//   normal   Box-Muller on consecutive uniforms (u1, u2):
//            rho = sqrt(-2 log u1),  n1 = rho cos(2 pi u2),  n2 = rho sin(2 pi u2)
//            with log, sin and cos of fast_math.hpp.
//   per plant step with a disturbance: four uniforms u1..u4 -> (n1, n2) from (u1, u2), (n3, n4)
//            from (u3, u4); w = (sigma_Psi n1, sigma_Theta n2, sigma_phi n3, sigma_theta n4).
//            Four draws every step whichever axes are active. A run without disturbance draws
//            nothing.
// Other random draws of the simulator (the lab-log sensor model: noise, outliers, jitter,
// dropouts, latencies) use the same engine through SampleStream, seeded by their owner:
//   uniform  u = unit_uniform(next())  in (0, 1]
//   normal   Box-Muller of two consecutive uniforms (u1, u2) gives (n1, n2): n1 at this call,
//            n2 at the next
//   whole    floor((1 - u) n) in [0, n) for a whole number below n
// so they too are the same on every standard library and compiler.
// The engine's words are written for any unsigned 64-bit type U: std::uint64_t here, a GCC
// vector of lanes in the lock-step kernel (one engine per lane, the same arithmetic).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "wallpush/fast_math.hpp"

namespace wallpush {

/// splitmix64's output function of z (the seeding step of the stream).
inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// xoshiro256++'s four state words, on a scalar or a vector of lanes U.
template <class U>
struct Xoshiro256 {
  U s0, s1, s2, s3;
  static U rotl(U x, int k) { return (x << k) | (x >> (64 - k)); }
  /// The next output (the engine advances).
  U next() {
    const U r = rotl(s0 + s3, 23) + s0;
    const U t = s1 << 17;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = rotl(s3, 45);
    return r;
  }
};

/// The engine of a run with seed `seed` (see the formula block).
inline Xoshiro256<std::uint64_t> noise_engine(std::uint64_t seed) {
  return {splitmix64(seed), splitmix64(seed + 1), splitmix64(seed + 2), splitmix64(seed + 3)};
}

/// Uniform in (0, 1] from an engine output (its 52 high bits), on a scalar (F double, U
/// std::uint64_t) or on vectors of lanes of the same width.
template <class F = double, class U>
F unit_uniform(U r) {
  return 2.0 - std::bit_cast<F>((r >> 12) | 0x3FF0000000000000ULL);
}

/// Box-Muller: two uniforms in (0, 1] to two independent standard normals.
[[gnu::always_inline]] inline void box_muller(double u1, double u2, double& n1, double& n2) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double rho = std::sqrt(-2.0 * fast_log(u1));
  double s, c;
  fast_sincos(two_pi * u2, s, c);
  n1 = rho * c;
  n2 = rho * s;
}

/// The disturbance stream of one run: four standard normals per plant step, drawn ahead in
/// blocks so that the transform vectorises; the values are those of the formula block, in order.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : eng_(noise_engine(seed)) {}
  /// The four normals of the next plant step.
  std::array<double, 4> next4() {
    if (pos_ == kSteps) refill();
    const std::array<double, 4> n{buf_[0][pos_], buf_[1][pos_], buf_[2][pos_], buf_[3][pos_]};
    ++pos_;
    return n;
  }

 private:
  static constexpr int kSteps = 64;  ///< plant steps drawn per block
  /// Draws the next kSteps steps (noise.cpp: compiled for several instruction sets, the same
  /// bits on each).
  void refill();
  Xoshiro256<std::uint64_t> eng_;
  alignas(64) double buf_[4][kSteps];
  int pos_ = kSteps;
};

/// A stream of uniforms, standard normals and whole numbers on the engine (the formula block's
/// "other random draws"), one value at a time.
class SampleStream {
 public:
  explicit SampleStream(std::uint64_t seed = 0) : eng_(noise_engine(seed)) {}
  /// The engine's next 64 bits (e.g. to seed another stream).
  std::uint64_t bits() { return eng_.next(); }
  /// Uniform in (0, 1].
  double uniform() { return unit_uniform(eng_.next()); }
  /// A standard normal.
  double normal() {
    if (spare_) {
      spare_ = false;
      return n2_;
    }
    double n1;
    const double u1 = uniform(), u2 = uniform();
    box_muller(u1, u2, n1, n2_);
    spare_ = true;
    return n1;
  }
  /// A whole number in [0, n), n > 0.
  std::int64_t below(std::int64_t n) {
    const auto k = static_cast<std::int64_t>(std::floor((1.0 - uniform()) * static_cast<double>(n)));
    return k < n ? k : n - 1;
  }

 private:
  Xoshiro256<std::uint64_t> eng_;
  double n2_ = 0;
  bool spare_ = false;
};

}  // namespace wallpush
