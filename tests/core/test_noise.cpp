// tests/core/test_noise.cpp: the shared math and noise stream of every path (fast_math.hpp,
// noise.hpp) against independent references: glibc's sin, cos and log, the published first
// outputs of splitmix64 and xoshiro256++, and the standard normal distribution.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "wallpush/disturbance.hpp"
#include "wallpush/fast_math.hpp"
#include "wallpush/noise.hpp"

using namespace wallpush;

TEST(FastMath, SinCosWithinTwoUlpOfTheLibrary) {
  // On [-20, 20] rad across every quadrant, and the quadrant boundaries; NaN and infinity give NaN.
  double worst = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const double x = i * 1e-4 + 1e-9 * (i % 7);
    double s, c;
    fast_sincos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  for (double x : {std::numbers::pi / 4, -3 * std::numbers::pi / 4, std::numbers::pi / 2, 1e5 - 0.3, -54321.123}) {
    worst = std::max({worst, std::abs(fast_sin(x) - std::sin(x)), std::abs(fast_cos(x) - std::cos(x))});
  }
  EXPECT_LT(worst, 4.5e-16);  // 2 ulp of 1
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    EXPECT_TRUE(std::isnan(fast_sin(bad)) && std::isnan(fast_cos(bad))) << bad;
  }
}

TEST(FastMath, LogWithinTwoUlpOfTheLibraryOnTheUnitInterval) {
  // (0, 1] is what the noise generator feeds it: 2^-52 to 1, densely near 1 (log ~ 0) and near
  // the mantissa boundary sqrt(1/2) where the reduction switches exponent.
  double worst_ulps = 0;
  const auto check = [&](double x) {
    const double ref = std::log(x), got = fast_log(x);
    const double ulp = ref == 0 ? std::numeric_limits<double>::denorm_min()
                                : std::abs(std::nextafter(ref, 0.0) - ref);
    worst_ulps = std::max(worst_ulps, std::abs(got - ref) / ulp);
  };
  for (int i = 1; i <= 1000000; ++i) check(i / 1e6);
  for (int e = 0; e <= 52; ++e) check(std::ldexp(1.0, -e));
  for (int i = -1000; i <= 1000; ++i) check(std::sqrt(0.5) + i * 1e-12);
  for (int i = 1; i <= 1000; ++i) check(1.0 - i * 0x1p-53);
  EXPECT_EQ(fast_log(1.0), 0.0);
  EXPECT_LE(worst_ulps, 2.0);
}

TEST(FastMath, Atan2AndAsinWithinThreeUlpOfTheLibrary) {
  // Every octant of the plane (the multibody plant's Euler angles come from rotation-matrix
  // entries in [-1, 1]), tiny and huge ratios, the signed zeros, and asin on [-1, 1].
  const auto ulps = [](double got, double ref) {
    if (got == ref) return 0.0;
    return std::abs(got - ref) / std::abs(std::nextafter(ref, 2 * ref) - ref);
  };
  double worst = 0, worst_asin = 0;
  std::uint64_t bits = 0x9E3779B97F4A7C15ULL;
  const auto next = [&bits] {  // splitmix64 of a counter, to (-1, 1)
    bits += 0x9E3779B97F4A7C15ULL;
    return static_cast<double>(splitmix64(bits) >> 11) * 0x1p-52 - 1.0;
  };
  for (int i = 0; i < 2000000; ++i) {
    const double y = next() * (i % 3 == 0 ? 1e-8 : 1.0), x = next() * (i % 5 == 0 ? 1e-3 : 1.0);
    worst = std::max(worst, ulps(fast_atan2(y, x), std::atan2(y, x)));
    worst_asin = std::max(worst_asin, ulps(fast_asin(y), std::asin(y)));
  }
  for (double y : {1e-300, 1.0, 0.5, -0.75})
    for (double x : {1.0, -1.0, 1e-300, -1e-300, 3.0}) worst = std::max(worst, ulps(fast_atan2(y, x), std::atan2(y, x)));
  for (double x : {1.0, -1.0, 1.0 - 0x1p-53, 0.5, 1e-300}) worst_asin = std::max(worst_asin, ulps(fast_asin(x), std::asin(x)));
  EXPECT_LE(worst, 3.0);
  EXPECT_LE(worst_asin, 3.0);
  for (double y : {0.0, -0.0})
    for (double x : {1.0, -1.0, 0.0, -0.0}) {
      const double got = fast_atan2(y, x), ref = std::atan2(y, x);
      EXPECT_TRUE(got == ref && std::signbit(got) == std::signbit(ref)) << "atan2(" << y << ", " << x << ")";
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(fast_atan2(nan, 1.0)) && std::isnan(fast_atan2(1.0, nan)) && std::isnan(fast_asin(1.5)));
}

