// tests/fit/fit_test_util.hpp: temporary folders and small file writers for the fit suite.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "measured.hpp"
#include "wallpush/error.hpp"

namespace wallpush::logs {}     // the fit's and the logs' tests use both
namespace wallpush::sensors {}

namespace wallpush::fit {
using namespace wallpush::logs;     // the lab log the fit reads
using namespace wallpush::sensors;  // the simulator's lab logs
}  // namespace wallpush::fit

namespace wallpush::fit::test {

/// A fresh folder under the system temp dir, removed at the end of the test (`tag` tells apart
/// the folders of one test's worker threads).
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("wallpush-fit-" + std::string(info ? info->name() : "x") + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` to `name` and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

/// Runs f, expecting an InputError; returns it for checks of file, line and key.
template <class F>
InputError expect_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "none");
}

}  // namespace wallpush::fit::test

#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/logs/streams.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/sim2d/spring_plant.hpp"

namespace wallpush::fit::test {

/// The shipped identification scenario on the rigid plant.
inline std::string identification_scenario() { return std::string(WALLPUSH_SCENARIOS) + "/identification-rigid.yaml"; }

/// The four inertias of the rigid model, in the order of the tests' tables.
inline constexpr std::array<int, 4> kInertiaParams{kInertiaRoll, kInertiaPitch, kInertiaContactYaw, kInertiaContactPitch};

/// The truth of inertia parameter p: the scenario's vehicle (section 3 formulas or overrides), kg m^2.
inline double truth(const Scenario& s, int p) {
  const Inertias I = inertias(s.vehicle);
  return p == kInertiaRoll ? I.roll : p == kInertiaPitch ? I.pitch : p == kInertiaContactYaw ? I.contact_yaw : I.contact_pitch;
}

/// The fit options for a log the simulator wrote at its default integrator (euler): the filter
/// pair of inertia_fit.hpp D1. The default (zoh, D2: a real vehicle's) is off by half a sample
/// on such a log (roll -1.3 %, test_inertia_fit.cpp TheFilterPairMatchesThePlantsDiscretisation).
/// On the command line and in Python: --discretisation euler, discretisation="euler".
inline InertiaFitOptions euler_log_options() {
  InertiaFitOptions o;
  o.discretisation = Discretisation::euler;
  return o;
}

/// Parameter p's estimate in a fit result.
inline const ParamEstimate& at(const InertiaFitResult& r, int p) { return r.params[static_cast<std::size_t>(p)]; }

/// The factor by which start_away moves the k-th parameter of `seed`'s fit off the truth: 1.4
/// (40 % above) when k + seed is even, 0.65 (35 % below) when odd.
inline double start_factor(std::size_t k, int seed) { return (k + static_cast<std::size_t>(seed)) % 2 == 0 ? 1.4 : 0.65; }

/// A fit's starting values away from the truth: the model's defaults for the scenario's vehicle,
/// which are the truth of its simulated logs, with parameter which[k] scaled by
/// start_factor(k, seed), so every recovery and calibration fit has to move to the truth.
template <std::size_t N>
FitParameters start_away(const VehicleParams& v, FitModel model, const std::array<int, N>& which, int seed = 0) {
  FitParameters p = default_parameters(v, model);
  for (std::size_t k = 0; k < N; ++k) p[which[k]].initial *= start_factor(k, seed);
  return p;
}

/// Checks that a fit really starts from `start`: with no solver iterations (`fit(options)` with
/// max_iterations 0) it returns the starting value of each parameter of `which`.
template <std::size_t N, class Fit>
void expect_fit_starts_at(const FitParameters& start, const std::array<int, N>& which, Fit&& fit) {
  InertiaFitOptions none = euler_log_options();  // the simulator's logs; the start values do not depend on it
  none.max_iterations = 0;
  const InertiaFitResult r = fit(none);
  for (int i : which) EXPECT_DOUBLE_EQ(at(r, i).value, start[i].initial) << param_name(i);
}

/// Prints each parameter of `which` of a recovery fit (`label`: the table's first word(s)) beside
/// its truth (truth(s, p)), and checks it within `tolerance` relative of the truth and marked
/// identifiable.
template <std::size_t N>
void expect_recovered(const char* label, const InertiaFitResult& r, const Scenario& s, const std::array<int, N>& which,
                      double tolerance) {
  for (int i : which) {
    const double rel = at(r, i).value / truth(s, i) - 1;
    wallpush::test::record_measured(std::string(label) + " " + std::string(param_name(i)),
                                    "%s %s truth %.5f fit %.5f (%+.2f %%, %.2f std)", label,
                                    std::string(param_name(i)).c_str(), truth(s, i), at(r, i).value, 100 * rel,
                                    (at(r, i).value - truth(s, i)) / at(r, i).std);
    EXPECT_LT(std::abs(rel), tolerance) << param_name(i);
    EXPECT_TRUE(at(r, i).identifiable) << at(r, i).note;
  }
}

/// The shipped identification scenarios on the spring plant (inertias without slip; friction
/// from brake releases).
inline std::string spring_identification_scenario() { return std::string(WALLPUSH_SCENARIOS) + "/identification-spring.yaml"; }
inline std::string friction_identification_scenario() { return std::string(WALLPUSH_SCENARIOS) + "/identification-friction.yaml"; }
/// The released brake of identification-friction.yaml, and the accuracy the top README states
/// for its friction fit: above the worst error over the calibration experiment's 346 seeds
/// (test_fit_calibration.cpp), 0.0311 (mu_s) and 0.0017 (mu_k).
inline constexpr double kMuStaticTruth = 0.3, kMuKineticTruth = 0.2;
inline constexpr double kSpringMuStaticTolerance = 0.035, kSpringMuKineticTolerance = 0.002;

/// Runs a scenario on its plant (rigid or spring2d) with a lab-log sink and reads the log back
/// (a .csv name: canonical; .yaml: the three mapped streams).
inline Log simulate_lab_log(const TempDir& d, const std::string& scenario, const std::vector<std::string>& sets,
                            const SensorModel& model, const std::string& name = "log.csv", Scenario* out = nullptr) {
  Scenario s = load_scenario(scenario, sets);
  resolve_gains(s);
  LabLogSink lab(d.file(name), model, s.seed, nullptr);
  run_on_plant(s, &lab);
  lab.commit();
  if (out) *out = s;
  return name.ends_with(".csv") ? read_canonical_log(d.file(name)) : read_mapped_log(load_mapping(d.file(name)));
}

}  // namespace wallpush::fit::test

namespace wallpush::fit::test {

/// A force setpoint table for `--set setpoints.force=...`: steps drawn uniformly in [lo, hi] N,
/// held 1.5 to 3.5 s each, over `duration` s; the draws come from a fixed 64-bit LCG, so the
/// table is the same on every platform.
inline std::string force_steps(double lo, double hi, double duration, std::uint64_t seed = 20240612) {
  std::uint64_t state = seed;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return std::string(b);
  };
  double t = 0, f = 0.5 * (lo + hi);
  std::string s = "[[0, " + num(f) + "]";
  while (t < duration) {
    t += 1.5 + 2.0 * uniform();
    const double next = lo + (hi - lo) * uniform();
    s += ", [" + num(t) + ", " + num(f) + "], [" + num(t) + ", " + num(next) + "]";
    f = next;
  }
  return s + "]";
}

/// The identification scenario's overrides for the exact model's identification experiment:
/// the multibody plant pushing at 12 to 18 N (force steps around 15 N, where the report's and the
/// exact model differ most and where the servo angle's sine, with which I_yaw enters the arm-roll
/// equation, is largest), the altitude setpoint held (its steps make the exact plant's contact
/// pitch diverge at these forces), the contact-yaw steps kept, the disturbance at power_dbw dBW
/// per sample (the identification scenario's is 10; 0 is a quiet lab, sigma 1 rad/s^2).
inline std::vector<std::string> multibody_identification(double power_dbw) {
  return {"plant=multibody", "setpoints.force=" + force_steps(12, 18, 120), "setpoints.altitude=0",
          "disturbance.power_dbw=" + std::to_string(power_dbw)};
}

}  // namespace wallpush::fit::test
