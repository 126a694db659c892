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
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include <ceres/jet.h>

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
  // The contact-yaw loop closed with the report's gains (designed on eq. 17
  // at 0.487 rad), continuous time, linearised at each force's own pitch (eq. 11), on eq. 17 and on
  // the exact model. Prints the table of docs/results.md (ctest -R TheReportsGainsOnTheExact -V).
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
    if (F >= 10 && F <= 28) { EXPECT_GT(e.real(), r.real()) << F; }  // but with less margin than eq. 17 promises
    if (F >= 6) { EXPECT_GT(e.real(), prev) << F; }                    // shrinking as the force grows
    prev = e.real();
  }
}

/// The report's model closed by the same law at the same point (the rigid counterpart of L4):
/// A_cl = d/dx f_rigid(x, law(x)) at Psi = Theta = phi = 0, theta = theta_bar, rates zero.
Eigen::Matrix<double, 8, 8> rigid_closed_loop(const VehicleParams& v, const ContactLaw& law, double theta_bar) {
  using J8 = ceres::Jet<double, 8>;
  const RigidCoefficients<double> c = rigid_coefficients(v);
  const RigidCoefficients<J8> cj{J8(c.mass), J8(c.contact_distance), J8(c.gravity), J8(c.inertia_roll),
                                 J8(c.inertia_pitch), J8(c.inertia_contact_yaw), J8(c.inertia_contact_pitch)};
  std::array<J8, 8> x;
  for (int i = 0; i < 8; ++i) x[i] = J8(i == kPitch ? theta_bar : 0.0, i);
  J8 p[3], pv[3];
  rigid_com_state<J8>(x, cj.contact_distance, p, pv);
  const CommandOf<J8> u = contact_law<J8>(law, x[kContactYaw], x[kContactYawRate], x[kRoll], x[kRollRate], x[kPitch],
                                          x[kPitchRate], p[2], pv[2], J8(theta_bar), J8(0), J8(0));
  const J8 w[4] = {J8(0), J8(0), J8(0), J8(0)};
  Eigen::Matrix<double, 8, 8> A;
  rigid_derivative<J8>(x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, w, cj, [&A](int i, const J8& d) {
    for (int j = 0; j < 8; ++j) A(i, j) = d.v[j];
  });
  return A;
}

