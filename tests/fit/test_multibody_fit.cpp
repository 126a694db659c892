// tests/fit/test_multibody_fit.cpp: identification with the exact (multibody) model: the
// angle-to-coordinate inverse and Kane's terms against the model, recovery on logs
// of the multibody plant from a start away from the truth, the J test that flags the report's
// model on those logs (and the exact model on the rigid plant's logs), the CLI. The calibration
// of the intervals on the multibody plant's logs and the report's model's bias over many seeds:
// test_fit_calibration.cpp (ctest label `calibration`).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "fit_test_util.hpp"
#include "measured.hpp"
#include "wallpush/fit/fit_report.hpp"
#include "wallpush/fit/multibody_fit.hpp"
#include "wallpush/multibody/multibody_coordinates.hpp"
#include "wallpush/multibody/multibody_plant.hpp"

namespace wallpush::fit {
namespace {

using test::at;
using test::TempDir;
namespace mb = wallpush::multibody;

/// The exact model's inertias, in the order of the tables below.
constexpr std::array<int, 3> kBodyInertias{kInertiaRoll, kInertiaPitch, kInertiaYaw};

/// The truth of a body inertia or of a report-model inertia (section 3 of the scenario's vehicle), kg m^2.
double body_truth(const Scenario& s, int p) {
  const Inertias I = inertias(s.vehicle);
  return p == kInertiaYaw ? I.yaw : test::truth(s, p);
}

TEST(MultibodyFit, CoordinatesInvertTheEulerAngles) {
  // (C1)-(C3) against the model's own (M1) and (M10): every pushing attitude of a grid (contact
  // yaw and pitch to +-0.4 rad, arm roll to +-0.3 rad, servo angle 0 to 1.2 rad) comes back.
  double worst = 0;
  for (double Psi : {-0.4, 0.0, 0.25})
    for (double Theta : {-0.4, -0.1, 0.2, 0.4})
      for (double rho : {-0.3, -0.05, 0.0, 0.1, 0.3})
        for (double s : {0.0, 0.3, 0.7, 1.2}) {
          const std::array<double, 8> x{Psi, 0, Theta, 0, rho, 0, s, 0};
          const auto k = mb::multibody_kinematics<double>(x, 0.5);
          const auto e = mb::euler_zyx(k.R, k.w);
          mb::MultibodyCoordinates<double> c{};
          ASSERT_TRUE(mb::multibody_coordinates(Psi, Theta, e.roll, e.pitch, &c));
          worst = std::max({worst, std::abs(c.arm_roll - rho), std::abs(c.servo_angle - s),
                            std::abs(std::remainder(c.yaw - e.yaw, 2 * std::numbers::pi))});
        }
  EXPECT_LT(worst, 1e-12);
  // At zero roll: no arm roll, the servo angle is pitch - contact pitch.
  mb::MultibodyCoordinates<double> c{};
  ASSERT_TRUE(mb::multibody_coordinates(0.1, 0.2, 0.0, 0.7, &c));
  EXPECT_NEAR(c.arm_roll, 0.0, 1e-15);
  EXPECT_NEAR(c.servo_angle, 0.5, 1e-15);
}

TEST(MultibodyFit, KaneTermsAreTheModelsEquationsLinearInTheInertias) {
  const VehicleParams v;
  const mb::MultibodyCoefficients<double> c0 = mb::multibody_coefficients(v);
  mb::MultibodyCoefficients<double> c1 = c0;  // other inertias, to check the affine expansion
  c1.inertia_roll *= 1.7;
  c1.inertia_pitch *= 0.6;
  c1.inertia_yaw *= 1.3;
  const double I1[3] = {c1.inertia_roll, c1.inertia_pitch, c1.inertia_yaw};
  const std::array<double, 8> x{0.12, 0.3, 0.15, -0.2, 0.08, 0.9, 0.45, -0.6};
  const double u[4] = {19.0, 0.05, -0.03, 0.02};
  const auto k = mb::multibody_kinematics<double>(x, c0.contact_distance);
  const std::array<double, 4> qdot{x[1], x[3], x[5], x[7]};
  // (K1) against the kinetic energy: q'^T M q' = m |p'|^2 + sum_j I_j (R^T w)_j^2.
  const KaneTerms t = kane_terms(x, qdot, u[0], u[1], u[2], u[3], c0);
  double qMq = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    double Mq = t.inertial[0][i];
    for (std::size_t j = 0; j < 3; ++j) Mq += I1[j] * t.inertial[j + 1][i];
    qMq += qdot[i] * Mq;
  }
  const auto wb = mb::mul_transposed(k.R, k.w);
  const double energy2 = c0.mass * mb::dot(k.v, k.v) + I1[0] * wb[0] * wb[0] + I1[1] * wb[1] * wb[1] + I1[2] * wb[2] * wb[2];
  EXPECT_NEAR(qMq, energy2, 1e-12 * energy2);
  // (K2): with the model's own accelerations at I1, M(q, I1) q'' - f(q, q', u, I1) = 0 from the
  // pieces expanded at I0 (exact only if f is affine in I and M is the model's mass matrix).
  const auto k1 = mb::multibody_kinematics<double>(x, c1.contact_distance);
  const auto a1 = mb::multibody_accelerations<double>(x, u[0], u[1], u[2], u[3], c1, k1);
  const KaneTerms t1 = kane_terms(x, a1.qdd, u[0], u[1], u[2], u[3], c0);
  for (std::size_t i = 0; i < 4; ++i) {
    double r = t1.inertial[0][i] - t1.applied[0][i], scale = std::abs(t1.applied[0][i]);
    for (std::size_t j = 0; j < 3; ++j) {
      r += I1[j] * (t1.inertial[j + 1][i] - t1.applied[j + 1][i]);
      scale += std::abs(I1[j] * t1.applied[j + 1][i]);
    }
    EXPECT_NEAR(r, 0.0, 1e-12 * scale) << "coordinate " << i;
  }
}

/// The exact model's defaults with the inertias 35 to 40 % off the truth (test::start_away).
FitParameters away(const Scenario& s, int seed = 0) {
  return test::start_away(s.vehicle, FitModel::multibody, kBodyInertias, seed);
}
/// The report model's, likewise.
FitParameters report_away(const Scenario& s, int seed = 0) {
  return test::start_away(s.vehicle, FitModel::report, test::kInertiaParams, seed);
}

TEST(MultibodyFit, RecoversInertiasWithin5PercentFromRealisticNoise) {
  // The exact model's identification experiment (fit_test_util.hpp) in a quiet lab (0 dBW), the
  // realistic sensor noise of SensorModel's defaults. Measured: roll -0.7 %, pitch +2.3 %, yaw
  // -0.7 % (0.7, 1.5 and 0.3 of their std of 1.0, 1.6 and 2.4 %), J below its 1 % level.
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), test::multibody_identification(0),
                                         SensorModel{}, "log.csv", &s);
  const FitParameters start = away(s);
  test::expect_fit_starts_at(start, kBodyInertias,
                             [&](const InertiaFitOptions& o) { return fit_multibody_inertias(log, s.vehicle, start, o); });
  const InertiaFitResult r = fit_multibody_inertias(log, s.vehicle, start, test::euler_log_options());
  EXPECT_TRUE(r.converged) << r.solver_message;
  EXPECT_EQ(r.model, FitModel::multibody);
  for (int i : kBodyInertias) {
    const double truth = body_truth(s, i), rel = at(r, i).value / truth - 1;
    wallpush::test::record_measured("multibody recovery " + std::string(param_name(i)),
                                    "multibody recovery %s truth %.5f fit %.5f (%+.2f %%, %.2f std, std %.2f %%)",
                                    std::string(param_name(i)).c_str(), truth, at(r, i).value, 100 * rel,
                                    (at(r, i).value - truth) / at(r, i).std, 100 * at(r, i).std / truth);
    EXPECT_LT(std::abs(rel), 0.05) << param_name(i);
    EXPECT_TRUE(at(r, i).identifiable) << at(r, i).note;
  }
  EXPECT_EQ(r.diagnostics.rank, 3);
  EXPECT_TRUE(r.specification.computed);
  EXPECT_EQ(r.specification.moments, 32);
  EXPECT_EQ(r.specification.df, 29);
  EXPECT_FALSE(r.specification.rejected) << r.specification.statistic;
  for (const char* eq : {"M7_contact_yaw", "M7_contact_pitch", "M7_arm_roll", "M7_servo_angle"})
    EXPECT_TRUE(r.residual_rms.count(eq)) << eq;
}

