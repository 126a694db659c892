// tests/multibody/test_multibody_linear.cpp: the exact model's linearisation (multibody_linear.hpp,
// L1-L3) and the design on it: the automatic derivatives against central
// finite differences of the plant's own equations, the lateral/longitudinal decoupling, eq. 17 as
// the upright limit, and what the exact design changes on the exact plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "validation_rows.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/rigid_model.hpp"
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

TEST(MultibodyLinear, TheExactDesignOvershootsLessOnTheExactPlant) {
  // Same Q, R and design pitch; only the model differs (the last table of docs/results.md's
  // "What the report's model misses", printed by bench/validation_tables).
  for (double F : test::kDesignForces) {
    const test::DesignStep report = test::step_on_exact_plant(F, "report"),
                           exact = test::step_on_exact_plant(F, "multibody");
    EXPECT_TRUE(report.stable) << F;
    EXPECT_TRUE(exact.stable) << F;
    EXPECT_LT(exact.figures[0], report.figures[0] - 0.004) << F;
    EXPECT_LT(exact.figures[1], 0.97 * report.figures[1]) << F;
    EXPECT_LT(exact.figures[2], report.figures[2]) << F;
  }
}

TEST(MultibodyLinear, TheReportsGainsOnTheExactLinearisation) {
  // The contact-yaw loop closed with the report's gains (designed on eq. 17
  // at 0.487 rad), continuous time, linearised at each force's own pitch (eq. 11), on eq. 17 and on
  // the exact model: the rows of docs/results.md's contact-yaw pole table (validation_rows.hpp;
  // bench/validation_tables prints it).
  const VehicleParams v;
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  ASSERT_TRUE(d.ok());
  double prev = -1e9;
  for (double F : test::kYawStepForces) {
    const test::YawPoleRow row = test::yaw_pole_row(v, d, F);
    const auto r = row.eq17, e = row.exact;
    EXPECT_LT(r.real(), 0) << F;
    EXPECT_LT(e.real(), 0) << F;  // the report's gains still stabilise the exact contact-yaw loop
    if (F >= 10 && F <= 28) { EXPECT_GT(e.real(), r.real()) << F; }  // but with less margin than eq. 17 promises
    if (F >= 6) { EXPECT_GT(e.real(), prev) << F; }                    // shrinking as the force grows
    prev = e.real();
  }
}

TEST(MultibodyLinear, ClosedLoopContactPitchLosesStiffnessAndGoesUnstableNear27N) {
  // The whole loop (L4), the report's gains, 2 to 31 N, on the exact plant
  // and on the report's model. Checks: (a) the loop decouples at first order (the cross blocks
  // vanish) and its lateral block has the eigenvalues of (L3)'s A - B K (an independent route:
  // the design's 4x4 model); (b) the report's model keeps its contact-pitch pair where the
  // altitude PD puts it (6 rad/s), whatever the force, while on the exact plant the slowest
  // contact-pitch pole creeps towards zero as the force grows (the moment r sin(Theta) T sin(theta)
  // of the push about the contact point, absent from eq. 18) and crosses it between 26 and 28 N;
  // (c) simulations of the exact plant (noise-free, 50 Hz zero-order hold) released from
  // Theta = 0.05 rad decay at that pole's rate, and beyond the crossing do not come back to
  // Theta = 0 but settle with the centre of mass above the contact point. The rows of
  // docs/results.md's contact-pitch table (validation_rows.hpp; bench/validation_tables prints it).
  const VehicleParams v;
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  ASSERT_TRUE(d.ok());
  const ContactLaw law = test::contact_law_of_design(v, d);
  double prev = -1e9;
  for (double F : test::kContactPitchForces) {
    const test::ContactPitchRow row = test::contact_pitch_row(v, d, law, F);
    EXPECT_LT(row.cross, 1e-9) << F;
    // (a) the lateral block against the design's route.
    for (int i = 0; i < 4; ++i)
      EXPECT_LT(std::abs(row.lateral[i] - row.lateral_design[i]), 1e-8 * (1 + std::abs(row.lateral_design[i])))
          << F << " " << i;
    // (b) the contact-pitch modes.
    const std::complex<double> pr = row.report, pe = row.exact;
    EXPECT_NEAR(pr.real(), -6.0, 0.6) << F;           // eq. 18 with the altitude PD: 6 rad/s
    if (F >= 6) {      // the exact plant's creeps towards zero
      EXPECT_GT(pe.real(), prev) << F;
    }
    if (F >= 10) {  // with less than half the margin
      EXPECT_GT(pe.real(), pr.real() / 2) << F;
    }
    if (F <= 26) {
      EXPECT_LT(pe.real(), 0) << F;
    }
    if (F >= 28) {        // unstable upright equilibrium
      EXPECT_GT(pe.real(), 0) << F;
    }
    prev = pe.real();
    // (c) simulation: noise-free exact plant at F, released from Theta = 0.05 rad.
    ASSERT_TRUE(row.stable) << F;
    switch (test::release_of(row)) {
      case test::Release::vanished:
        break;
      case test::Release::decays: {
        const double rate = test::release_rate(row);
        if (pe.real() < -0.3) {
          EXPECT_NEAR(rate, pe.real(), 0.05 * std::abs(pe.real())) << F;
        } else
          EXPECT_LT(rate, 0) << F;  // near the crossing the amplitude's own terms speed it up
        break;
      }
      case test::Release::tilted:
        EXPECT_GT(row.theta10, 0.01) << F;  // the centre of mass stays above the contact point
        break;
    }
  }
  // The crossing, by bisection on the force.
  const double lo = test::contact_pitch_crossing(v, law);
  EXPECT_GT(lo, 26.0);
  EXPECT_LT(lo, 28.0);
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
