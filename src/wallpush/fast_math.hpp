// wallpush/fast_math.hpp: the sin, cos, atan2, asin and log that every simulation path evaluates
// (the scalar loop, the lock-step kernel and the noise generator), branch-free so that loops over lanes
// vectorise, and written once so that every path computes the same bits.
//
// sincos (x in rad): x = k pi/2 + r, |r| <= pi/4 (k by the round-to-nearest shift 1.5 * 2^52,
//   which vectorises where nearbyint does not; pi/2 in two parts, the first of 33 bits so that
//   k pi/2 is exact), then
//   sin r = r + r z (s3 + s5 z + ... + s15 z^6),  cos r = 1 + z (c2 + c4 z + ... + c16 z^7),
//   z = r^2, the polynomials by Estrin's scheme, s_n = (-1)^((n-1)/2) / n!, c_n = (-1)^(n/2) / n! (truncation below 5e-17), and the
//   quadrant k mod 4 (the low bits of the shifted sum) swaps and signs them. Within 2 ulp of glibc's on [-20, 20] rad (test
//   FastMath.SinCosWithinTwoUlpOfTheLibrary; the simulation's angles are within the divergence
//   limit, 3.2 rad, and Box-Muller's within 2 pi); the two-part reduction loses accuracy beyond
//   (1.4e-12 at 1e5 rad). NaN or infinite x gives NaN.
// log (x > 0): x = 2^e m, m in [sqrt(1/2), sqrt(2)) from the bits, then
//   log x = e ln 2 + 2 atanh(s),  s = (m - 1) / (m + 1),  |s| <= 0.1716,
//   2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ... + s^23/23)  (truncation below 2e-18),
//   ln 2 in two parts. Within 2 ulp of glibc's on normal numbers (test FastMath.LogWithinTwoUlp).
//   Used only on (0, 1] by the noise generator (no zero, subnormal, negative or NaN input).
// atan2 (y, x finite, in rad): t = min(|x|, |y|) / max(|x|, |y|) in [0, 1], then with the
//   centre c_k = tan(k pi/16) nearest in angle (k = 0..4, thresholds tan((2k-1) pi/32)),
//   atan t = atan c_k + atan r,  r = (t - c_k) / (1 + t c_k),  |r| <= tan(pi/32) = 0.0985,
//   atan r = r + r z (-1/3 + z/5 - ... - z^6/15),  z = r^2 (truncation below 5e-18 relative),
//   by Estrin's scheme; then pi/2 - a when |y| > |x|, pi - a when x < 0 (or -0), the sign of y.
//   k = 0 gives r = t exactly, so small angles keep their relative accuracy. Within 3 ulp of
//   glibc's (test FastMath.Atan2AndAsinWithinThreeUlpOfTheLibrary; the rounding of r and of
//   atan c_k + atan r add up near t = 0.12); signed zeros as glibc's; NaN in, NaN out.
//   asin x = atan2(x, sqrt((1 - x)(1 + x))).
// No -ffast-math anywhere and no contraction to FMA (-ffp-contract=off, CMakeLists.txt): the
// same operations in the same order give the same bits on every instruction set.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace wallpush {