TEST(MultibodyFit, TheEstimateDoesNotDependOnTheStartingInertias) {
  // The instruments (K5) are re-evaluated at the estimate until it settles: starts from 0.5 to 2
  // times the truth give one estimate.
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), test::multibody_identification(0),
                                         SensorModel{}, "log.csv", &s);
  std::array<double, 3> first{};
  for (double factor : {1.0, 0.5, 2.0}) {
    FitParameters p = default_parameters(s.vehicle, FitModel::multibody);
    for (int i : kBodyInertias) p[i].initial *= factor;
    const InertiaFitResult r = fit_multibody_inertias(log, s.vehicle, p, test::euler_log_options());
    EXPECT_TRUE(r.converged) << r.solver_message;
    for (std::size_t k = 0; k < 3; ++k) {
      if (factor == 1.0) first[k] = at(r, kBodyInertias[k]).value;
      EXPECT_NEAR(at(r, kBodyInertias[k]).value / first[k], 1.0, 1e-4) << param_name(kBodyInertias[k]) << " from x" << factor;
    }
  }
}

TEST(MultibodyFit, ReportsModelOnTheExactPlantIsFlaggedInFitJson) {
  // One log of the exact plant at 12-18 N with the identification scenario's 10 dBW: the report's
  // model's inertias are off by many of their std, the J test rejects it and fit.json says so;
  // the exact model's fit of the same log is not rejected.
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::identification_scenario(), test::multibody_identification(10),
                                         SensorModel{}, "log.csv", &s);
  const Identification id = identify(log, s.vehicle, report_away(s), test::euler_log_options());
  for (int p : test::kInertiaParams) {
    const auto& e = id.params[static_cast<std::size_t>(p)];
    wallpush::test::record_measured("report's model on the exact plant (10 dBW) " + std::string(param_name(p)),
                                    "report's model on the exact plant (10 dBW) %s %+.1f %% (%.1f std)",
                                    std::string(param_name(p)).c_str(), 100 * (e.value / test::truth(s, p) - 1),
                                    (e.value - test::truth(s, p)) / e.std);
  }
  EXPECT_GT(at(id.inertia, kInertiaContactYaw).value - test::truth(s, kInertiaContactYaw),
            5 * at(id.inertia, kInertiaContactYaw).std);
  const nlohmann::json j = fit_json(id, log);
  EXPECT_EQ(j["model"], "report");
  EXPECT_TRUE(j["model_rejected"].get<bool>());
  EXPECT_TRUE(j["specification_test"]["rejected"].get<bool>());
  EXPECT_EQ(j["specification_test"]["df"].get<int>(), 16);
  EXPECT_LT(j["specification_test"]["p_value"].get<double>(), 1e-3);
  bool warned = false;
  for (const auto& w : id.warnings) warned |= w.find("overidentification test rejects it") != std::string::npos;
  EXPECT_TRUE(warned);
  const Identification exact = identify(log, s.vehicle, away(s), test::euler_log_options());
  const nlohmann::json je = fit_json(exact, log);
  EXPECT_EQ(je["model"], "multibody");
  EXPECT_FALSE(je["model_rejected"].get<bool>()) << je["specification_test"].dump();
  EXPECT_TRUE(je["parameters"].contains("inertia_yaw"));
  EXPECT_FALSE(je["parameters"].contains("inertia_contact_yaw"));
}

