// tests/fit/test_fit_calibration.cpp: do the fits' 95 % intervals contain the truth 95 % of the
// time? (ctest label `calibration`, binary test_fit_calibration; left out of the sanitizer
// presets for its run time.) Each experiment fits kSeeds logs, seeds 1 to kSeeds, every fit
// started away from the truth (test::start_away), and counts per parameter the intervals that
// contain the truth. The logs: the rigid plant (the fitted model's own, the weakest check), the
// spring plant (Box2D, another model than the fitted one) for the inertias and for the friction,
// the multibody plant (the exact model, fitted with itself and with the report's model), and the
// synthetic stick-slip logs of the friction estimator's unit tests.
//
// Power (X, the hits of one parameter, is Binomial(N, coverage) over the seed draw):
//   N = kSeeds = 346 seeds, pass when X >= c = kHits = 319 (92.2 %);
//   coverage 0.95 (calibrated):  P(pass) = P(X >= 319 | 346, 0.95) = 0.99086
//   coverage 0.90 (too narrow):  P(fail) = P(X <  319 | 346, 0.90) = 0.90143
//   (coverage 0.93: P(pass) = 0.760; 0.92: 0.497.) 346 is the smallest N for which some c
//   passes 0.95 with probability >= 0.99 and fails 0.90 with probability >= 0.9 (computed once
//   with scipy.stats.binom; CalibrationPlan recomputes all of it from binomial_at_least, so these
//   figures cannot go stale). Each parameter is checked on its own; the four of one experiment
//   all pass with probability >= 1 - 4 x 0.0091 = 0.963 when calibrated. The seeds are fixed, so
//   a run's outcome is reproducible (no flaky retries): the probabilities are over the seed set.
//   Why the intervals are built as they are: the comment above expect_calibrated.
// Run time (Release, user CPU per seed): rigid 0.36 s, spring
// inertias 0.75 s, spring friction 0.19 s, multibody (two fits) 0.76 s, synthetic 0.01 s: about
// 12 CPU minutes for the label, the experiments are separate ctest tests (ctest -j2 runs them side
// by side).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "fit_test_util.hpp"
#include "measured.hpp"
#include "stick_slip_log.hpp"
#include "wallpush/fit/friction_fit.hpp"
#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/fit/multibody_fit.hpp"

