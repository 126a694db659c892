// tests/fit/test_inertia_fit.cpp: the Ceres inertia fit on synthetic lab logs of the rigid
// plant (known truth), every fit started away from the truth (test::start_away): recovery, the
// closed-loop bias of plain equation error, identifiability, outliers, multi-stream logs. The
// calibration of the 95 % intervals: test_fit_calibration.cpp (ctest label `calibration`).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "fit_test_util.hpp"
#include "measured.hpp"
#include "wallpush/fit/fit_report.hpp"
#include "wallpush/fit/inertia_fit.hpp"

namespace wallpush::fit {
namespace {

using test::at;
using test::kInertiaParams;
using test::TempDir;
using test::truth;

/// The report model's defaults with the inertias 35 to 40 % off the truth (test::start_away).
FitParameters away(const Scenario& s) { return test::start_away(s.vehicle, FitModel::report, kInertiaParams); }

TEST(InertiaFit, RecoversInertiasWithin5PercentFromRealisticNoise) {
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), {}, SensorModel{}, "log.csv", &s);
  const FitParameters start = away(s);
  test::expect_fit_starts_at(start, kInertiaParams, [&](const InertiaFitOptions& o) { return fit_inertias(log, s.vehicle, start, o); });
  const InertiaFitResult r = fit_inertias(log, s.vehicle, start, test::euler_log_options());
  EXPECT_TRUE(r.converged) << r.solver_message;
  test::expect_recovered("recovery", r, s, kInertiaParams, 0.05);
  EXPECT_EQ(r.diagnostics.rank, 4);
  EXPECT_TRUE(r.diagnostics.flat_directions.empty());
}

/// The relative errors of the four inertias (kInertiaParams order) fitted with options `o` to a
/// log of the identification scenario with no sensor noise and a negligible disturbance (-60 dBW):
/// what is left is deterministic, the filter pair's discretisation error (inertia_fit.hpp D0-D2).
std::array<double, 4> noise_free_errors(const std::string& integrator, const InertiaFitOptions& o) {
  TempDir dir(integrator);
  Scenario s;
  SensorModel quiet;
  quiet.angle_noise = quiet.rate_noise = quiet.force_noise = quiet.position_noise = quiet.slip_velocity_noise = 0;
  const Log log = test::simulate_lab_log(dir, test::identification_scenario(),
                                         {"integrator=" + integrator, "disturbance.power_dbw=-60"}, quiet, "log.csv", &s);
  const InertiaFitResult r = fit_inertias(log, s.vehicle, away(s), o);
  EXPECT_TRUE(r.converged) << r.solver_message;
  EXPECT_EQ(r.discretisation, o.discretisation);  // what fit.json records
  std::array<double, 4> e{};
  for (std::size_t k = 0; k < 4; ++k) e[k] = at(r, kInertiaParams[k]).value / truth(s, kInertiaParams[k]) - 1;
  wallpush::test::record_measured(
      "noise-free " + integrator + " log, " + discretisation_name(o.discretisation) + " filter",
      "noise-free %s log, %s filter: roll %+.4f %%, pitch %+.4f %%, contact yaw %+.4f %%, contact pitch %+.4f %%",
      integrator.c_str(), discretisation_name(o.discretisation), 100 * e[0], 100 * e[1], 100 * e[2], 100 * e[3]);
  return e;
}

TEST(InertiaFit, TheFilterPairMatchesThePlantsDiscretisation) {
  // The independent truth: the scenario's inertias. Without noise the estimate's error is the
  // filter pair's alone. Measured: euler filter on the Euler log within 0.005 % (the zoh filter
  // -1.28, -0.34, -0.17, -1.18 %); zoh filter on the rk4 log 0.00, 0.00, +0.15, -0.03 % (the
  // euler filter +1.33, +0.34, +0.32, +1.17 %). The wrong filter's error is a quarter to half of
  // the realistic log's std (roll 2.9 %, contact pitch 4.7 %), a bias of every seed.
  // The default (nothing passed) is zoh, a real vehicle's: on the simulator's default Euler log
  // it gives that bias, downwards; the euler rows pass test::euler_log_options().
  const InertiaFitOptions by_default;
  ASSERT_EQ(by_default.discretisation, Discretisation::zoh);
  const auto euler = noise_free_errors("euler", test::euler_log_options());
  const auto euler_default = noise_free_errors("euler", by_default);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(std::abs(euler[k]), 2e-4) << param_name(kInertiaParams[k]);
  EXPECT_LT(euler_default[0], -0.01);  // roll
  EXPECT_LT(euler_default[3], -0.01);  // contact pitch
  const auto rk4_default = noise_free_errors("rk4", by_default);
  const auto rk4_euler = noise_free_errors("rk4", test::euler_log_options());
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(std::abs(rk4_default[k]), 3e-3) << param_name(kInertiaParams[k]);
  EXPECT_GT(rk4_euler[0], 0.01);
  EXPECT_GT(rk4_euler[3], 0.01);
}