TEST(MultibodyFit, RigidPlantLogsAcceptTheReportsModelAndRejectTheExactOne) {
  // The rigid plant (the shipped identification scenario, 10 dBW), 10 seeds: the report's model
  // is its own, so its J test rejects at most once (P = 0.996 when calibrated; measured 0 of 10,
  // smallest p 0.04); the exact model is not the report's with other inertias (the report drops
  // couplings the exact one has), so it is rejected on every log (measured p below 1e-12).
  int report_rejected = 0, mb_rejected = 0;
  double smallest_report_p = 1, largest_mb_p = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    TempDir d;
    Scenario s;
    const Log log = test::simulate_lab_log(d, test::identification_scenario(), {"seed=" + std::to_string(seed)},
                                           SensorModel{}, "log.csv", &s);
    const SpecificationTest r = fit_inertias(log, s.vehicle, report_away(s, seed), test::euler_log_options()).specification;
    const SpecificationTest m = fit_multibody_inertias(log, s.vehicle, away(s, seed), test::euler_log_options()).specification;
    report_rejected += r.rejected;
    mb_rejected += m.rejected;
    smallest_report_p = std::min(smallest_report_p, r.p_value);
    largest_mb_p = std::max(largest_mb_p, m.p_value);
  }
  wallpush::test::record_measured(
      "J test on the rigid plant's logs",
      "rigid plant logs, J test at 1 %%: report's model rejected %d / 10 (smallest p %.2g), exact model %d / 10 "
      "(largest p %.2g)",
      report_rejected, smallest_report_p, mb_rejected, largest_mb_p);
  EXPECT_LE(report_rejected, 1);
  EXPECT_EQ(mb_rejected, 10);
}

