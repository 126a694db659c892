// tests/core/test_lqr.cpp: CARE / LQR solver: known answers, random systems, refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "measured.hpp"
#include "wallpush/lqr.hpp"

#include <Eigen/Eigenvalues>

using Eigen::MatrixXd;
using Eigen::VectorXd;
using wallpush::lqr;
using wallpush::RiccatiResult;
using wallpush::RiccatiStatus;
using wallpush::stabilisability_problem;

namespace {

// Unscaled CARE residual ||A^T X + X A - X B R^{-1} B^T X + Q||_F, computed independently.
double raw_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const MatrixXd& X) {
  const MatrixXd G = B * R.inverse() * B.transpose();
  return (A.transpose() * X + X * A - X * G * X + Q).norm();
}

// Largest real part of the eigenvalues of M.
double max_real_eig(const MatrixXd& M) {
  Eigen::EigenSolver<MatrixXd> es(M, false);
  return es.eigenvalues().real().maxCoeff();
}

// Checks the invariants every ok result must satisfy.
void expect_consistent(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                       const RiccatiResult& r) {
  const Eigen::Index n = A.rows(), m = B.cols();
  ASSERT_EQ(r.X.rows(), n);
  ASSERT_EQ(r.X.cols(), n);
  ASSERT_EQ(r.K.rows(), m);
  ASSERT_EQ(r.K.cols(), n);
  ASSERT_EQ(r.closed_loop_poles.size(), n);
  EXPECT_TRUE(r.message.empty());
  EXPECT_LE((r.X - r.X.transpose()).norm(), 1e-12 * std::max(1.0, r.X.norm()));
  // K = R^{-1} B^T X
  EXPECT_LE((R * r.K - B.transpose() * r.X).norm(),
            1e-10 * std::max(1.0, (B.transpose() * r.X).norm()));
  // reported residual (the backward error) matches an independent computation, up to the
  // rounding noise of evaluating it
  const MatrixXd G = B * R.inverse() * B.transpose();
  const double scale = 2 * A.norm() * r.X.norm() + r.X.squaredNorm() * G.norm() + Q.norm();
  const double res = raw_residual(A, B, Q, R, r.X) / scale;
  EXPECT_NEAR(r.residual, res, 1e-3 * res + 1e3 * std::numeric_limits<double>::epsilon());
  // poles sorted, all Re < 0, equal to the spectrum of A - B K
  for (Eigen::Index i = 0; i < n; ++i) {
    EXPECT_LT(r.closed_loop_poles(i).real(), 0.0);
    if (i > 0) {
      const auto a = r.closed_loop_poles(i - 1), b = r.closed_loop_poles(i);
      EXPECT_TRUE(a.real() < b.real() || (a.real() == b.real() && a.imag() <= b.imag()));
    }
  }
  EXPECT_LT(max_real_eig(A - B * r.K), 0.0);
}

}  // namespace