TEST(InertiaFit, PlainEquationErrorIsBiasedInClosedLoopTheInstrumentedFitIsNot) {
  // The report's disturbance level (20 dBW per sample): the controller's reaction to it is
  // inside the filtered regressors.
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), {"disturbance.power_dbw=20", "seed=3"},
                                         SensorModel{}, "log.csv", &s);
  const InertiaFitResult r = fit_inertias(log, s.vehicle, away(s), test::euler_log_options());
  const std::array<double, 4> ee = fit_equation_error(log, s.vehicle, test::euler_log_options());
  for (std::size_t k = 0; k < 4; ++k) {
    const int p = kInertiaParams[k];
    wallpush::test::record_measured(
        "bias " + std::string(param_name(p)), "bias %s equation error %+.1f %%, instrumented %+.1f %% (%.2f std)",
        std::string(param_name(p)).c_str(), 100 * (ee[k] / truth(s, p) - 1), 100 * (at(r, p).value / truth(s, p) - 1),
        (at(r, p).value - truth(s, p)) / at(r, p).std);
    EXPECT_LT(std::abs(at(r, p).value - truth(s, p)), 3 * at(r, p).std) << param_name(p);
  }
  // Equation error: contact pitch and roll are pulled far off, upwards (seeds 1 to 6 measured:
  // contact pitch +50 to +68 %, roll +12.0 to +14.7 %, while the instrumented fit stays within
  // 2.3 of its std), by more than twice the instrumented fit's std.
  EXPECT_GT(ee[3] / truth(s, kInertiaContactPitch) - 1, 0.2);
  EXPECT_GT(ee[0] / truth(s, kInertiaRoll) - 1, 0.08);
  EXPECT_GT(ee[0] - truth(s, kInertiaRoll), 2 * at(r, kInertiaRoll).std);
}

TEST(InertiaFit, NoYawExcitationFlagsTheContactYawInertia) {
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(
      d, test::identification_scenario(),
      {"setpoints.contact_yaw=0", "disturbance.axes=[contact_pitch, pitch]", "duration=40"}, SensorModel{}, "log.csv", &s);
  const InertiaFitResult r = fit_inertias(log, s.vehicle, away(s), test::euler_log_options());
  EXPECT_FALSE(at(r, kInertiaContactYaw).identifiable);
  EXPECT_FALSE(at(r, kInertiaContactYaw).note.empty());
  EXPECT_TRUE(at(r, kInertiaContactPitch).identifiable) << at(r, kInertiaContactPitch).note;
  EXPECT_TRUE(at(r, kInertiaPitch).identifiable) << at(r, kInertiaPitch).note;
}

TEST(InertiaFit, AScaleFactorThatTradesOffAgainstAnInertiaIsFlagged) {
  // Eq. 15, I_phi phi'' = s_roll tau_roll,log, determines only the ratio s_roll / I_phi; eq. 8
  // (-S_theta s_roll tau_roll among larger terms) separates them only weakly: the two are
  // correlated above 0.95 and both are flagged, with the reason (so is I_Psi, which eq. 8 ties
  // to s_roll); pitch and contact pitch, which s_roll does not enter, are not.
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), {"duration=40"}, SensorModel{}, "log.csv", &s);
  FitParameters p = away(s);
  p[kTorqueRollScale].fixed = false;
  const InertiaFitResult r = fit_inertias(log, s.vehicle, p, test::euler_log_options());
  for (int i : {kInertiaRoll, kTorqueRollScale}) {
    EXPECT_FALSE(at(r, i).identifiable) << param_name(i);
    EXPECT_NE(at(r, i).note.find("trades off against"), std::string::npos) << at(r, i).note;
  }
  bool listed = false;
  for (const auto& pair : r.diagnostics.correlated_pairs)
    listed |= pair.find("inertia_roll") != std::string::npos && pair.find("torque_roll_scale") != std::string::npos;
  EXPECT_TRUE(listed);
  EXPECT_TRUE(at(r, kInertiaPitch).identifiable) << at(r, kInertiaPitch).note;
  EXPECT_TRUE(at(r, kInertiaContactPitch).identifiable) << at(r, kInertiaContactPitch).note;
  // Fixing the scale again makes the roll inertia identifiable.
  const InertiaFitResult fixed = fit_inertias(log, s.vehicle, away(s), test::euler_log_options());
  EXPECT_TRUE(at(fixed, kInertiaRoll).identifiable) << at(fixed, kInertiaRoll).note;
}

