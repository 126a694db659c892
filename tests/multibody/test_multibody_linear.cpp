// tests/multibody/test_multibody_linear.cpp: the exact model's linearisation (multibody_linear.hpp,
// L1-L3) and the design on it (issue 12, point 4): the automatic derivatives against central
// finite differences of the plant's own equations, the lateral/longitudinal decoupling, eq. 17 as
// the upright limit, and what the exact design changes on the exact plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "wallpush/design.hpp"
#include "wallpush/multibody/multibody_linear.hpp"
#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::multibody {
namespace {

/// x' of (M8) at state x (8) and input u = [T, tau_x, tau_y, tau_z], no disturbance.
std::array<double, 8> derivative(const std::array<double, 8>& x, const std::array<double, 4>& u,
                                 const MultibodyCoefficients<double>& c) {
  std::array<double, 8> d;
  const double w[4] = {0, 0, 0, 0};
  multibody_derivative(x, u[0], u[1], u[2], u[3], w, c, [&d](int i, double v) { d[i] = v; });
  return d;
}

TEST(MultibodyLinear, AutomaticDerivativesEqualFiniteDifferences) {
  const VehicleParams v;
  const auto c = multibody_coefficients(v);
  for (double theta_bar : {0.1, design_pitch(v, 2, 15), 0.9}) {
    const MultibodyLinearisation L = linearise_multibody(v, theta_bar);
    std::array<double, 8> x{};
    x[kServo] = theta_bar;
    const std::array<double, 4> u{v.mass * kGravity / std::cos(theta_bar), 0, 0, 0};
    const double e = 1e-6;
    double worst = 0, scale = 0;
    for (int j = 0; j < 12; ++j) {
      auto xp = x, xm = x;
      auto up = u, um = u;
      if (j < 8) xp[j] += e, xm[j] -= e;
      else up[j - 8] += e, um[j - 8] -= e;
      const auto fp = derivative(xp, up, c), fm = derivative(xm, um, c);
      for (int i = 0; i < 8; ++i) {
        const double fd = (fp[i] - fm[i]) / (2 * e), ad = j < 8 ? L.A(i, j) : L.B(i, j - 8);
        worst = std::max(worst, std::abs(fd - ad));
        scale = std::max(scale, std::abs(ad));
      }
    }
    EXPECT_GT(scale, 10.0);
    EXPECT_LT(worst, 1e-6) << theta_bar;
    // At the equilibrium the lateral [Psi, Psi', rho, rho'] and longitudinal [Theta, Theta', s, s']
    // parts decouple (symmetry about the x-z plane), inputs [tau_x, tau_z] against [T, tau_y].
    const int lat[4] = {kPsi, kPsiRate, kRho, kRhoRate}, lon[4] = {kTheta, kThetaRate, kServo, kServoRate};
    for (int a : lat)
      for (int b : lon) {
        EXPECT_NEAR(L.A(a, b), 0, 1e-12);
        EXPECT_NEAR(L.A(b, a), 0, 1e-12);
      }
    for (int a : lat) EXPECT_NEAR(std::abs(L.B(a, 0)) + std::abs(L.B(a, 2)), 0, 1e-12);
    for (int b : lon) EXPECT_NEAR(std::abs(L.B(b, 1)) + std::abs(L.B(b, 3)), 0, 1e-12);
    // (L2): phi = rho / cos(theta_bar) at first order.
    EXPECT_NEAR(L.C(2, 2), 1 / std::cos(theta_bar), 1e-12);
    EXPECT_NEAR(L.C(3, 3), 1 / std::cos(theta_bar), 1e-12);
  }
}

TEST(MultibodyLinear, EqualsEq17UprightAndDepartsFromItPitched) {
  const VehicleParams v;
  Eigen::Matrix4d A17, A;
  Eigen::Matrix<double, 4, 2> B17, B;
  contact_yaw_model(v, 0.0, &A17, &B17);
  exact_contact_yaw_model(v, 0.0, &A, &B);
  EXPECT_LT((A - A17).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((B - B17).cwiseAbs().maxCoeff(), 1e-12);
  // At the report's design pitch (0.487 rad) the exact model has the terms eq. 17 drops: a roll
  // stiffness from the pushing force, yaw torque reaching the roll, a softer Psi'' against phi.
  const double th = design_pitch(v, 2, 15);
  contact_yaw_model(v, th, &A17, &B17);
  exact_contact_yaw_model(v, th, &A, &B);
  EXPECT_NEAR(A17(3, 2), 0, 0);
  EXPECT_LT(A(3, 2), -5.0);
  EXPECT_GT(B(3, 1), 10.0);
  EXPECT_LT(A(1, 2), 0.85 * A17(1, 2));
  EXPECT_EQ(A.col(0).norm(), 0.0);  // Psi stays a pure integrator (the model is invariant in Psi)
}

/// Peak contact yaw, peak |lateral force| and 2 % settling of the 0.08 rad step at `force` on
/// the multibody plant, with the gains designed on `model`.
std::array<double, 3> step_on_exact_plant(double force, const std::string& model) {
  struct Rows : SampleSink {
    std::size_t yaw = 0, lat = 0;
    double peak_yaw = 0, peak_lat = 0;
    void columns(const std::vector<std::string>& n) override {
      yaw = std::find(n.begin(), n.end(), "contact_yaw") - n.begin();
      lat = std::find(n.begin(), n.end(), "force_lateral") - n.begin();
    }
    void row(std::span<const double> v) override {
      peak_yaw = std::max(peak_yaw, v[yaw]);
      peak_lat = std::max(peak_lat, std::abs(v[lat]));
    }
  } rows;
  const Scenario s = load_scenario(std::string(WALLPUSH_SCENARIOS) + "/report-step-response.yaml",
                                   {"plant=multibody", "integrator=rk4", "duration=6", "output.rate=1000",
                                    "setpoints.contact_yaw=[[0, 0], [0.4, 0], [0.4, 0.08]]",
                                    "setpoints.force=" + std::to_string(force), "controller.lqr.model=" + model});
  const RunSummary r = run_on_plant(s, &rows);
  EXPECT_TRUE(r.stable);
  return {rows.peak_yaw, rows.peak_lat, r.settling_time_contact_yaw.value_or(99)};
}

TEST(MultibodyLinear, TheExactDesignOvershootsLessOnTheExactPlant) {
  // Same Q, R and design pitch; only the model differs. Measured here at 15 N: peak 0.0953 ->
  // 0.0892 rad, lateral force 1.434 -> 1.345 N, settling 3.64 -> 2.29 s.
  for (double F : {6.0, 15.0, 24.0}) {
    const auto report = step_on_exact_plant(F, "report"), exact = step_on_exact_plant(F, "multibody");
    EXPECT_LT(exact[0], report[0] - 0.004) << F;
    EXPECT_LT(exact[1], 0.97 * report[1]) << F;
    EXPECT_LT(exact[2], report[2]) << F;
  }
}

TEST(MultibodyLinear, TheReportsGainsOnTheExactLinearisation) {
  // Issue 12, point 3: the contact-yaw loop closed with the report's gains (designed on eq. 17
  // at 0.487 rad), continuous time, linearised at each force's own pitch (eq. 11), on eq. 17 and on
  // the exact model. Prints the README's table (ctest -R TheReportsGainsOnTheExact -V).
  const VehicleParams v;
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  ASSERT_TRUE(d.ok());
  std::printf("| force (N) | slowest closed-loop pole, eq. 17 (1/s) | exact (1/s) | damping of the slowest pair, eq. 17 / exact |\n"
              "|---|---|---|---|\n");
  double prev = -1e9;
  for (double F : {2.0, 6.0, 10.0, 15.0, 20.0, 24.0, 28.0, 31.0}) {
    const double th = pitch_for_force(v, F);
    const auto slowest = [&](bool exact) {
      Eigen::Matrix4d A;
      Eigen::Matrix<double, 4, 2> B;
      if (exact) exact_contact_yaw_model(v, th, &A, &B);
      else contact_yaw_model(v, th, &A, &B);
      const Eigen::Matrix4d Acl = A - B * d.K;
      const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(Acl).eigenvalues();
      std::complex<double> s = ev[0];
      for (int i = 1; i < 4; ++i)
        if (ev[i].real() > s.real()) s = ev[i];
      return s;
    };
    const auto r = slowest(false), e = slowest(true);
    const auto zeta = [](std::complex<double> s) { return -s.real() / std::abs(s); };
    std::printf("| %.0f | %.3f %+.3fi | %.3f %+.3fi | %.2f / %.2f |\n", F, r.real(), std::abs(r.imag()), e.real(),
                std::abs(e.imag()), zeta(r), zeta(e));
    EXPECT_LT(r.real(), 0) << F;
    EXPECT_LT(e.real(), 0) << F;  // the report's gains still stabilise the exact contact-yaw loop
    if (F >= 10 && F <= 28) EXPECT_GT(e.real(), r.real()) << F;  // but with less margin than eq. 17 promises
    if (F >= 6) EXPECT_GT(e.real(), prev) << F;                    // shrinking as the force grows
    prev = e.real();
  }
}

TEST(MultibodyLinear, LqrModelIsAChoiceOfTheRegisteredLinearisations) {
  const auto names = design_model_names();
  EXPECT_EQ(names, (std::vector<std::string>{"report", "multibody"}));
  DesignInputs in;
  in.model = "spring2d";  // registered, but it offers no linearisation
  EXPECT_FALSE(design_contact_yaw(VehicleParams{}, in).ok());
}

}  // namespace
}  // namespace wallpush::multibody