// 1. Known answer: the reference report's 4-state, 2-input design (eq. 24).
TEST(Lqr, ReferenceReportKnownAnswer) {
  MatrixXd A(4, 4), B(4, 2);
  A << 0, 1, 0, 0,
       0, 0, 19.1, 0,
       0, 0, 0, 1,
       0, 0, 0, 0;
  B << 0, 0,
       -1.15, 2.18,
       0, 0,
       35.7, 0;
  const MatrixXd Q = VectorXd((VectorXd(4) << 1, 0, 1, 0).finished()).asDiagonal();
  const MatrixXd R = VectorXd((VectorXd(2) << 1, 5).finished()).asDiagonal();
  const RiccatiResult r = lqr(A, B, Q, R);
  ASSERT_EQ(r.status, RiccatiStatus::ok) << r.message;
  MatrixXd K_report(2, 4);
  K_report << 0.9888, 0.5503, 2.9306, 0.4204,
              0.0667, 0.0275, 0.0870, 0.0076;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(r.K(i, j), K_report(i, j), 2e-3) << i << "," << j;
  // Tighter: the 4-digit answer recomputed from exactly this A, B, Q, R.
  MatrixXd K_ref(2, 4);
  K_ref << 0.9888, 0.5503, 2.9316, 0.4205,
           0.0668, 0.0275, 0.0871, 0.0076;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(r.K(i, j), K_ref(i, j), 6e-5) << i << "," << j;
  for (Eigen::Index i = 0; i < r.closed_loop_poles.size(); ++i)
    EXPECT_LT(r.closed_loop_poles(i).real(), 0.0);
  EXPECT_LT(r.residual, 1e-9);
  expect_consistent(A, B, Q, R, r);
  // X is positive definite here ((Q^{1/2}, A) observable).
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(r.X);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

// 2. Scalar CARE 2 a X - (b^2 / r) X^2 + q = 0: X = r (a + s) / b^2 = q / (s - a),
//    s = sqrt(a^2 + q b^2 / r); closed-loop pole a - b^2 X / r = -s.
TEST(Lqr, ScalarKnownAnswer) {
  struct Case { double a, b, q, r; };
  const Case cases[] = {{0.7, 1.3, 2.0, 0.5}, {-2.0, 0.4, 3.0, 1.5}, {0.0, 1.0, 1.0, 1.0},
                        {5.0, 2.0, 0.1, 10.0}, {-0.3, -1.7, 0.8, 0.2}, {1.0, 1.0, 1e-3, 1.0}};
  for (const Case& c : cases) {
    const double s = std::sqrt(c.a * c.a + c.q * c.b * c.b / c.r);
    const double X_formula = c.r * (c.a + s) / (c.b * c.b);
    const double X_stable = c.q / (s - c.a);  // same value, no cancellation for a < 0
    ASSERT_NEAR(X_formula, X_stable, 1e-12 * std::max(1.0, X_stable));
    const RiccatiResult r = lqr(MatrixXd::Constant(1, 1, c.a), MatrixXd::Constant(1, 1, c.b),
                                MatrixXd::Constant(1, 1, c.q), MatrixXd::Constant(1, 1, c.r));
    ASSERT_EQ(r.status, RiccatiStatus::ok) << r.message;
    EXPECT_NEAR(r.X(0, 0), X_stable, 1e-12 * std::max(1.0, X_stable)) << "a=" << c.a;
    EXPECT_NEAR(r.K(0, 0), c.b * X_stable / c.r, 1e-12 * std::max(1.0, std::abs(r.K(0, 0))));
    EXPECT_NEAR(r.closed_loop_poles(0).real(), -s, 1e-12 * std::max(1.0, s));
    EXPECT_EQ(r.closed_loop_poles(0).imag(), 0.0);
    EXPECT_LT(r.residual, 1e-12);
  }
}

// Unstable scalar plant with Q = 0 is refused (unobservable unstable mode, per the API).
TEST(Lqr, ScalarUnstableWithZeroQIsNotDetectable) {
  const RiccatiResult r = lqr(MatrixXd::Constant(1, 1, 1.0), MatrixXd::Constant(1, 1, 1.0),
                              MatrixXd::Zero(1, 1), MatrixXd::Identity(1, 1));
  EXPECT_EQ(r.status, RiccatiStatus::not_detectable);
  EXPECT_NE(r.message.find("not detectable"), std::string::npos) << r.message;
}

// A stable plant with Q = 0 needs no control: X = 0, K = 0.
TEST(Lqr, StablePlantZeroQGivesZeroGain) {
  MatrixXd A(2, 2), B(2, 1);
  A << -1, 2, 0, -3;
  B << 1, 1;
  const RiccatiResult r = lqr(A, B, MatrixXd::Zero(2, 2), MatrixXd::Identity(1, 1));
  ASSERT_EQ(r.status, RiccatiStatus::ok) << r.message;
  EXPECT_LT(r.X.norm(), 1e-12);
  EXPECT_LT(r.K.norm(), 1e-12);
  EXPECT_NEAR(r.closed_loop_poles(0).real(), -3.0, 1e-12);
  EXPECT_NEAR(r.closed_loop_poles(1).real(), -1.0, 1e-12);
}

// 3. Random stabilisable systems, including repeated eigenvalues and stiff ones.
//
// The reported residual is the backward error ||CARE(X)||_F / scale with
// scale = 2 ||A|| ||X|| + ||X||^2 ||G|| + ||Q|| (the size of the terms that cancel): it must be
// below 1e-9 for every draw (and is at rounding level, < 1e-14, in fact). Also recorded: the
// absolute residual normalised by max(1, ||Q||), which double precision cannot bring below 1e-9
// for badly scaled draws (||X|| ~ 1e4..1e7: the rounding floor eps * scale is above it); it is
// held to 1e-9 where that floor is below 1e-10.
/// One random LQR problem of the trial (its kind in `what`, e.g. "jordan").
struct RandomProblem {
  MatrixXd A, B, Q, R;
  std::string what;
  int n = 0, m = 0;
};

/// The random problems of RandomSystems, one seeded stream (its distributions kept across
/// draws, as their state is part of the stream).
struct ProblemSource {
  std::mt19937 rng{20240611u};
  std::normal_distribution<double> N01{0.0, 1.0};
  std::uniform_int_distribution<int> pick_n{1, 8}, pick_m{1, 3};
  std::uniform_int_distribution<int> pick_kind{0, 11};

  MatrixXd randn(Eigen::Index r, Eigen::Index c) {
    MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < r; ++i)
      for (Eigen::Index j = 0; j < c; ++j) M(i, j) = N01(rng);
    return M;
  }
  RandomProblem draw(int trial);
};