namespace wallpush::fit {
namespace {

using test::at;
using test::kInertiaParams;
using test::TempDir;
using test::truth;

/// Seeds per experiment and the hits a parameter needs (power in the file header).
constexpr int kSeeds = 346, kHits = 319;

/// P(X >= c) for X ~ Binomial(n, p), 0 < p < 1, summed from the log-pmf
///   log P(X = k) = lgamma(n+1) - lgamma(k+1) - lgamma(n-k+1) + k log p + (n-k) log(1-p).   (B1)
double binomial_at_least(int c, int n, double p) {
  double sum = 0;
  for (int k = std::max(c, 0); k <= n; ++k)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                    (n - k) * std::log1p(-p));
  return sum;
}

/// The smallest hit count that a parameter of coverage `level` reaches with probability >= 0.99 in n seeds.
int threshold(int n, double level = 0.95) {
  int c = n;
  while (c > 0 && binomial_at_least(c, n, level) < 0.99) --c;
  return c;
}

TEST(CalibrationPlan, TheStatedPowerIsTheBinomialTail) {
  // (B1) against independent values (scipy.stats.binom.sf): a 17-of-20 criterion and
  // the plan of the file header.
  EXPECT_NEAR(binomial_at_least(17, 20, 0.95), 0.984098, 1e-6);
  EXPECT_NEAR(binomial_at_least(17, 20, 0.85), 0.647725, 1e-6);
  EXPECT_NEAR(binomial_at_least(kHits, kSeeds, 0.95), 0.990864, 1e-6);
  EXPECT_NEAR(1 - binomial_at_least(kHits, kSeeds, 0.90), 0.901431, 1e-6);
  EXPECT_NEAR(binomial_at_least(kHits, kSeeds, 0.93), 0.760228, 1e-6);
  EXPECT_NEAR(binomial_at_least(0, kSeeds, 0.95), 1.0, 1e-12);
  // c is the loosest threshold with P(pass | 0.95) >= 0.99, and kSeeds the fewest seeds whose
  // threshold fails 0.90 with probability >= 0.9.
  EXPECT_EQ(threshold(kSeeds), kHits);
  EXPECT_GE(1 - binomial_at_least(threshold(kSeeds), kSeeds, 0.90), 0.9);
  for (int n = 20; n < kSeeds; ++n) EXPECT_LT(1 - binomial_at_least(threshold(n), n, 0.90), 0.9) << n;
}

/// Why the intervals are built as they are:
/// 1. The filter pair follows the plants' explicit Euler (inertia_fit.hpp D0-D2): a pair that
///    takes the log for a continuous plant with held accelerations is off by half a sample and
///    biases the rigid plant's estimates low.
/// 2. The intervals are Student's t with the effective degrees of freedom and the std at least
///    the block jackknife's (gmm.hpp T1-T3, J1-J2): the excitation comes in bursts (setpoint
///    steps), so a parameter's information sits in a few dozen of the 120 blocks, its variance
///    estimate has that few degrees of freedom and the blocks that carry it have leverage; with
///    -+ 1.96 std the intervals under-cover, with or without sensor noise.
/// 3. The exact model on the multibody plant (32 moments for 3 inertias, 120 blocks) takes the
///    jackknife that re-runs the two steps without each block (gmm.hpp J1): the two-step GMM's
///    weight S^-1 from 120 blocks of 32 moments is noisy and moves the estimate, which the usual
///    covariance ignores; the jackknife variance is biased upwards (Efron and Stein 1981), so
///    these intervals are conservative.
/// Each experiment records its coverage and errors (record_measured: the test's JUnit XML,
/// docs/testing.md); docs/validation.md and fit/README.md list them.
/// Records and checks one parameter's coverage (95 %).
void expect_calibrated(const std::string& what, int hits) {
  wallpush::test::record_measured("coverage " + what, "calibration %s %3d / %d intervals contain the truth (%.1f %%)",
                                  what.c_str(), hits, kSeeds, 100.0 * hits / kSeeds);
  EXPECT_GE(hits, kHits) << what;
}

/// A seed's overrides, then `extra`.
std::vector<std::string> seeded(int seed, std::vector<std::string> extra = {}) {
  extra.push_back("seed=" + std::to_string(seed));
  return extra;
}

/// One parameter's errors over the seeds: the bias and the dispersion against the reported std.
struct ErrorTally {
  double sum = 0, sum2 = 0, std_sum = 0;
  int n = 0;
  void add(double value, double std, double truth) {
    const double e = value / truth - 1;
    sum += e, sum2 += e * e, std_sum += std / truth, ++n;
  }
  /// "mean error -0.73 % = -0.15 sd; sd 4.77 % = 1.04 x the mean reported std 4.59 %".
  void record(const std::string& key) const {
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))), rstd = std_sum / n;
    wallpush::test::record_measured(key,
                                    "mean error %+.2f %% = %+.2f sd; sd %.2f %% = %.2f x the mean reported std %.2f %%",
                                    100 * mean, mean / sd, 100 * sd, sd / rstd, 100 * rstd);
  }
};

/// The report's model on a scenario's inertia-identification logs: the four inertias' coverage.
void report_model_calibration(const std::string& scenario, const std::string& plant) {
  std::array<int, 4> hits{};
  std::array<ErrorTally, 4> errors{};
  int unconverged = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    TempDir d;
    Scenario s;
    const Log log = test::simulate_lab_log(d, scenario, seeded(seed), SensorModel{}, "log.csv", &s);
    const InertiaFitResult r = fit_inertias(log, s.vehicle, test::start_away(s.vehicle, FitModel::report, kInertiaParams, seed), test::euler_log_options());
    unconverged += !r.converged;
    for (std::size_t k = 0; k < 4; ++k) {
      const auto& e = at(r, kInertiaParams[k]);
      hits[k] += e.lo <= truth(s, kInertiaParams[k]) && truth(s, kInertiaParams[k]) <= e.hi;
      errors[k].add(e.value, e.std, truth(s, kInertiaParams[k]));
    }
  }
  EXPECT_EQ(unconverged, 0);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::string what = plant + " " + std::string(param_name(kInertiaParams[k]));
    expect_calibrated(what, hits[k]);
    errors[k].record("errors " + what);
  }
}

TEST(Calibration, RigidPlantInertias) { report_model_calibration(test::identification_scenario(), "rigid"); }

TEST(Calibration, SpringPlantInertias) { report_model_calibration(test::spring_identification_scenario(), "spring"); }