TEST(InertiaFit, ForceOutliersMoveTheEstimatesLessThanTheirStd) {
  // With the thrust scale free the force equation is in the fit; 1 % spikes of 20 N.
  SensorModel clean, spiky;
  spiky.outlier_fraction = 0.01;
  TempDir d;
  Scenario s;
  const Log a = test::simulate_lab_log(d, test::identification_scenario(), {"duration=60"}, clean, "a.csv", &s);
  const Log b = test::simulate_lab_log(d, test::identification_scenario(), {"duration=60"}, spiky, "b.csv", &s);
  FitParameters p = away(s);
  p[kThrustScale].fixed = false;
  const InertiaFitOptions euler = test::euler_log_options();
  const InertiaFitResult ra = fit_inertias(a, s.vehicle, p, euler), rb = fit_inertias(b, s.vehicle, p, euler);
  for (int i : {kInertiaRoll, kInertiaPitch, kInertiaContactYaw, kInertiaContactPitch, kThrustScale}) {
    wallpush::test::record_measured("outliers " + std::string(param_name(i)),
                                    "outliers %s clean %.5f spiky %.5f std %.5f", std::string(param_name(i)).c_str(),
                                    at(ra, i).value, at(rb, i).value, at(ra, i).std);
    EXPECT_LT(std::abs(at(ra, i).value - at(rb, i).value), at(ra, i).std) << param_name(i);
  }
  EXPECT_NEAR(at(ra, kThrustScale).value, 1.0, 0.01);
}

TEST(InertiaFit, ThreeStreamsWithKnownClockOffsetsFitTheSameValues) {
  SensorModel m;
  m.mocap.clock_offset = 0.013;
  m.fc.clock_offset = -0.0071;
  TempDir d;
  Scenario s;
  const Log one = test::simulate_lab_log(d, test::identification_scenario(), {}, m, "one.csv", &s);
  m.sensor = {1000, 0.002};
  m.mocap.rate = 200;
  m.fc.rate = 100;
  const Log three = test::simulate_lab_log(d, test::identification_scenario(), {}, m, "three.yaml", &s);
  EXPECT_EQ(three.segments.size(), 1u);
  const InertiaFitResult a = fit_inertias(one, s.vehicle, away(s), test::euler_log_options());
  const InertiaFitResult b = fit_inertias(three, s.vehicle, away(s), test::euler_log_options());
  for (int i : kInertiaParams) {
    wallpush::test::record_measured("streams " + std::string(param_name(i)),
                                    "streams %s one file %.5f three streams %.5f (std %.5f)",
                                    std::string(param_name(i)).c_str(), at(a, i).value, at(b, i).value, at(b, i).std);
    EXPECT_LT(std::abs(at(a, i).value - at(b, i).value), at(a, i).std + at(b, i).std) << param_name(i);
  }
}

TEST(InertiaFit, EstimatedClockOffsetOfTheSensorStream) {
  SensorModel m;
  m.sensor = {1000, 0.0237};
  m.mocap.rate = 200;
  m.fc.rate = 100;
  m.estimate_offset = true;
  TempDir d;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), {"duration=40"}, m, "log.yaml");
  bool found = false;
  for (const auto& w : log.warnings) {
    const auto pos = w.find("cross-correlation: ");
    if (pos == std::string::npos) continue;
    found = true;
    EXPECT_NEAR(std::stod(w.substr(pos + 19)), 0.0237, 0.002) << w;
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace wallpush::fit
