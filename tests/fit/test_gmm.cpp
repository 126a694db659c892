// tests/fit/test_gmm.cpp: the intervals' pieces of gmm.hpp against known answers: Student's t
// quantile (T3) against tabulated values, the effective degrees of freedom (T2) and the block
// jackknife (J1-J2) on the estimate of a mean, where both have closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "wallpush/fit/gmm.hpp"

namespace wallpush::fit {
namespace {

/// The blocks of the GMM estimate of a mean: m_b(theta) = theta - x_b (A_b = [1], c_b = x_b),
/// so theta_hat is the mean of the x_b.
std::vector<BlockMoments> mean_blocks(const std::vector<double>& x) {
  std::vector<BlockMoments> b(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    b[i].A = Eigen::MatrixXd::Ones(1, 1);
    b[i].c = Eigen::VectorXd::Constant(1, x[i]);
  }
  return b;
}

double mean_of(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v / static_cast<double>(x.size());
  return m;
}

TEST(Gmm, TQuantileIsTheTabulatedOne) {
  // scipy.stats.t.ppf(0.975, nu).
  EXPECT_NEAR(t_quantile_975(1), 12.7062047, 1e-6);
  EXPECT_NEAR(t_quantile_975(2), 4.30265273, 1e-6);
  EXPECT_NEAR(t_quantile_975(10), 2.22813885, 1e-6);
  EXPECT_NEAR(t_quantile_975(30), 2.04227246, 1e-6);
  EXPECT_NEAR(t_quantile_975(119), 1.98009988, 1e-6);
  EXPECT_NEAR(t_quantile_975(1e7), 1.95996422, 1e-6);
  EXPECT_NEAR(t_quantile_975(25.5), 2.05749283, 1e-6);  // between nu = 25 (2.05954) and 26 (2.05553)
}

TEST(Gmm, EffectiveDegreesOfFreedomCountTheBlocksThatCarryTheEstimate) {
  // (T2) on the mean: s_b = -(x_b - mean) / G, nu = 3 (sum d^2)^2 / sum d^4, d = x_b - mean.
  // Equal contributions (+-1, mean 0): 3 G, clamped to G - 1.
  std::vector<double> x(100);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = i % 2 ? 1.0 : -1.0;
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, mean_of(x));
  EXPECT_DOUBLE_EQ(effective_dof(mean_blocks(x), theta, {0})[0], 99.0);
  // One block carries it: x = (10, 0, ..., 0), d = (9.9, -0.1 x 99): sum d^2 = 99, sum d^4 =
  // 9605.9601 + 99e-4, nu = 3 x 99^2 / 9605.97 = 3.0609 (by hand).
  std::vector<double> y(100, 0.0);
  y[0] = 10;
  EXPECT_NEAR(effective_dof(mean_blocks(y), Eigen::VectorXd::Constant(1, mean_of(y)), {0})[0], 3.0609, 1e-4);
  // Gaussian contributions from 1000 of 4000 blocks (the rest exactly at the mean's truth 0):
  // nu near 1000 (the estimator's relative sd is about 0.6 / sqrt(1000 / 30) = 0.1 here; a
  // count of all 4000 blocks would be 4 times that).
  std::mt19937_64 gen(7);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> z(4000, 0.0);
  for (std::size_t i = 0; i < z.size(); i += 4) z[i] = n(gen);
  const double nu = effective_dof(mean_blocks(z), Eigen::VectorXd::Constant(1, mean_of(z)), {0})[0];
  EXPECT_GT(nu, 750);
  EXPECT_LT(nu, 1250);
}

TEST(Gmm, BlockJackknifeOfAMeanIsItsStandardError) {
  // (J1)-(J2) on the mean is sd(x) / sqrt(G) exactly (the sample sd with G - 1).
  std::mt19937_64 gen(11);
  std::gamma_distribution<double> g(2.0, 1.5);
  std::vector<double> x(57);
  for (double& v : x) v = g(gen);
  const double m = mean_of(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  const double se = std::sqrt(ss / (x.size() - 1.0) / static_cast<double>(x.size()));
  const double jk = block_jackknife_std(mean_blocks(x), Eigen::VectorXd::Constant(1, m), {0})[0];
  EXPECT_NEAR(jk / se, 1.0, 1e-12);
}

TEST(Gmm, BlockJackknifeOfARatioLeavesEachBlockOut) {
  // A just-identified ratio, m_b = a_b theta - c_b: theta_(b) = (C - c_b) / (A - a_b) in closed
  // form; blocks of very different weight (the leverage the jackknife accounts for).
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  std::normal_distribution<double> n(0, 0.2);
  std::vector<BlockMoments> b(40);
  double A = 0, C = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double a = i % 10 == 0 ? 20 * u(gen) : u(gen);
    b[i].A = Eigen::MatrixXd::Constant(1, 1, a);
    b[i].c = Eigen::VectorXd::Constant(1, 0.4 * a + n(gen) * std::sqrt(a));
    A += a;
    C += b[i].c[0];
  }
  std::vector<double> loo;
  double mean = 0;
  for (const auto& bb : b) {
    loo.push_back((C - bb.c[0]) / (A - bb.A(0, 0)));
    mean += loo.back() / static_cast<double>(b.size());
  }
  double ss = 0;
  for (double v : loo) ss += (v - mean) * (v - mean);
  const double expected = std::sqrt((b.size() - 1.0) / static_cast<double>(b.size()) * ss);
  EXPECT_NEAR(block_jackknife_std(b, Eigen::VectorXd::Constant(1, C / A), {0})[0] / expected, 1.0, 1e-10);
}

}  // namespace
}  // namespace wallpush::fit