/// One friction experiment's tally over the seeds: coverage, worst and mean error of each coefficient.
struct FrictionTally {
  double mu_s, mu_k;  ///< the truth
  int hits_s = 0, hits_k = 0;
  double worst_s = 0, worst_k = 0, mean_s = 0, mean_k = 0;
  void add(const FrictionFitResult& f) {
    mean_s += (f.mu_static.value - mu_s) / kSeeds;
    mean_k += (f.mu_kinetic.value - mu_k) / kSeeds;
    worst_s = std::max(worst_s, std::abs(f.mu_static.value - mu_s));
    worst_k = std::max(worst_k, std::abs(f.mu_kinetic.value - mu_k));
    hits_s += f.mu_static.lo <= mu_s && mu_s <= f.mu_static.hi;
    hits_k += f.mu_kinetic.lo <= mu_k && mu_k <= f.mu_kinetic.hi;
  }
  /// Records the figures and checks the worst errors against the tolerances and the coverage.
  void check(const std::string& what, double tolerance_s, double tolerance_k) const {
    wallpush::test::record_measured(
        "friction " + what,
        "%s friction over %d seeds: mu_static worst error %.4f (mean %+.4f), mu_kinetic %.4f (mean %+.4f)",
        what.c_str(), kSeeds, worst_s, mean_s, worst_k, mean_k);
    EXPECT_LE(worst_s, tolerance_s) << what;
    EXPECT_LE(worst_k, tolerance_k) << what;
    expect_calibrated(what + " mu_static", hits_s);
    expect_calibrated(what + " mu_kinetic", hits_k);
  }
};

TEST(Calibration, SpringPlantFrictionAndItsWorstError) {
  // identification-friction.yaml (five brake releases, released mu_s 0.3, mu_k 0.2); mu_kinetic
  // starts at the default 0.6. The worst error over the seeds against the READMEs' figures.
  FrictionTally tally{test::kMuStaticTruth, test::kMuKineticTruth};
  for (int seed = 1; seed <= kSeeds; ++seed) {
    TempDir d;
    Scenario s;
    const Log log =
        test::simulate_lab_log(d, test::friction_identification_scenario(), seeded(seed), SensorModel{}, "log.csv", &s);
    const FrictionFitResult f = fit_friction(log, default_parameters(s.vehicle));
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GE(f.slip_events, 10u);  // five releases, stick-slip in each
    EXPECT_TRUE(f.mu_static.identifiable && f.mu_kinetic.identifiable) << f.mu_static.note << "; " << f.mu_kinetic.note;
    tally.add(f);
  }
  tally.check("spring", test::kSpringMuStaticTolerance, test::kSpringMuKineticTolerance);
}

TEST(Calibration, SyntheticStickSlipFriction) {
  // The unit tests' synthetic logs (mu_s 0.7, mu_k 0.5, 12 cycles), mu_kinetic started at 0.7.
  FrictionTally tally{0.7, 0.5};
  for (int seed = 1; seed <= kSeeds; ++seed)
    tally.add(fit_friction(test::stick_slip_log(0.7, 0.5, 12, 100 + seed), test::stick_slip_start()));
  tally.check("synthetic", test::kSyntheticMuStaticTolerance, test::kSyntheticMuKineticTolerance);
}