/// Trial `trial`'s problem: a Gaussian system or one of the structured kinds (a Jordan block,
/// double integrators, a derogatory lam I, three stiff scalings), Q = C^T C + 1e-3 I and
/// R = M M^T + 0.1 I.
RandomProblem ProblemSource::draw(int trial) {
  int n = pick_n(rng);
  const int m = pick_m(rng);
  const int kind = pick_kind(rng);
  std::string what = "gaussian";
  if (kind == 1) n = 2 * std::uniform_int_distribution<int>(1, m)(rng);  // k <= m blocks
  if (kind == 2) n = std::uniform_int_distribution<int>(1, m)(rng);      // n <= m
  MatrixXd A = randn(n, n);
  MatrixXd B = randn(n, m);
  if (kind == 0) {  // one Jordan block, eigenvalue in {-1, 0, 0.5}
    const double lam = std::array<double, 3>{-1.0, 0.0, 0.5}[trial % 3];
    A = lam * MatrixXd::Identity(n, n);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
    what = "jordan";
  } else if (kind == 1) {  // k independent double integrators [[0,1],[0,0]]
    A.setZero();
    for (int i = 0; i + 1 < n; i += 2) A(i, i + 1) = 1.0;
    what = "double-integrators";
  } else if (kind == 2) {  // derogatory: lam I, needs n <= m
    A = 0.3 * MatrixXd::Identity(n, n);
    what = "scalar-identity";
  } else if (kind == 3) {  // stiff, singular-perturbation form: fast rows of [A B] * 1e3
    for (int i = 0; i < n; i += 2) {
      A.row(i) *= 1e3;
      B.row(i) *= 1e3;
    }
    what = "stiff-fast-rows";
  } else if (kind == 4) {  // fast plant and actuators: A, B * 1e3
    A *= 1e3;
    B *= 1e3;
    what = "stiff-fast-plant";
  } else if (kind == 5) {  // badly scaled: fast rows of A only, weak actuation
    for (int i = 0; i < n; i += 2) A.row(i) *= 1e3;
    what = "stiff-rows-of-A";
  }
  const int p = std::uniform_int_distribution<int>(1, n)(rng);
  const MatrixXd C = randn(p, n);
  const MatrixXd Q = C.transpose() * C + 1e-3 * MatrixXd::Identity(n, n);
  const MatrixXd M = randn(m, m);
  const MatrixXd R = M * M.transpose() + 0.1 * MatrixXd::Identity(m, m);
  return {A, B, Q, R, what, n, m};
}