/// The eigenvalues of the block of A on the coordinates `idx`, and the one of largest real part.
Eigen::Vector4cd block_eigenvalues(const Eigen::Matrix<double, 8, 8>& A, const int (&idx)[4]) {
  Eigen::Matrix4d B;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) B(r, c) = A(idx[r], idx[c]);
  return Eigen::EigenSolver<Eigen::Matrix4d>(B).eigenvalues();
}
std::complex<double> slowest(const Eigen::Vector4cd& ev) {
  std::complex<double> s = ev[0];
  for (int i = 1; i < 4; ++i)
    if (ev[i].real() > s.real()) s = ev[i];
  return s;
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
  // Theta = 0 but settle with the centre of mass above the contact point. Prints the table of
  // docs/results.md (ctest -R ClosedLoopContactPitch -V).
  const VehicleParams v;
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  ASSERT_TRUE(d.ok());
  ContactGains g;
  g.K = d.K;
  g.N = d.N;
  const ContactLaw law = contact_law_of(v, g);
  const int lat[4] = {kPsi, kPsiRate, kRho, kRhoRate}, lon[4] = {kTheta, kThetaRate, kServo, kServoRate};
  const int rlon[4] = {kContactPitch, kContactPitchRate, kPitch, kPitchRate};
  const auto exact_pole = [&](double F) { return slowest(block_eigenvalues(multibody_closed_loop(v, law, pitch_for_force(v, F)), lon)); };
  std::printf("| force (N) | slowest contact-pitch pole, report's model (1/s) | exact (1/s) | simulated on the exact plant |\n"
              "|---|---|---|---|\n");
  double prev = -1e9;
  for (double F : {2.0, 6.0, 10.0, 15.0, 20.0, 24.0, 26.0, 28.0, 31.0}) {
    const double th = pitch_for_force(v, F);
    const Eigen::Matrix<double, 8, 8> A = multibody_closed_loop(v, law, th), Ar = rigid_closed_loop(v, law, th);
    double cross = 0;
    for (int a : lat)
      for (int b : lon) cross = std::max({cross, std::abs(A(a, b)), std::abs(A(b, a))});
    EXPECT_LT(cross, 1e-9) << F;
    // (a) the lateral block against the design's route.
    Eigen::Matrix4d Ay;
    Eigen::Matrix<double, 4, 2> By;
    exact_contact_yaw_model(v, th, &Ay, &By);
    Eigen::Vector4cd e1 = block_eigenvalues(A, lat), e2 = Eigen::EigenSolver<Eigen::Matrix4d>(Ay - By * d.K).eigenvalues();
    const auto key = [](const std::complex<double>& a, const std::complex<double>& b) {
      return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    };
    std::sort(e1.begin(), e1.end(), key);
    std::sort(e2.begin(), e2.end(), key);
    for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(e1[i] - e2[i]), 1e-8 * (1 + std::abs(e2[i]))) << F << " " << i;
    // (b) the contact-pitch modes.
    const std::complex<double> pr = slowest(block_eigenvalues(Ar, rlon)), pe = slowest(block_eigenvalues(A, lon));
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
    Scenario s;
    s.plant = "multibody";
    s.duration = 10.0;
    s.output.rate = 100;  // Hz: rows at 8 and 10 s
    s.setpoints.force = Schedule(F);
    s.initial[kContactPitch] = 0.05;
    s.initial[kPitch] = th;
    s.initial_pitch_given = true;
    resolve_gains(s);  // the report's design, as g
    struct Probe : SampleSink {
      double t8 = 0, t10 = 0;
      void columns(const std::vector<std::string>&) override {}
      void row(std::span<const double> v) override {
        if (std::abs(v[0] - 8.0) < 1e-9) t8 = v[3];
        if (std::abs(v[0] - 10.0) < 1e-9) t10 = v[3];
      }
    } probe;
    const RunSummary r = run_on_plant(s, &probe);
    ASSERT_TRUE(r.stable) << F;
    char sim[96];
    if (pe.real() < 0 && 0.05 * std::exp(8 * pe.real()) < 1e-10) {
      std::snprintf(sim, sizeof sim, "below 1e-10 rad by 8 s");
    } else if (pe.real() < 0) {
      // The decay rate of |Theta| between 8 and 10 s, once the faster modes are gone.
      const double rate = std::log(std::abs(probe.t10) / std::abs(probe.t8)) / 2.0;
      std::snprintf(sim, sizeof sim, "decays at %.3f 1/s", rate);
      if (pe.real() < -0.3) {
        EXPECT_NEAR(rate, pe.real(), 0.05 * std::abs(pe.real())) << F;
      }
      else EXPECT_LT(rate, 0) << F;  // near the crossing the amplitude's own terms speed it up
    } else {
      std::snprintf(sim, sizeof sim, "Theta %.4f rad at 10 s (%.4f at 8 s)", probe.t10, probe.t8);
      EXPECT_GT(probe.t10, 0.01) << F;  // the centre of mass stays above the contact point
    }
    std::printf("| %.0f | %.3f %+.3fi | %.3f %+.3fi | %s |\n", F, pr.real(), std::abs(pr.imag()), pe.real(),
                std::abs(pe.imag()), sim);
  }
  // The crossing, by bisection on the force.
  double lo = 24, hi = 31;
  for (int it = 0; it < 40; ++it) (exact_pole(0.5 * (lo + hi)).real() < 0 ? lo : hi) = 0.5 * (lo + hi);
  std::printf("upright contact-pitch equilibrium unstable above %.3f N (exact plant, report's gains)\n", lo);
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