/// sin and cos of x (rad), branch-free; see the formula block above.
[[gnu::always_inline]] inline void fast_sincos(double x, double& s, double& c) {
  constexpr double two_over_pi = 0.63661977236758134308;
  // pi/2 = pio2_hi + pio2_lo to about 2^-86: pio2_hi has 33 significant bits, so k pio2_hi is
  // exact for |k| < 2^20 and x - k pio2_hi loses nothing (no FMA needed).
  constexpr double pio2_hi = std::bit_cast<double>(0x3FF921FB54400000ULL), pio2_lo = 6.07710050650619224932e-11;
  constexpr double round_shift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double shifted = x * two_over_pi + round_shift;  // its low mantissa bits hold k (two's complement)
  const double k = shifted - round_shift;
  const double r = (x - k * pio2_hi) - k * pio2_lo;
  const double z = r * r;
  constexpr auto fact = [](int n) {
    double f = 1;
    for (int i = 2; i <= n; ++i) f *= i;
    return f;
  };
  constexpr double s3 = -1 / fact(3), s5 = 1 / fact(5), s7 = -1 / fact(7), s9 = 1 / fact(9), s11 = -1 / fact(11),
                   s13 = 1 / fact(13), s15 = -1 / fact(15);
  constexpr double c2 = -1 / fact(2), c4 = 1 / fact(4), c6 = -1 / fact(6), c8 = 1 / fact(8), c10 = -1 / fact(10),
                   c12 = 1 / fact(12), c14 = -1 / fact(14), c16 = 1 / fact(16);
  // Estrin's scheme in z (powers z2 = z^2, z4 = z^4): the terms are independent, so the
  // latency is three levels of multiply-add instead of Horner's seven.
  const double z2 = z * z, z4 = z2 * z2;
  const double ps = ((s3 + z * s5) + z2 * (s7 + z * s9)) + z4 * ((s11 + z * s13) + z2 * s15);
  const double pc = ((c2 + z * c4) + z2 * (c6 + z * c8)) + z4 * ((c10 + z * c12) + z2 * (c14 + z * c16));
  const double sr = r + r * z * ps;
  const double cr = 1.0 + z * pc;
  // The quadrant q = k mod 4 from the bits of `shifted`, then on the bit patterns: swap sin
  // and cos in quadrants 1 and 3, negate sin in 2 and 3, cos in 1 and 2 (integer masks and a
  // sign-bit xor, which vectorise; -v flips the same bit).
  const std::uint64_t q = std::bit_cast<std::uint64_t>(shifted) & 3u;
  const std::uint64_t swap = 0u - (q & 1u);  // all ones in quadrants 1 and 3
  const std::uint64_t bs = std::bit_cast<std::uint64_t>(sr), bc = std::bit_cast<std::uint64_t>(cr);
  const std::uint64_t s0 = (bc & swap) | (bs & ~swap), c0 = (bs & swap) | (bc & ~swap);
  s = std::bit_cast<double>(s0 ^ ((q & 2u) << 62));         // quadrants 2, 3
  c = std::bit_cast<double>(c0 ^ (((q + 1u) & 2u) << 62));  // quadrants 1, 2
}

/// sin x (rad), fast_sincos's.
[[gnu::always_inline]] inline double fast_sin(double x) {
  double s, c;
  fast_sincos(x, s, c);
  return s;
}

/// cos x (rad), fast_sincos's.
[[gnu::always_inline]] inline double fast_cos(double x) {
  double s, c;
  fast_sincos(x, s, c);
  return c;
}

/// Natural logarithm of a positive normal x; see the formula block above.
[[gnu::always_inline]] inline double fast_log(double x) {
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  const std::int64_t bits = std::bit_cast<std::int64_t>(x);
  // Exponent e such that m = x / 2^e lies in [sqrt(1/2), sqrt(2)): the bits less those of
  // sqrt(1/2), shifted arithmetically (floor), give it; m keeps x's mantissa bits.
  constexpr std::int64_t kSqrtHalf = 0x3FE6A09E667F3BCDLL;
  const std::int64_t e = (bits - kSqrtHalf) >> 52;
  const double m = std::bit_cast<double>(bits - e * (std::int64_t{1} << 52));
  const double s = (m - 1.0) / (m + 1.0), z = s * s;
  // z (1/3 + z/5 + ... + z^10/23) by Estrin's scheme (z2 = z^2, z4, z8).
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double q0 = (1.0 / 3 + z * (1.0 / 5)) + z2 * (1.0 / 7 + z * (1.0 / 9));
  const double q1 = (1.0 / 11 + z * (1.0 / 13)) + z2 * (1.0 / 15 + z * (1.0 / 17));
  const double q2 = (1.0 / 19 + z * (1.0 / 21)) + z2 * (1.0 / 23);
  const double p = z * ((q0 + z4 * q1) + z8 * q2);
  // e as a double by the 1.5 * 2^52 trick (|e| < 2^51): vectorises where int64 -> double does not.
  constexpr std::int64_t kMagic = 0x4338000000000000LL;
  const double ed = std::bit_cast<double>(kMagic + e) - 6755399441055744.0;
  return ed * ln2_hi + (2.0 * s + (2.0 * s * p + ed * ln2_lo));
}