/// Runs the program with `args` in d's folder; the exit code, stderr into *err.
int wallpush(const TempDir& d, const std::vector<std::string>& args, std::string* err = nullptr) {
  const auto r = wallpush::test::run_cli(args, {.cwd = d.path()});
  if (err) *err = r.err;
  return r.code;
}

TEST(MultibodyFitCli, ModelOptionFitJsonAndVehicleFile) {
  TempDir d;
  std::vector<std::string> run{"run", test::identification_scenario(), "-o", "run", "--no-plots", "-q", "--lab-log", "log.csv"};
  for (const auto& s : test::multibody_identification(0)) run.insert(run.begin() + 2, {"--set", s});
  ASSERT_EQ(wallpush(d, run), 0);
  std::string err;
  ASSERT_EQ(wallpush(d, {"fit", "log.csv", "--model", "multibody", "--discretisation", "euler", "-o", "fit", "--write-vehicle",
                         "v.yaml", "-q", "--no-plots"},
                     &err),
            0)
      << err;
  std::ifstream f(d.path() / "fit" / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["model"], "multibody");
  EXPECT_EQ(j["discretisation"], "euler");
  for (const char* p : {"inertia_roll", "inertia_pitch", "inertia_yaw", "mu_static", "thrust_scale"})
    EXPECT_TRUE(j["parameters"].contains(p)) << p;
  EXPECT_FALSE(j["parameters"].contains("inertia_contact_pitch"));
  EXPECT_TRUE(j["specification_test"]["computed"].get<bool>());
  EXPECT_TRUE(j["residual_rms"].contains("M7_arm_roll"));
  for (const char* p : {"inertia_roll", "inertia_pitch", "inertia_yaw"})
    ASSERT_TRUE(j["parameters"][p]["identifiable"].get<bool>()) << p;
  // The vehicle file reads back with the fitted body inertias (the contact ones derived from them).
  const VehicleParams v = load_vehicle_file((d.path() / "v.yaml").string());
  const Inertias I = inertias(v);
  EXPECT_NEAR(I.roll, j["parameters"]["inertia_roll"]["value"].get<double>(), 1e-7);
  EXPECT_NEAR(I.pitch, j["parameters"]["inertia_pitch"]["value"].get<double>(), 1e-7);
  EXPECT_NEAR(I.yaw, j["parameters"]["inertia_yaw"]["value"].get<double>(), 1e-7);
  EXPECT_NEAR(I.contact_yaw, I.yaw + v.mass * v.contact_distance * v.contact_distance, 1e-12);
  EXPECT_FALSE(v.inertia.contact_yaw.has_value());
  EXPECT_EQ(wallpush(d, {"run", test::identification_scenario(), "--set", "plant=multibody", "--set", "duration=2", "--set",
                         "vehicle=v.yaml", "-o", "run2", "--no-plots", "-q"},
                     &err),
            0)
      << err;
  // The default is the report's model.
  ASSERT_EQ(wallpush(d, {"fit", "log.csv", "--discretisation", "euler", "-o", "fit2", "-q", "--no-plots"}, &err), 0) << err;
  std::ifstream f2(d.path() / "fit2" / "fit.json");
  EXPECT_EQ(nlohmann::json::parse(f2)["model"], "report");
}

TEST(MultibodyFitCli, BadModelOptionsExitWith2AndOneLine) {
  TempDir d;
  d.write("log.csv", "t\n");  // never read: the options are refused first
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--model", "exact"}, "'--model': must be one of report, multibody, not 'exact'"},
      {{"--model", "multibody", "--free", "thrust_scale"}, "--model multibody holds the command scales fixed"},
      {{"--model", "multibody", "--fix", "inertia_contact_yaw=0.4"}, "'inertia_contact_yaw' is not a parameter of --model multibody"},
      {{"--fix", "inertia_yaw=0.05"}, "'inertia_yaw' is not a parameter of --model report"}};
  for (const auto& [extra, expected] : cases) {
    std::string err;
    EXPECT_EQ(wallpush(d, wallpush::test::concat({"fit", "log.csv", "-o", "o"}, extra), &err), 2) << expected;
    EXPECT_NE(err.find(expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(d.path() / "o"));
  }
}

}  // namespace
}  // namespace wallpush::fit