TEST(FastMath, Atan2ConstantsAreTheRoundedValues) {
  // fast_atan2's centres tan(k pi/16) and their arctangents, written as literals, against the
  // library (both within half an ulp of the exact values here: equal, or one ulp apart at most).
  const double pi = std::numbers::pi;
  const auto near = [](double a, double b) { return a == b || std::nextafter(a, b) == b; };
  EXPECT_TRUE(near(0x1.975f5e0553158p-3, std::tan(pi / 16)));
  EXPECT_TRUE(near(0x1.a827999fcef32p-2, std::tan(pi / 8)));
  EXPECT_TRUE(near(0x1.561b82ab7f99p-1, std::tan(3 * pi / 16)));
  EXPECT_TRUE(near(0x1.921fb54442d18p-3, std::atan(0x1.975f5e0553158p-3)));
  EXPECT_TRUE(near(0x1.921fb54442d18p-2, std::atan(0x1.a827999fcef32p-2)));
  EXPECT_TRUE(near(0x1.2d97c7f3321d2p-1, std::atan(0x1.561b82ab7f99p-1)));
  // The thresholds only choose the centre: any value near tan((2k-1) pi/32) does.
  for (int k = 1; k <= 4; ++k) {
    const double centre_angle = (2 * k - 1) * pi / 32;
    EXPECT_NEAR(fast_atan2(std::tan(centre_angle), 1.0), centre_angle, 1e-15) << k;
  }
}

TEST(NoiseStream, EngineMatchesThePublishedFirstOutputs) {
  // splitmix64 from state 0 gives 0xE220A8397B1DCDAF first (Vigna's splitmix64.c); xoshiro256++
  // from the state {1, 2, 3, 4} gives rotl(1 + 4, 23) + 1 = 41943041 first.
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
  Xoshiro256<std::uint64_t> e{1, 2, 3, 4};
  EXPECT_EQ(e.next(), 41943041ULL);
  // Uniforms lie in (0, 1]: the largest and smallest engine outputs.
  EXPECT_EQ(unit_uniform(~0ULL), 2.0 - (2.0 - 0x1p-52));
  EXPECT_EQ(unit_uniform(0ULL), 1.0);
}

TEST(NoiseStream, StandardNormalWithStatedPower) {
  // 4 x 250,000 normals of seed 3. Sample mean: sd 1e-3, threshold 5e-3 (5 sd: false alarm
  // 6e-7); a mean offset of 0.01 is caught with probability > 0.9999. Sample variance: sd
  // sqrt(2/n) = 1.4e-3, threshold 7e-3 (5 sd); a 1 % error in sigma (2 % in variance, 14 sd) is
  // caught with probability > 0.9999. Tail P(|n| > 3) = 2.70e-3: count sd 52 of 2700, threshold
  // 300 (5.8 sd); a tail heavier or lighter by 15 % (405) is caught with probability > 0.98.
  // Lag-1 correlation within 5e-3 (5 sd); the four axes pairwise the same.
  NormalStream s(3);
  constexpr int n = 250000;
  std::vector<double> v[4];
  for (int i = 0; i < n; ++i) {
    const auto x = s.next4();
    for (int a = 0; a < 4; ++a) v[a].push_back(x[a]);
  }
  std::vector<double> all;
  for (const auto& a : v) all.insert(all.end(), a.begin(), a.end());
  double sum = 0, sq = 0, lag = 0;
  int tail = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    sum += all[i];
    sq += all[i] * all[i];
    tail += std::abs(all[i]) > 3.0;
    if (i > 0) lag += all[i] * all[i - 1];
  }
  const double N = static_cast<double>(all.size());
  EXPECT_NEAR(sum / N, 0.0, 5e-3);
  EXPECT_NEAR(sq / N - (sum / N) * (sum / N), 1.0, 7e-3);
  EXPECT_NEAR(tail, 2.6998e-3 * N, 300);
  EXPECT_NEAR(lag / N, 0.0, 5e-3);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      double c = 0;
      for (int i = 0; i < n; ++i) c += v[a][i] * v[b][i];
      EXPECT_NEAR(c / n, 0.0, 1e-2) << a << " " << b;  // sd 2e-3: 5 sd
    }
}

TEST(NoiseStream, DependsOnlyOnTheSeed) {
  NormalStream a(5), b(5), c(6);
  bool differ = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next4(), y = b.next4(), z = c.next4();
    EXPECT_EQ(x, y);
    differ |= x != z;
  }
  EXPECT_TRUE(differ);
  // A disturbance with no active axis draws nothing; with any, the stream's four per step.
  DisturbanceSource none({}, 5), some({0, 0, 2.0, 0}, 5);
  NormalStream ref(5);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(none.sample().roll, 0.0);
    EXPECT_EQ(some.sample().roll, 2.0 * ref.next4()[2]);
  }
}

TEST(NoiseStream, BlockDrawEqualsTheScalarFormulas) {
  // The stream as documented in noise.hpp, one value at a time in this (baseline) translation
  // unit, against NormalStream's block draw (noise.cpp, cloned for the widest instruction set
  // of this CPU): the same bits, over several blocks.
  NormalStream s(42);
  auto e = noise_engine(42);
  for (int step = 0; step < 1000; ++step) {
    const double u1 = unit_uniform(e.next()), u2 = unit_uniform(e.next()), u3 = unit_uniform(e.next()),
                 u4 = unit_uniform(e.next());
    double n[4];
    box_muller(u1, u2, n[0], n[1]);
    box_muller(u3, u4, n[2], n[3]);
    const auto got = s.next4();
    for (int a = 0; a < 4; ++a) ASSERT_EQ(got[a], n[a]) << "step " << step << " axis " << a;
  }
}