TEST(Lqr, RandomSystems) {
  ProblemSource source;
  constexpr double eps = std::numeric_limits<double>::epsilon();

  int tested = 0, skipped = 0, unstable_plants = 0, held_to_1e9 = 0;
  double worst = 0.0, worst_well_scaled = 0.0, worst_backward = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const RandomProblem pr = source.draw(trial);
    const MatrixXd &A = pr.A, &B = pr.B, &Q = pr.Q, &R = pr.R;
    const std::string& what = pr.what;
    const int n = pr.n, m = pr.m;
    if (!stabilisability_problem(A, B).empty()) {
      ++skipped;
      continue;
    }
    if (max_real_eig(A) >= 0.0) ++unstable_plants;
    const RiccatiResult r = lqr(A, B, Q, R);
    SCOPED_TRACE("trial " + std::to_string(trial) + " (" + what + ", n=" + std::to_string(n) +
                 ", m=" + std::to_string(m) + ")");
    ASSERT_EQ(r.status, RiccatiStatus::ok) << r.message;
    expect_consistent(A, B, Q, R, r);

    const MatrixXd G = B * R.inverse() * B.transpose();
    const double scale = 2 * A.norm() * r.X.norm() + r.X.squaredNorm() * G.norm() + Q.norm();
    const double backward = raw_residual(A, B, Q, R, r.X) / scale;
    EXPECT_LT(r.residual, 1e-9) << "||X|| = " << r.X.norm();
    EXPECT_LT(backward, 1e-14) << "||X|| = " << r.X.norm();
    worst_backward = std::max(worst_backward, backward);
    const double absolute = raw_residual(A, B, Q, R, r.X) / std::max(1.0, Q.norm());
    const double floor = eps * scale / std::max(1.0, Q.norm());
    if (floor < 1e-10) {
      EXPECT_LT(absolute, 1e-9) << "||X|| = " << r.X.norm();
      worst_well_scaled = std::max(worst_well_scaled, absolute);
      ++held_to_1e9;
    }
    worst = std::max(worst, r.residual);
    ++tested;
  }
  wallpush::test::record_measured("random systems",
                                  "random systems: %d solved, %d skipped, %d open-loop unstable; "
                                  "absolute residual < 1e-9 required for %d: worst %.3g; worst reported residual %.3g; "
                                  "worst backward error %.3g",
                                  tested, skipped, unstable_plants, held_to_1e9, worst_well_scaled, worst,
                                  worst_backward);
  EXPECT_GE(tested, 190);
  EXPECT_GE(held_to_1e9, 150);
  EXPECT_GE(unstable_plants, 50);
}

// Newton-Kleinman refinement keeps a stiff, badly scaled case accurate.
TEST(Lqr, StiffSeparatedTimeScales) {
  MatrixXd A(3, 3), B(3, 1);
  A << -1e3, 1, 0,
       0, 0, 1,
       0, 0, 1e-3;
  B << 1, 0, 1e-3;
  const MatrixXd Q = MatrixXd::Identity(3, 3);
  const MatrixXd R = MatrixXd::Identity(1, 1);
  const RiccatiResult r = lqr(A, B, Q, R);
  ASSERT_EQ(r.status, RiccatiStatus::ok) << r.message;
  EXPECT_LT(r.residual, 1e-9);
  expect_consistent(A, B, Q, R, r);
}

// 4. Refusals.
TEST(Lqr, UncontrollableUnstableModeIsNotStabilisable) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  const RiccatiResult r = lqr(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  EXPECT_EQ(r.status, RiccatiStatus::not_stabilisable);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("not stabilisable"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("lambda = 1 + 0i"), std::string::npos) << r.message;
  EXPECT_EQ(r.X.size(), 0);
  EXPECT_EQ(r.K.size(), 0);
}

TEST(Lqr, UndetectableImaginaryAxisOscillationIsRefused) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -1, 0;
  B << 0, 1;
  const RiccatiResult r = lqr(A, B, MatrixXd::Zero(2, 2), MatrixXd::Identity(1, 1));
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.status == RiccatiStatus::not_detectable ||
              r.status == RiccatiStatus::no_solution)
      << static_cast<int>(r.status);
  EXPECT_FALSE(r.message.empty());
}

