// tests/core/test_design.cpp: the contact-yaw design against the report (eq. 24, 25) and the
// linearisation (eq. 17) against finite differences of the nonlinear plant (eqs. 8, 15).
#include <gtest/gtest.h>

#include "wallpush/design.hpp"
#include "wallpush/rigid_plant.hpp"

using namespace wallpush;

namespace {
const double kEq24[2][4] = {{0.9888, 0.5503, 2.9306, 0.4204}, {0.0667, 0.0275, 0.0870, 0.0076}};

DesignInputs report_matrices() {
  DesignInputs in;
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0, 0, 0, 19.1, 0, 0, 0, 0, 1, 0, 0, 0, 0;  // eq. 17 (eq. 20's A(1,1) is a misprint)
  Eigen::Matrix<double, 4, 2> B;
  B << 0, 0, -1.15, 2.18, 0, 0, 35.7, 0;  // eq. 21
  in.A = A;
  in.B = B;
  return in;
}
}  // namespace

TEST(Design, ReportMatricesReproduceEq24Within2e3) {
  const ContactYawDesign d = design_contact_yaw(VehicleParams{}, report_matrices());
  ASSERT_TRUE(d.ok()) << d.message;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(d.K(i, j), kEq24[i][j], 2e-3) << "K" << i * 4 + j + 1;
  // eq. 25: N = diag(K1, K5).
  EXPECT_NEAR(d.N(0, 0), 0.9888, 2e-3);
  EXPECT_NEAR(d.N(1, 1), 0.0667, 2e-3);
  EXPECT_EQ(d.N(0, 1), 0.0);
  EXPECT_EQ(d.model_source, "given A and B");
  for (int i = 0; i < d.closed_loop_poles.size(); ++i) EXPECT_LT(d.closed_loop_poles[i].real(), 0);
  EXPECT_LT(d.riccati_residual, 1e-9);
}

TEST(Design, DerivedFromVehicleWithin5e3OfEq24) {
  const ContactYawDesign d = design_contact_yaw(VehicleParams{}, DesignInputs{});
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_NEAR(d.theta_bar, 0.48702, 1e-5);  // eq. 12
  EXPECT_NEAR(d.thrust, 15.541, 1e-3);      // eq. 13
  EXPECT_NEAR(d.A(1, 2), 19.13, 5e-3);      // eq. 17 coefficients (report-notes)
  EXPECT_NEAR(d.B(1, 0), -1.152, 5e-4);
  EXPECT_NEAR(d.B(1, 1), 2.176, 5e-4);
  EXPECT_NEAR(d.B(3, 0), 35.64, 5e-3);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(d.K(i, j), kEq24[i][j], 5e-3) << "K" << i * 4 + j + 1;
  EXPECT_NEAR(d.K(0, 2), 2.9355, 2e-4);  // the 4.9e-3 difference in K3 of report-notes
}

TEST(Design, EquationTwentyMisprintHasNoStabilisingSolution) {
  DesignInputs in = report_matrices();
  (*in.A)(0, 0) = 1.0;  // eq. 20 as printed
  (*in.A)(0, 1) = 0.0;
  const ContactYawDesign d = design_contact_yaw(VehicleParams{}, in);
  EXPECT_FALSE(d.ok());
}

TEST(Design, LinearisationMatchesFiniteDifferencesOfTheNonlinearPlant) {
  const VehicleParams v;
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  ASSERT_TRUE(d.ok());
  const RigidPlant p(v, Integrator::euler);
  // Operating point: theta = theta_bar, T = m g / cos(theta_bar), everything else zero.
  RigidState x0 = RigidState::Zero();
  x0[kPitch] = d.theta_bar;
  const Command u0{d.thrust, 0, 0, 0};
  // Reduced state [Psi, Psi', phi, phi'] <-> full-state indices; inputs [tau_phi, tau_psi].
  const int idx[4] = {kContactYaw, kContactYawRate, kRoll, kRollRate};
  const auto f = [&](const RigidState& x, const Command& u) {
    const RigidState dx = p.derivative(x, u, {});
    return Eigen::Vector4d(dx[idx[0]], dx[idx[1]], dx[idx[2]], dx[idx[3]]);
  };
  const double e = 1e-6;
  for (int j = 0; j < 4; ++j) {
    RigidState xp = x0, xm = x0;
    xp[idx[j]] += e;
    xm[idx[j]] -= e;
    const Eigen::Vector4d col = (f(xp, u0) - f(xm, u0)) / (2 * e);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(d.A(i, j), col[i], 1e-6) << "A(" << i << "," << j << ")";
  }
  for (int j = 0; j < 2; ++j) {
    Command up = u0, um = u0;
    (j == 0 ? up.torque_roll : up.torque_yaw) += e;
    (j == 0 ? um.torque_roll : um.torque_yaw) -= e;
    const Eigen::Vector4d col = (f(x0, up) - f(x0, um)) / (2 * e);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(d.B(i, j), col[i], 1e-6) << "B(" << i << "," << j << ")";
  }
}

TEST(Design, UnstabilisablePairIsRefusedWithAClearMessage) {
  DesignInputs in;
  Eigen::Matrix<double, 4, 2> B = Eigen::Matrix<double, 4, 2>::Zero();  // no input reaches anything
  in.B = B;
  const ContactYawDesign d = design_contact_yaw(VehicleParams{}, in);
  EXPECT_FALSE(d.ok());
  EXPECT_NE(d.message.find("not stabilisable"), std::string::npos) << d.message;
}
