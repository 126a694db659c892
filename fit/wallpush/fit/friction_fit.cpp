// wallpush/fit/friction_fit.cpp: break-away and sliding friction (formula block in the header).
#include "wallpush/fit/friction_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "wallpush/fit/gmm.hpp"  // t_quantile_975
#include "wallpush/fit/solver_interrupt.hpp"

namespace wallpush::fit {

namespace {

/// Sliding friction residual of one sample (F5), D = 1 (planar) or 2 in-plane components; g is
/// tanh(s / v_s) v / s, which does not depend on mu_k.
template <int D>
struct SlidingCost {
  std::array<double, 2> f, g;
  double fn, c;
  const double* inv_sigma;
  template <class T>
  bool operator()(const T* mu, T* r) const {
    for (int i = 0; i < D; ++i) r[i] = (f[i] - c * mu[0] * fn * g[i]) * *inv_sigma;
    return true;
  }
};

/// The running median of x over [k - half, k + half] inside segment s (fewer samples at its
/// ends: the median of those) into out[s.begin, s.end). The window is kept sorted as it slides
/// (one sample out, one in), so each step costs a few comparisons instead of a selection; x finite.
void median_filter(const std::vector<double>& x, const logs::Segment& s, int half, std::vector<double>* out) {
  const auto h = static_cast<std::size_t>(half);
  std::vector<double> w;  // x[a, b), sorted
  w.reserve(2 * h + 1);
  std::size_t a = s.begin, b = s.begin;
  for (std::size_t k = s.begin; k < s.end; ++k) {
    const std::size_t na = k >= s.begin + h ? k - h : s.begin, nb = std::min(s.end, k + h + 1);
    for (; a < na; ++a) w.erase(std::lower_bound(w.begin(), w.end(), x[a]));
    for (; b < nb; ++b) w.insert(std::upper_bound(w.begin(), w.end(), x[b]), x[b]);
    (*out)[k] = w[w.size() / 2];
  }
}

/// The median of x (the upper one of an even count), x reordered.
double median_of(std::vector<double>& x) {
  auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  return *mid;
}

/// The robust spike limit of the formula block (F4, F4b, F4c): `sigmas` robust standard
/// deviations, sigma = 1.4826 median(dev) (a normal sample's sigma from its median absolute
/// deviation), the median floored at `floor`; `dev`, the absolute deviations from a median, is
/// reordered.
double robust_limit(std::vector<double>& dev, double sigmas, double floor) {
  return sigmas * 1.4826 * std::max(median_of(dev), floor);
}

/// The spike limit of the ratio over [from, to) (F4, F4b): 5 robust sigma of its deviation from
/// the median-filtered ratio.
double spike_limit(const std::vector<double>& ratio, const std::vector<double>& rmed, std::size_t from, std::size_t to) {
  std::vector<double> dev;
  dev.reserve(to - from);
  for (std::size_t j = from; j < to; ++j) dev.push_back(std::abs(ratio[j] - rmed[j]));
  return robust_limit(dev, 5, 1e-12);
}

/// A stick line rho_j = a + b (j - origin) (F4, F4b), b per sample, and its residual sum of
/// squares.
struct StickLine {
  double a = 0, b = 0, sse = 0;
};

/// The least-squares stick line through the ratio's samples [from, to) that are no spike
/// (|ratio - rmed| <= limit); none when fewer than min_samples are left or they fix no slope.
std::optional<StickLine> stick_line(const std::vector<double>& ratio, const std::vector<double>& rmed, std::size_t from,
                                    std::size_t to, std::size_t origin, double limit, double min_samples) {
  double s0 = 0, s1 = 0, s2 = 0, sy = 0, sxy = 0, syy = 0;
  for (std::size_t j = from; j < to; ++j) {
    if (std::abs(ratio[j] - rmed[j]) > limit) continue;
    const double x = static_cast<double>(j) - static_cast<double>(origin), y = ratio[j];
    s0 += 1, s1 += x, s2 += x * x, sy += y, sxy += x * y, syy += y * y;
  }
  const double det = s0 * s2 - s1 * s1;
  if (s0 < min_samples || det <= 0) return std::nullopt;
  StickLine l;
  l.b = (s0 * sxy - s1 * sy) / det;
  l.a = (sy - l.b * s1) / s0;
  l.sse = syy - l.a * sy - l.b * sxy;
  return l;
}

/// The ratio at break-away (planar: at the peak sample k; in the plane: at the onset k, F4b): the
/// stick line through [k - n, k) evaluated half a sample before k. *timing is the line's change
/// over timing_samples samples (how well k is placed: 5 planar, 1 in the plane).
double breakaway_ratio(const std::vector<double>& ratio, const std::vector<double>& rmed, std::size_t k, std::size_t n,
                       double* timing, double timing_samples) {
  const auto line = stick_line(ratio, rmed, k - n, k, k, spike_limit(ratio, rmed, k - n, k), 3);
  if (!line) return rmed[k - 1];
  *timing = std::abs(line->b) * timing_samples;  // planar: the peak is located to within the median filter's half-width
  return line->a + line->b * -0.5;
}

/// The slide's onset in the plane (F4b), a sample index: the change point c in [k - 30, k], above
/// lo + 5, that best splits the ratio into a stick line over [c - n, c) and a constant over the
/// slide's start [c, k + 5) (least squares; spikes left out, their limit from
/// [max(lo, k - n), min(end, k + 5))). The slip speed is too noisy near zero to place it.
std::size_t slide_onset(const std::vector<double>& ratio, const std::vector<double>& rmed, std::size_t k,
                        std::size_t end, std::size_t lo, std::size_t n) {
  const std::size_t last = std::min(end, k + 5);
  const double limit = spike_limit(ratio, rmed, k - std::min(k - lo, n), last);
  std::size_t best = k;
  double best_sse = std::numeric_limits<double>::infinity();
  for (std::size_t c = k; c > lo + 5 && c + 30 >= k; --c) {
    const auto line = stick_line(ratio, rmed, c - std::min(n, c - lo), c, c, limit, 5);
    if (!line) continue;
    double sse = line->sse, p0 = 0, py = 0, pyy = 0;  // and the slide's start about its mean
    for (std::size_t j = c; j < last; ++j)
      if (std::abs(ratio[j] - rmed[j]) <= limit) p0 += 1, py += ratio[j], pyy += ratio[j] * ratio[j];
    if (p0 > 0) sse += pyy - py * py / p0;
    if (sse < best_sse) best_sse = sse, best = c;
  }
  return best;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

/// The log's signals the fit reads (F1-F3): the forces, the slip velocity, its speed and the
/// friction ratio (raw and median-filtered against sensor spikes).
struct FrictionSignals {
  const std::vector<double>& fn;  ///< F_n, N
  const std::vector<double>& fl;  ///< F_lat, N
  const std::vector<double>* vy = nullptr;  ///< the slip velocity's lateral component (m/s); null: none
  const std::vector<double>* vz = nullptr;  ///< its vertical component (the plane)
  const std::vector<double>* fv = nullptr;  ///< F_vert, N (the plane)
  bool plane = false;                       ///< in-plane components (spring3d), else planar
  std::vector<double> speed{}, ratio{}, rmed{};  ///< s_k (m/s), rho_k and its median

  /// The vertical components, zero in a planar log: the slip velocity's (F2) and the force's (F1).
  double vert(std::size_t k) const { return plane ? (*vz)[k] : 0.0; }
  double vertical_force(std::size_t k) const { return plane ? (*fv)[k] : 0.0; }
};

FrictionSignals friction_signals(const logs::Log& log, const FrictionFitOptions& opt) {
  FrictionSignals g{log.at("force_normal"), log.at("force_lateral")};
  // (F1), (F2): the in-plane vectors; a planar log has zero vertical components.
  g.vy = log.find("ee_slip_velocity_y");
  g.vz = log.find("ee_slip_velocity_z");
  g.plane = g.vy && g.vz;
  if (!g.plane) g.vy = log.find("ee_slip_velocity");
  g.fv = g.plane ? &log.at("force_vertical") : nullptr;
  g.speed.assign(g.vy ? log.size() : 0, 0.0);
  for (std::size_t k = 0; k < g.speed.size(); ++k)
    g.speed[k] = g.plane ? std::hypot((*g.vy)[k], (*g.vz)[k]) : std::abs((*g.vy)[k]);
  // Spike-robust ratio (F3).
  g.ratio.assign(log.size(), 0.0);
  for (std::size_t k = 0; k < log.size(); ++k)
    g.ratio[k] = g.fn[k] > opt.min_normal ? std::hypot(g.fl[k], g.vertical_force(k)) / g.fn[k] : 0.0;
  g.rmed.assign(log.size(), 0.0);
  for (const auto& s : log.segments) median_filter(g.ratio, s, 5, &g.rmed);
  return g;
}

/// The break-away events (F4, F4b) and the sliding samples of a log.
struct SlideScan {
  std::vector<double> peaks;           ///< the ratio at each break-away
  double timing_sum = 0;               ///< systematic uncertainty of the break-away ratios (peak timing)
  std::vector<std::size_t> sliding;    ///< the sliding samples
  std::vector<BreakAwayEvent> events;  ///< time, ratio and first-slip direction of each
};

SlideScan scan_slides(const logs::Log& log, const FrictionSignals& g, const FrictionFitOptions& opt) {
  SlideScan out;
  const auto& v = *g.vy;
  const auto before = static_cast<std::size_t>(std::max(1.0, std::round(opt.breakaway_window / log.period())));
  for (const auto& s : log.segments) {
    std::size_t stick_run = 0;
    for (std::size_t k = s.begin; k < s.end; ++k) {
      const bool slide = g.speed[k] > opt.slip_threshold && g.fn[k] > opt.min_normal;
      if (!slide) {
        // Off the wall is not stuck (F4; the plane's lift-off); planar logs count as before.
        stick_run = !g.plane || g.fn[k] > opt.min_normal ? stick_run + 1 : 0;
        continue;
      }
      out.sliding.push_back(k);
      if (stick_run >= 20) {
        // The slide is detected late (the speed grows from zero): the break-away is the peak
        // of the (median-filtered) ratio within the window before detection.
        std::size_t peak = k - 1;
        double timing_samples = 5;
        if (g.plane) {
          // (F4b): the stick line read at the onset, the ratio's change point before detection.
          peak = slide_onset(g.ratio, g.rmed, k, s.end, k - stick_run, before);
          timing_samples = 1;
        } else {
          for (std::size_t j = k - std::min(before, stick_run); j < k; ++j)
            if (g.rmed[j] > g.rmed[peak]) peak = j;
        }
        const std::size_t n = std::min(before, peak - (k - stick_run));
        double timing = 0;
        if (n >= 5) {
          out.peaks.push_back(breakaway_ratio(g.ratio, g.rmed, peak, n, &timing, timing_samples));
          double sy = 0, sz = 0;  // (F4): the first slip's direction
          for (std::size_t j = k; j < std::min(s.end, k + 20); ++j) sy += v[j], sz += g.vert(j);
          out.events.push_back({log.t[k], out.peaks.back(), std::atan2(sz, sy)});
        }
        out.timing_sum += timing;
      }
      stick_run = 0;
    }
  }
  return out;
}

/// (F4c): the events whose ratio is within 4 robust sigma (MAD) of the events' median; one
/// further off is a misread break-away (a landing, a misplaced onset).
std::vector<double> without_misread_events(const std::vector<double>& peaks) {
  std::vector<double> dev = peaks;
  const double med = median_of(dev);
  for (std::size_t i = 0; i < peaks.size(); ++i) dev[i] = std::abs(peaks[i] - med);
  const double limit = robust_limit(dev, 4, 1e-4);
  std::vector<double> kept;
  for (double p : peaks)
    if (std::abs(p - med) <= limit) kept.push_back(p);
  return kept;
}

/// (F4), (F4d): mu_static from the break-away ratios `peaks` (of `events` events found), its std
/// from their spread, the ratio's own noise when there are fewer than 3, and their timing.
void estimate_static(ParamEstimate& e, const std::vector<double>& peaks, std::size_t events, double timing_sum,
                     const logs::Log& log, const FrictionSignals& g, const FrictionFitOptions& opt) {
  double mean = 0, var = 0;
  for (double p : peaks) mean += p;
  mean /= static_cast<double>(peaks.size());
  for (double p : peaks) var += (p - mean) * (p - mean);
  const double n = static_cast<double>(peaks.size());
  double sd = peaks.size() > 1 ? std::sqrt(var / (n - 1) / n) : 0.0;
  // One event: the ratio's own noise near the peak sets the uncertainty.
  if (peaks.size() < 3) {
    double s2 = 0;
    std::size_t c = 0;
    for (std::size_t k = 1; k < log.size(); ++k)
      if (g.fn[k] > opt.min_normal && g.speed[k] <= opt.slip_threshold) s2 += std::pow(g.ratio[k] - g.rmed[k], 2), ++c;
    sd = std::max(sd, c ? std::sqrt(s2 / static_cast<double>(c)) : 0.0);
  }
  sd = std::hypot(sd, timing_sum / n);
  const double q = peaks.size() >= 3 ? t_quantile_975(n - 1) : 1.96;  // (F4d)
  e.value = mean;
  e.std = sd;
  e.lo = mean - q * sd;
  e.hi = mean + q * sd;
  e.estimated = true;
  e.note = g.plane ? "|F_t|/F_n at the onset of " + std::to_string(peaks.size()) + " of " + std::to_string(events) +
                         " break-away event(s)"
                   : "peak |F_lat|/F_n at " + std::to_string(peaks.size()) + " break-away event(s)";
}

/// The kinetic fit's least-squares problem (F5): one residual block per `stride`-th sliding
/// sample on mu, under `loss`, whitened by *inv_sigma.
struct KineticProblem {
  ceres::Problem problem;
  std::vector<ceres::CostFunction*> costs;
  std::size_t stride = 1;
  int dim = 1;  ///< residual components per sample (2 in the plane)
  explicit KineticProblem(const ceres::Problem::Options& o) : problem(o) {}
};

/// Builds the problem of (F5) on `mu` (the sign c = `sign`).
void add_sliding_residuals(KineticProblem& kp, const FrictionSignals& g, const std::vector<std::size_t>& sliding,
                           double sign, const FrictionFitOptions& opt, const double* inv_sigma,
                           ceres::LossFunction* loss, double* mu) {
  const auto& v = *g.vy;
  kp.stride = std::max<std::size_t>(1, sliding.size() / 20000);
  kp.dim = g.plane ? 2 : 1;
  // (F5)'s tanh(s / v_s) v / s; planar it is tanh(v / v_s) bit for bit (tanh is odd).
  const auto unit_tanh = [&](std::size_t k, double c) { return std::tanh(g.speed[k] / opt.sign_smoothing) * (c / g.speed[k]); };
  for (std::size_t i = 0; i < sliding.size(); i += kp.stride) {
    const std::size_t k = sliding[i];
    const std::array<double, 2> f{g.fl[k], g.vertical_force(k)}, u{unit_tanh(k, v[k]), unit_tanh(k, g.vert(k))};
    ceres::CostFunction* cf;
    if (g.plane) cf = new ceres::AutoDiffCostFunction<SlidingCost<2>, 2, 1>(new SlidingCost<2>{f, u, g.fn[k], sign, inv_sigma});
    else cf = new ceres::AutoDiffCostFunction<SlidingCost<1>, 1, 1>(new SlidingCost<1>{f, u, g.fn[k], sign, inv_sigma});
    kp.problem.AddResidualBlock(cf, loss, mu);
    kp.costs.push_back(cf);
  }
  kp.problem.SetParameterLowerBound(mu, 0, 0.0);
}

/// The robust residual scale (1.4826 times the median absolute residual, in N) at `mu`; sets
/// *rms to the residuals' root mean square.
double residual_scale(const KineticProblem& kp, const double* mu, double inv_sigma, double* rms) {
  std::vector<double> r;
  const double* p[1] = {mu};
  for (auto* cf : kp.costs) {
    double x[2] = {0, 0};
    cf->Evaluate(p, x, nullptr);
    for (int i = 0; i < kp.dim; ++i) r.push_back(std::abs(x[i]) / inv_sigma);
  }
  auto mid = r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  double ss = 0;
  for (double x : r) ss += x * x;
  *rms = std::sqrt(ss / static_cast<double>(r.size()));
  return std::max(1.4826 * *mid, 1e-9);
}

/// Ceres' covariance treats the 1 kHz samples as independent; within one slide they are not
/// (the force follows the slow slide dynamics). The cluster-robust sandwich over the slides
/// (contiguous runs of sliding samples), with the loss's IRLS weights w:
///   var = sum_c (sum_{k in c} w_k J_k r_k)^2 / (sum_k w_k J_k^2)^2
/// Returns its std (0 with fewer than two slides).
double cluster_robust_std(const KineticProblem& kp, const std::vector<std::size_t>& sliding, const ceres::LossFunction& loss,
                          const double* mu) {
  const double* p[1] = {mu};
  double* jac[1];
  double bread = 0, meat = 0, score = 0;
  std::size_t clusters = 0;
  for (std::size_t i = 0, c = 0; c < kp.costs.size(); i += kp.stride, ++c) {
    if (c == 0 || sliding[i] != sliding[i - kp.stride] + kp.stride) {
      meat += score * score;
      score = 0;
      ++clusters;
    }
    double r[2] = {0, 0}, j[2] = {0, 0};
    jac[0] = j;
    kp.costs[c]->Evaluate(p, r, jac);
    double rho[3], rr = 0, jj = 0, jr = 0;
    for (int d = 0; d < kp.dim; ++d) rr += r[d] * r[d], jj += j[d] * j[d], jr += j[d] * r[d];
    loss.Evaluate(rr, rho);
    bread += rho[1] * jj;
    score += rho[1] * jr;
  }
  meat += score * score;
  if (clusters < 2 || !(bread > 0)) return 0;
  return std::sqrt(meat * static_cast<double>(clusters) / static_cast<double>(clusters - 1)) / bread;
}

/// (F5): mu_kinetic over the sliding samples, Huber then Cauchy loss, with the larger of Ceres'
/// std and the cluster-robust one; the fitted curve for the plot.
void fit_kinetic(FrictionFitResult& out, const FrictionSignals& g, const std::vector<std::size_t>& sliding, double initial,
                 const FrictionFitOptions& opt) {
  const auto& v = *g.vy;
  double sflv = 0;
  for (std::size_t k : sliding) sflv += g.fl[k] * v[k] + g.vertical_force(k) * g.vert(k);
  out.sign = sflv >= 0 ? 1.0 : -1.0;
  double mu = initial, inv_sigma = 1.0;
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  KineticProblem kp(po);
  // Huber first, then a redescending Cauchy loss in sigma units: 20 N spikes get no weight.
  ceres::LossFunctionWrapper loss(new ceres::HuberLoss(opt.huber), ceres::TAKE_OWNERSHIP);
  add_sliding_residuals(kp, g, sliding, out.sign, opt, &inv_sigma, &loss, &mu);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.logging_type = ceres::SILENT;
  so.num_threads = opt.threads;
  stop_on_interrupt(&so);
  ceres::Solver::Summary sum;
  ceres::Solve(so, &kp.problem, &sum);
  inv_sigma = 1.0 / residual_scale(kp, &mu, inv_sigma, &out.residual_rms);  // whiten, then refine
  loss.Reset(new ceres::CauchyLoss(3.0), ceres::TAKE_OWNERSHIP);
  ceres::Solve(so, &kp.problem, &sum);
  residual_scale(kp, &mu, inv_sigma, &out.residual_rms);
  auto& e = out.mu_kinetic;
  e.value = mu;
  e.estimated = true;
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  co.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> pairs{{&mu, &mu}};
  double var = 0;
  if (cov.Compute(pairs, &kp.problem) && cov.GetCovarianceBlock(&mu, &mu, &var)) {
    e.std = std::sqrt(std::max(0.0, var));
  } else {
    out.warnings.push_back("the covariance of mu_kinetic could not be computed");
  }
  e.std = std::max(e.std, cluster_robust_std(kp, sliding, loss, &mu));  // the larger of the two
  e.lo = mu - 1.96 * e.std;
  e.hi = mu + 1.96 * e.std;
  e.note = "Huber fit over " + std::to_string(sliding.size()) + " sliding samples, sign smoothed by tanh(v/" +
           fmt(opt.sign_smoothing) + " m/s)";
  if (!(e.std <= 0.2 * mu)) {
    e.identifiable = false;
    e.note = "too few or too noisy sliding samples: std is " + fmt(100 * e.std / std::max(mu, 1e-12)) + " % of the value";
  }
  for (std::size_t i = 0; i < sliding.size(); i += std::max<std::size_t>(1, sliding.size() / 2000)) {
    const std::size_t k = sliding[i];
    if (!g.plane) out.curve.push_back({v[k], g.fl[k] / g.fn[k], out.sign * mu * std::tanh(v[k] / opt.sign_smoothing)});
    else
      out.curve.push_back({g.speed[k], (g.fl[k] * v[k] + g.vertical_force(k) * g.vert(k)) / (g.speed[k] * g.fn[k]),
                           out.sign * mu * std::tanh(g.speed[k] / opt.sign_smoothing)});
  }
}

}  // namespace

FrictionFitResult fit_friction(const logs::Log& log, const FitParameters& params, const FrictionFitOptions& opt) {
  FrictionFitResult out;
  out.mu_static.fixed = params[kMuStatic].fixed;
  out.mu_kinetic.fixed = params[kMuKinetic].fixed;
  const FrictionSignals g = friction_signals(log, opt);
  out.planar = !g.plane;
  double max_ratio = 0;  // the largest ratio the wall held (a lower bound of mu_static)
  for (const auto& s : log.segments)
    for (std::size_t k = s.begin; k < s.end; ++k)
      if (!g.vy || g.speed[k] <= opt.slip_threshold) max_ratio = std::max(max_ratio, g.rmed[k]);
  const auto fixed_or = [&](ParamEstimate& e, int p) {
    if (!params[p].fixed) return false;
    e.value = e.lo = e.hi = params[p].initial;
    e.note = "fixed";
    return true;
  };
  const auto lower_bound = [&](const std::string& why) {
    if (fixed_or(out.mu_static, kMuStatic)) return;
    out.mu_static.value = out.mu_static.lo = max_ratio;
    out.mu_static.hi = std::numeric_limits<double>::infinity();
    out.mu_static.identifiable = false;
    out.mu_static.lower_bound = true;
    out.mu_static.estimated = true;
    out.mu_static.note = why + ": mu_static >= " + fmt(max_ratio) + " (the largest |F_lat|/F_n the wall held)";
  };
  const auto kinetic_unknown = [&](const std::string& why) {
    if (fixed_or(out.mu_kinetic, kMuKinetic)) return;
    out.mu_kinetic.value = out.mu_kinetic.lo = out.mu_kinetic.hi = std::numeric_limits<double>::quiet_NaN();
    out.mu_kinetic.identifiable = false;
    out.mu_kinetic.note = why + ": mu_kinetic is not identifiable";
  };
  if (!g.vy) {
    lower_bound("no slip velocity column (ee_slip_velocity, or ee_slip_velocity_y and _z)");
    kinetic_unknown("no slip velocity column");
    return out;
  }
  SlideScan scan = scan_slides(log, g, opt);
  out.events = std::move(scan.events);
  out.slip_events = scan.peaks.size();
  out.sliding_samples = scan.sliding.size();
  if (g.plane && scan.peaks.size() >= 5) scan.peaks = without_misread_events(scan.peaks);
  if (scan.peaks.empty()) lower_bound("no slip event in the log");
  else if (!fixed_or(out.mu_static, kMuStatic))
    estimate_static(out.mu_static, scan.peaks, out.slip_events, scan.timing_sum, log, g, opt);
  if (scan.sliding.size() < 20) {
    kinetic_unknown(scan.sliding.empty() ? "no sliding samples" : "fewer than 20 sliding samples");
    return out;
  }
  if (fixed_or(out.mu_kinetic, kMuKinetic)) return out;
  fit_kinetic(out, g, scan.sliding, params[kMuKinetic].initial, opt);
  return out;
}

}  // namespace wallpush::fit
