// tests/fit/test_gmm.cpp: the intervals' pieces of gmm.hpp against known answers: Student's t
// quantile (T3) against tabulated values, the effective degrees of freedom (T2) and the block
// jackknife (J1-J2) on the estimate of a mean and of a ratio, where both have closed forms, and
// the over-identified jackknife's two steps against the same two steps written out for one
// parameter and two moments.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "wallpush/fit/gmm.hpp"

namespace wallpush::logs {}     // (declared: the using-directives below)
namespace wallpush::sensors {}

namespace wallpush::fit {
namespace {
using namespace wallpush::logs;     // the lab log the fit reads
using namespace wallpush::sensors;  // the simulator's lab logs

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
  EXPECT_DOUBLE_EQ(BlockInference(mean_blocks(x), theta, {0}).effective_dof()[0], 99.0);
  // One block carries it: x = (10, 0, ..., 0), d = (9.9, -0.1 x 99): sum d^2 = 99, sum d^4 =
  // 9605.9601 + 99e-4, nu = 3 x 99^2 / 9605.97 = 3.0609 (by hand).
  std::vector<double> y(100, 0.0);
  y[0] = 10;
  EXPECT_NEAR(BlockInference(mean_blocks(y), Eigen::VectorXd::Constant(1, mean_of(y)), {0}).effective_dof()[0], 3.0609, 1e-4);
  // Gaussian contributions from 1000 of 4000 blocks (the rest exactly at the mean's truth 0):
  // nu near 1000 (the estimator's relative sd is about 0.6 / sqrt(1000 / 30) = 0.1 here; a
  // count of all 4000 blocks would be 4 times that).
  std::mt19937_64 gen(7);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> z(4000, 0.0);
  for (std::size_t i = 0; i < z.size(); i += 4) z[i] = n(gen);
  const double nu = BlockInference(mean_blocks(z), Eigen::VectorXd::Constant(1, mean_of(z)), {0}).effective_dof()[0];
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
  const double jk = BlockInference(mean_blocks(x), Eigen::VectorXd::Constant(1, m), {0}).jackknife_std()[0];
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
  EXPECT_NEAR(BlockInference(b, Eigen::VectorXd::Constant(1, C / A), {0}).jackknife_std()[0] / expected, 1.0, 1e-10);
}


/// One parameter from two moments m_b = a_b theta - c_b, written out: block b is (a_b0, a_b1,
/// c_b0, c_b1).
using Block2 = std::array<double, 4>;
/// S(theta)^-1 of the blocks `use` up to a positive factor (2 x 2 inverse by hand, the factor
/// n / (n - 1) / det cancels in the estimate): (w00, w01, w11).
std::array<double, 3> weight(const std::vector<Block2>& blocks, const std::vector<std::size_t>& use, double at) {
  const double n = static_cast<double>(use.size());
  double m0 = 0, m1 = 0;
  for (std::size_t b : use) m0 += (blocks[b][0] * at - blocks[b][2]) / n, m1 += (blocks[b][1] * at - blocks[b][3]) / n;
  double s00 = 0, s01 = 0, s11 = 0;
  for (std::size_t b : use) {
    const double d0 = blocks[b][0] * at - blocks[b][2] - m0, d1 = blocks[b][1] * at - blocks[b][3] - m1;
    s00 += d0 * d0, s01 += d0 * d1, s11 += d1 * d1;
  }
  return {s11, -s01, s00};
}
/// theta(W) = a^T W c / a^T W a with a = sum a_b, c = sum c_b over `use`.
double estimate(const std::vector<Block2>& blocks, const std::vector<std::size_t>& use, const std::array<double, 3>& w) {
  double a0 = 0, a1 = 0, c0 = 0, c1 = 0;
  for (std::size_t b : use) a0 += blocks[b][0], a1 += blocks[b][1], c0 += blocks[b][2], c1 += blocks[b][3];
  return (a0 * (w[0] * c0 + w[1] * c1) + a1 * (w[1] * c0 + w[2] * c1)) / (a0 * (w[0] * a0 + w[1] * a1) + a1 * (w[1] * a0 + w[2] * a1));
}
/// The two steps: W = S(start)^-1, then W = S(step 1)^-1.
double two_step(const std::vector<Block2>& blocks, const std::vector<std::size_t>& use, double start) {
  return estimate(blocks, use, weight(blocks, use, estimate(blocks, use, weight(blocks, use, start))));
}
/// (J2) of leave-one-out estimates.
double jackknife(const std::vector<double>& loo) {
  double mean = 0, ss = 0;
  for (double v : loo) mean += v / static_cast<double>(loo.size());
  for (double v : loo) ss += (v - mean) * (v - mean);
  return std::sqrt((loo.size() - 1.0) / static_cast<double>(loo.size()) * ss);
}

TEST(Gmm, OverIdentifiedJackknifeReEstimatesTheWeight) {
  // (J1) with two moments for one parameter: each theta_(b) is the two steps on the other blocks,
  // started at the estimate. The moments' noise differs between the two and between the blocks
  // (every 7th block three times noisier in the first), so the weight matters: a jackknife
  // holding the full log's weight (the former J1) differs by 2.1 %, one with a single step
  // (S at the estimate only) by 1.1 %. A second parameter, fixed, goes to the constant side.
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  std::normal_distribution<double> n(0, 1);
  std::vector<Block2> raw(30);
  std::vector<BlockMoments> b(raw.size());
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const double a0 = u(gen), a1 = u(gen), noise = i % 7 == 0 ? 3.0 : 1.0;
    raw[i] = {a0, a1, 0.7 * a0 + 0.05 * noise * n(gen), 0.7 * a1 + 0.3 * n(gen)};
    b[i].A = (Eigen::MatrixXd(2, 1) << a0, a1).finished();
    b[i].c = (Eigen::VectorXd(2) << raw[i][2], raw[i][3]).finished();
    all.push_back(i);
  }
  const double theta = two_step(raw, all, two_step(raw, all, 1.0));
  const std::array<double, 3> full = weight(raw, all, theta);
  std::vector<double> loo, held, one_step;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    std::vector<std::size_t> rest;
    for (std::size_t i : all)
      if (i != k) rest.push_back(i);
    loo.push_back(two_step(raw, rest, theta));
    held.push_back(estimate(raw, rest, full));
    one_step.push_back(estimate(raw, rest, weight(raw, rest, theta)));
  }
  const double jk = BlockInference(b, Eigen::VectorXd::Constant(1, theta), {0}).jackknife_std()[0];
  EXPECT_NEAR(jk / jackknife(loo), 1.0, 1e-9);
  EXPECT_GT(std::abs(jk / jackknife(held) - 1.0), 0.015);
  EXPECT_GT(std::abs(jk / jackknife(one_step) - 1.0), 0.008);
  // The same blocks with a fixed second parameter theta_2 = 0.3 whose columns d_b are added to
  // A and d_b theta_2 to c: its moments are the first's, the jackknife the same.
  std::vector<BlockMoments> b2 = b;
  for (std::size_t i = 0; i < b2.size(); ++i) {
    const Eigen::Vector2d d(u(gen), -u(gen));
    b2[i].A.conservativeResize(2, 2);
    b2[i].A.col(1) = d;
    b2[i].c += 0.3 * d;
  }
  EXPECT_NEAR(BlockInference(b2, Eigen::Vector2d(theta, 0.3), {0}).jackknife_std()[0] / jk, 1.0, 1e-9);
}

}  // namespace
}  // namespace wallpush::fit