TEST(Calibration, MultibodyPlantExactModelAndTheReportsModelsBias) {
  // The exact model's identification experiment (fit_test_util.hpp, quiet lab, realistic sensor
  // noise) on the multibody plant: the exact model's coverage and its J test's size (at 1 %: at
  // most 8 rejections in 346, P = 0.9911 when the size is 1 %); the same logs fitted with the
  // report's model: the J test's power (at least 338 rejections: P = 0.991 when the power is 99 %,
  // 0.009 when it is 95 %) and the report's bias per parameter (the mean relative error over the
  // seeds).
  constexpr std::array<int, 3> kBody{kInertiaRoll, kInertiaPitch, kInertiaYaw};
  const auto body_truth = [](const Scenario& s, int p) { return p == kInertiaYaw ? inertias(s.vehicle).yaw : truth(s, p); };
  std::array<int, 3> hits{};
  int mb_rejected = 0, report_rejected = 0, unconverged = 0;
  std::array<double, 4> bias{};                // report's model, mean relative error
  std::array<ErrorTally, 3> mb_errors{};       // exact model: relative errors and stds
  double smallest_mb_p = 1, largest_report_p = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    TempDir d;
    Scenario s;
    const Log log = test::simulate_lab_log(d, test::identification_scenario(), seeded(seed, test::multibody_identification(0)),
                                           SensorModel{}, "log.csv", &s);
    const InertiaFitResult r = fit_multibody_inertias(log, s.vehicle, test::start_away(s.vehicle, FitModel::multibody, kBody, seed), test::euler_log_options());
    unconverged += !r.converged;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& e = at(r, kBody[k]);
      const double t = body_truth(s, kBody[k]);
      hits[k] += e.lo <= t && t <= e.hi;
      mb_errors[k].add(e.value, e.std, t);
    }
    mb_rejected += r.specification.rejected;
    smallest_mb_p = std::min(smallest_mb_p, r.specification.p_value);
    const InertiaFitResult rr = fit_inertias(log, s.vehicle, test::start_away(s.vehicle, FitModel::report, kInertiaParams, seed), test::euler_log_options());
    report_rejected += rr.specification.rejected;
    largest_report_p = std::max(largest_report_p, rr.specification.p_value);
    for (std::size_t k = 0; k < 4; ++k) bias[k] += (at(rr, kInertiaParams[k]).value / truth(s, kInertiaParams[k]) - 1) / kSeeds;
  }
  EXPECT_EQ(unconverged, 0);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string what = "multibody " + std::string(param_name(kBody[k]));
    expect_calibrated(what, hits[k]);
    mb_errors[k].record("errors " + what);
  }
  wallpush::test::record_measured(
      "J test",
      "J test at 1 %%: exact model rejected on %d / %d of its own logs (smallest p %.2g), report's model on %d / %d "
      "(largest p %.2g)",
      mb_rejected, kSeeds, smallest_mb_p, report_rejected, kSeeds, largest_report_p);
  EXPECT_LE(mb_rejected, 8);
  EXPECT_GE(report_rejected, 338);
  for (std::size_t k = 0; k < 4; ++k)
    wallpush::test::record_measured("report's model bias " + std::string(param_name(kInertiaParams[k])),
                                    "report's model on the exact plant, mean over %d seeds: %s %+.1f %%", kSeeds,
                                    std::string(param_name(kInertiaParams[k])).c_str(), 100 * bias[k]);
  // The report's model absorbs what it misses into its inertias: roll, contact yaw and contact
  // pitch come out far above the truth (the means recorded above; fit/README.md lists them).
  EXPECT_GT(bias[0], 0.10);  // inertia_roll
  EXPECT_GT(bias[2], 0.50);  // inertia_contact_yaw
  EXPECT_GT(bias[3], 0.30);  // inertia_contact_pitch
}

TEST(Calibration, Spring3dFrictionInTheWallPlane) {
  // identification-friction-3d.yaml: spring3d, eight brake releases with
  // break-away sideways and diagonally (released mu_s 0.3, mu_k 0.25); the fit knows only
  // Coulomb's law in the plane (friction_fit.hpp F1-F5), the log comes from spring3d's hybrid
  // multibody plant. mu_kinetic starts at the default 0.6. Both within 0.02 on every
  // seed and calibrated by the rule of the file header (power there). mu_static is read at the
  // onset (F4b) with misread events left out (F4c): the peak before the late detection of a slide
  // in the plane, the planar rule, reads it low and under-covers.
  const std::string scenario = std::string(WALLPUSH_SCENARIOS) + "/identification-friction-3d.yaml";
  FrictionTally tally{0.3, 0.25};
  double lo_dir = 10, hi_dir = -10;  // the first-slip directions seen, rad
  for (int seed = 1; seed <= kSeeds; ++seed) {
    TempDir d;
    Scenario s;
    const Log log = test::simulate_lab_log(d, scenario, seeded(seed), SensorModel{}, "log.csv", &s);
    const FrictionFitResult f = fit_friction(log, default_parameters(s.vehicle));
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_FALSE(f.planar);
    EXPECT_GE(f.slip_events, 6u);  // eight releases, one break-away each
    EXPECT_TRUE(f.mu_static.identifiable && f.mu_kinetic.identifiable) << f.mu_static.note << "; " << f.mu_kinetic.note;
    for (const auto& e : f.events) lo_dir = std::min(lo_dir, e.direction), hi_dir = std::max(hi_dir, e.direction);
    tally.add(f);
  }
  wallpush::test::record_measured("spring3d first-slip directions",
                                  "spring3d first-slip directions from %.2f to %.2f rad", lo_dir, hi_dir);
  wallpush::test::record_measured(
      "friction spring3d",
      "spring3d friction over %d seeds: mu_static worst error %.4f (mean %+.4f), mu_kinetic %.4f (mean %+.4f)", kSeeds,
      tally.worst_s, tally.mean_s, tally.worst_k, tally.mean_k);
  EXPECT_LE(tally.worst_k, 0.02);
  expect_calibrated("spring3d mu_kinetic", tally.hits_k);
  EXPECT_LE(tally.worst_s, 0.02);
  expect_calibrated("spring3d mu_static", tally.hits_s);
}

}  // namespace
}  // namespace wallpush::fit
