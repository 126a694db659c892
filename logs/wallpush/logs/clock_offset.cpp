// wallpush/logs/clock_offset.cpp: a stream's clock offset by normalised cross-correlation
// (coarse grid, then fine with parabolic refinement).
#include "wallpush/logs/clock_offset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wallpush/logs/log.hpp"
#include "wallpush/logs/resampling.hpp"

namespace wallpush::logs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Mean-removed samples of (t, v) on the grid t0 + k step; NaN where not covered.
std::vector<double> on_grid(const std::vector<double>& t, const std::vector<double>& v, double t0, double step,
                            std::size_t n, double shift, bool hold) {
  std::vector<double> g(n);
  std::size_t hint = 0;
  const double gap = 3.0 * std::max(median_step(t), step);
  for (std::size_t k = 0; k < n; ++k) g[k] = interpolate(t, v, t0 + static_cast<double>(k) * step - shift, gap, &hint, hold);
  return g;
}

/// Normalised correlation of a and b shifted by `lag` samples (b[k - lag] against a[k]).
double correlation(const std::vector<double>& a, const std::vector<double>& b, long lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  long n = 0;
  for (long k = 0; k < static_cast<long>(a.size()); ++k) {
    const long j = k - lag;
    if (j < 0 || j >= static_cast<long>(b.size())) continue;
    const double x = a[static_cast<std::size_t>(k)], y = b[static_cast<std::size_t>(j)];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    ++n;
  }
  if (n < 10) return -kInf;
  const double dn = static_cast<double>(n);
  const double cov = sab - sa * sb / dn, va = saa - sa * sa / dn, vb = sbb - sb * sb / dn;
  return va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : -kInf;
}

}  // namespace

double estimate_clock_offset(const std::vector<double>& t_ref, const std::vector<double>& ref,
                             const std::vector<double>& t_sig, const std::vector<double>& sig, double max_offset,
                             double step) {
  const double t0 = t_ref.front(), t1 = t_ref.back();
  // Beyond both spans no lag leaves samples to correlate; a larger max_offset only grew the lag
  // grid without bound (and its size overflowed the integer cast).
  max_offset = std::min(max_offset, (t1 - t0) + (t_sig.back() - t_sig.front()));
  // Coarse search on a grid of ~max_offset/100, then fine around the best lag.
  const double coarse = std::max(step, max_offset / 100.0);
  double best = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const double h = pass == 0 ? coarse : step;
    const double centre = best, half = pass == 0 ? max_offset : 2 * coarse;
    const auto n = static_cast<std::size_t>((t1 - t0) / h) + 1;
    const std::vector<double> a = on_grid(t_ref, ref, t0, h, n, 0.0, true);  // the thrust model: a hold
    const std::vector<double> b = on_grid(t_sig, sig, t0, h, n, centre, false);  // b[k] = sig(t0 + k h - centre)
    const long L = static_cast<long>(std::ceil(half / h));
    std::vector<double> c(static_cast<std::size_t>(2 * L + 1));
    long arg = 0;
    for (long l = -L; l <= L; ++l) {
      c[static_cast<std::size_t>(l + L)] = correlation(a, b, l);
      if (c[static_cast<std::size_t>(l + L)] > c[static_cast<std::size_t>(arg + L)]) arg = l;
    }
    double frac = 0;
    if (arg > -L && arg < L) {  // parabolic refinement
      const double ym = c[static_cast<std::size_t>(arg + L - 1)], y0 = c[static_cast<std::size_t>(arg + L)],
                   yp = c[static_cast<std::size_t>(arg + L + 1)];
      const double den = ym - 2 * y0 + yp;
      if (den < 0) frac = 0.5 * (ym - yp) / den;
    }
    // b shifted by lag l: a[k] ~ sig(t0 + (k - l) h - centre): the signal's time + (l h + centre) = ref time.
    best = centre + (static_cast<double>(arg) + (pass == 1 ? frac : 0.0)) * h;
  }
  return best;
}

}  // namespace wallpush::logs