/// atan2(y, x) (rad) of finite y and x, branch-free; see the formula block above (atan2).
[[gnu::always_inline]] inline double fast_atan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool swap = ay > ax;
  const double mn = swap ? ax : ay, mx = swap ? ay : ax;
  const double t = mx > 0.0 ? mn / mx : 0.0;  // in [0, 1]
  // Centres c_k = tan(k pi/16) (k = 0..4) and atan(c_k), correctly rounded, as hexadecimal
  // literals (clang, which builds the fuzzers, folds no std::tan in a constant expression; test
  // FastMath.Atan2ConstantsAreTheRoundedValues checks them); t goes to the centre whose angle is
  // nearest, the thresholds b_k = tan((2k-1) pi/32).
  constexpr double pi = std::numbers::pi;
  constexpr double c1 = 0x1.975f5e0553158p-3, c2 = 0x1.a827999fcef32p-2, c3 = 0x1.561b82ab7f99p-1, c4 = 1.0;
  constexpr double a1 = 0x1.921fb54442d18p-3, a2 = 0x1.921fb54442d18p-2, a3 = 0x1.2d97c7f3321d2p-1, a4 = pi / 4;
  constexpr double b1 = 0x1.936bb8c5b2da2p-4, b2 = 0x1.36a08355c63dcp-2, b3 = 0x1.11ab7190834ebp-1,
                   b4 = 0x1.a43002ae4284fp-1;
  // One comparison per select (nested ones keep GCC from vectorising a loop over lanes).
  double c = 0.0, ac = 0.0;
  c = t > b1 ? c1 : c, ac = t > b1 ? a1 : ac;
  c = t > b2 ? c2 : c, ac = t > b2 ? a2 : ac;
  c = t > b3 ? c3 : c, ac = t > b3 ? a3 : ac;
  c = t > b4 ? c4 : c, ac = t > b4 ? a4 : ac;
  const double r = (t - c) / (1.0 + t * c);  // |r| <= tan(pi/32); r = t exactly when c = 0
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  constexpr double p1 = -1.0 / 3, p2 = 1.0 / 5, p3 = -1.0 / 7, p4 = 1.0 / 9, p5 = -1.0 / 11, p6 = 1.0 / 13,
                   p7 = -1.0 / 15;
  const double poly = ((p1 + z * p2) + z2 * (p3 + z * p4)) + z4 * ((p5 + z * p6) + z2 * p7);
  double a = ac + (r + r * z * poly);               // atan t, in [0, pi/4]
  a = swap ? pi / 2 - a : a;                        // atan(ay / ax), in [0, pi/2]
  a = std::copysign(1.0, x) < 0.0 ? pi - a : a;     // x < 0 (and x = -0): the left half-plane
  return std::copysign(a + ((x - x) + (y - y)), y);  // NaN in, NaN out; the sign of y
}

/// asin x (rad) for |x| <= 1 as fast_atan2(x, sqrt((1 - x)(1 + x))); NaN beyond.
[[gnu::always_inline]] inline double fast_asin(double x) { return fast_atan2(x, std::sqrt((1.0 - x) * (1.0 + x))); }

/// sin and cos of x through fast_sincos for double, the type's own sin and cos (found by ADL,
/// e.g. ceres::sin for jets) for every other scalar. The models call these so that a double
/// run, the lock-step kernel and a jet evaluation see the same equations.
[[gnu::always_inline]] inline double model_sin(double x) { return fast_sin(x); }
[[gnu::always_inline]] inline double model_cos(double x) { return fast_cos(x); }
[[gnu::always_inline]] inline void model_sincos(double x, double& s, double& c) { fast_sincos(x, s, c); }
template <class T>
T model_sin(const T& x) {
  using std::sin;
  return sin(x);
}
template <class T>
T model_cos(const T& x) {
  using std::cos;
  return cos(x);
}
/// atan2 through fast_atan2 for double, the type's own (ADL) for every other scalar.
[[gnu::always_inline]] inline double model_atan2(double y, double x) { return fast_atan2(y, x); }
template <class T>
T model_atan2(const T& y, const T& x) {
  using std::atan2;
  return atan2(y, x);
}
template <class T>
void model_sincos(const T& x, T& s, T& c) {
  s = model_sin(x);
  c = model_cos(x);
}

}  // namespace wallpush