TEST(Lqr, BadInput) {
  const MatrixXd A = MatrixXd::Identity(1, 1), B = MatrixXd::Identity(1, 1);
  const MatrixXd Q = MatrixXd::Identity(1, 1);
  {
    const RiccatiResult r = lqr(A, B, Q, MatrixXd::Zero(1, 1));  // R = [[0]]
    EXPECT_EQ(r.status, RiccatiStatus::bad_input);
    EXPECT_NE(r.message.find("R"), std::string::npos) << r.message;
  }
  {
    MatrixXd An(2, 2);
    An << 0, std::numeric_limits<double>::quiet_NaN(), 0, 0;
    const RiccatiResult r =
        lqr(An, MatrixXd::Ones(2, 1), MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
    EXPECT_EQ(r.status, RiccatiStatus::bad_input);
    EXPECT_NE(r.message.find("A"), std::string::npos) << r.message;
  }
  {  // wrong sizes
    EXPECT_EQ(lqr(MatrixXd::Identity(2, 2), MatrixXd::Ones(3, 1), MatrixXd::Identity(2, 2),
                  MatrixXd::Identity(1, 1)).status,
              RiccatiStatus::bad_input);
    EXPECT_EQ(lqr(MatrixXd::Identity(2, 2), MatrixXd::Ones(2, 1), MatrixXd::Identity(3, 3),
                  MatrixXd::Identity(1, 1)).status,
              RiccatiStatus::bad_input);
    EXPECT_EQ(lqr(MatrixXd::Identity(2, 2), MatrixXd::Ones(2, 1), MatrixXd::Identity(2, 2),
                  MatrixXd::Identity(2, 2)).status,
              RiccatiStatus::bad_input);
    EXPECT_EQ(lqr(MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(0, 0), MatrixXd::Identity(1, 1)).status,
              RiccatiStatus::bad_input);
  }
  {  // Q indefinite, Q asymmetric, R asymmetric
    MatrixXd Qi(1, 1);
    Qi << -1;
    EXPECT_EQ(lqr(A, B, Qi, MatrixXd::Identity(1, 1)).status, RiccatiStatus::bad_input);
    MatrixXd Qa(2, 2);
    Qa << 1, 0.5, 0, 1;
    EXPECT_EQ(lqr(MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2), Qa,
                  MatrixXd::Identity(2, 2)).status,
              RiccatiStatus::bad_input);
    EXPECT_EQ(lqr(MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2),
                  Qa).status,
              RiccatiStatus::bad_input);
  }
  {  // infinity in B
    MatrixXd Bi(1, 1);
    Bi << std::numeric_limits<double>::infinity();
    EXPECT_EQ(lqr(A, Bi, Q, MatrixXd::Identity(1, 1)).status, RiccatiStatus::bad_input);
  }
}

// 5. The PBH helper on its own.
TEST(Lqr, StabilisabilityProblem) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;  // double integrator, force on the second state: controllable
  B << 0, 1;
  EXPECT_EQ(stabilisability_problem(A, B), "");

  MatrixXd A2(2, 2), B2(2, 1);
  A2 << 1, 0, 0, -1;
  B2 << 0, 1;
  const std::string msg = stabilisability_problem(A2, B2);
  EXPECT_FALSE(msg.empty());
  EXPECT_NE(msg.find("not stabilisable"), std::string::npos) << msg;

  // An uncontrollable but stable mode is fine (stabilisable, not controllable).
  MatrixXd A3(2, 2), B3(2, 1);
  A3 << -1, 0, 0, 1;
  B3 << 0, 1;
  EXPECT_EQ(stabilisability_problem(A3, B3), "");
  // Bad sizes give a message instead of an assertion.
  EXPECT_FALSE(stabilisability_problem(MatrixXd::Identity(2, 2), MatrixXd::Ones(3, 1)).empty());
}
