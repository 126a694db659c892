// wallpush/fit/gmm.cpp: the filters, evaluation points, whitening, parameter bookkeeping,
// two-step solve, diagnostics and J test both inertia fits share (see gmm.hpp).
#include "wallpush/fit/gmm.hpp"

#include "wallpush/error.hpp"  // format_number

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <tuple>
#include <unsupported/Eigen/SpecialFunctions>

#include "wallpush/fit/solver_interrupt.hpp"

namespace wallpush::fit {

std::pair<double, double> hold_weights(Discretisation d) {
  return d == Discretisation::euler ? std::pair{1.0, 0.0} : std::pair{0.5, 0.5};
}

Kernel::Kernel(int half, double step, Discretisation d) : m(half), h(step) {
  std::tie(w_prev, w_next) = hold_weights(d);
  double sum = 0;
  for (int j = -m; j <= m; ++j) {
    c.push_back(1.0 + std::cos(std::numbers::pi * j / (m + 1)));
    sum += c.back();
  }
  for (double& v : c) v /= sum;
  for (const double v : c) {
    c_prev.push_back(v * w_prev);
    c_next.push_back(v * w_next);
  }
  w.assign(c.size() + 2, 0.0);
  for (std::size_t j = 0; j < c.size(); ++j) {
    w[j] += c[j] / (h * h);
    w[j + 1] -= 2 * c[j] / (h * h);
    w[j + 2] += c[j] / (h * h);
  }
}

namespace {

/// F's sum at one window p = &g[k - m - 1] (gmm.hpp), in one fixed order: acc += c_-,j p_j +
/// c_+,j p_{j+1}. Without the taps on g_{k+j} (Next false: euler's w_+ = 0, whose c_+,j p_{j+1}
/// are zeros) acc += c_-,j p_j, the same bits for finite samples (adding a zero changes no
/// nonzero sum, and acc, from +0, is never -0) at half the multiply-adds.
template <bool Next>
double tap_sum(const Kernel& kn, const double* p) {
  double acc = 0;
  for (std::size_t j = 0; j < kn.c.size(); ++j) {
    if constexpr (Next) acc += kn.c_prev[j] * p[j] + kn.c_next[j] * p[j + 1];
    else acc += kn.c_prev[j] * p[j];
  }
  return acc;
}

/// F at several windows (Kernel::smooth), four sums interleaved in registers, each in
/// tap_sum's order.
template <bool Next>
void tap_sums(const Kernel& kn, std::span<const double* const> windows, double* out) {
  const std::size_t n = windows.size(), taps = kn.c.size();
  const double *cprev = kn.c_prev.data(), *cnext = kn.c_next.data();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const double *p0 = windows[i], *p1 = windows[i + 1], *p2 = windows[i + 2], *p3 = windows[i + 3];
    double a0 = 0, a1 = 0, a2 = 0, a3 = 0;
    for (std::size_t j = 0; j < taps; ++j) {
      const double cp = cprev[j];
      if constexpr (Next) {
        const double cn = cnext[j];
        a0 += cp * p0[j] + cn * p0[j + 1];
        a1 += cp * p1[j] + cn * p1[j + 1];
        a2 += cp * p2[j] + cn * p2[j + 1];
        a3 += cp * p3[j] + cn * p3[j + 1];
      } else {
        a0 += cp * p0[j];
        a1 += cp * p1[j];
        a2 += cp * p2[j];
        a3 += cp * p3[j];
      }
    }
    out[i] = a0, out[i + 1] = a1, out[i + 2] = a2, out[i + 3] = a3;
  }
  for (; i < n; ++i) out[i] = tap_sum<Next>(kn, windows[i]);
}

}  // namespace

double Kernel::smooth(std::span<const double> x, std::size_t k) const {
  const double* p = x.data() + k - static_cast<std::size_t>(m) - 1;
  return w_next == 0 ? tap_sum<false>(*this, p) : tap_sum<true>(*this, p);
}

void Kernel::smooth(std::span<const double* const> windows, double* out) const {
  if (w_next == 0) tap_sums<false>(*this, windows, out);
  else tap_sums<true>(*this, windows, out);
}

double Kernel::second(std::span<const double> x, std::size_t k) const {
  const double* p = x.data() + k - static_cast<std::size_t>(m) - 1;
  double acc = 0;
  for (std::size_t j = 0; j < w.size(); ++j) acc += w[j] * p[j];
  return acc;
}

double Kernel::centred(std::span<const double> x, std::size_t k) const {
  const double* p = x.data() + k - static_cast<std::size_t>(m);
  double acc = 0;
  for (std::size_t j = 0; j < c.size(); ++j) acc += c[j] * p[j];
  return acc;
}

double Kernel::first(std::span<const double> x, std::size_t k) const {
  const double* p = x.data() + k - static_cast<std::size_t>(m) - 1;
  double acc = 0;
  for (std::size_t j = 0; j < c.size(); ++j) acc += c[j] * (p[j + 2] - p[j]);
  return acc / (2 * h);
}

int kernel_half_width(const logs::Log& log, const InertiaFitOptions& opt) {
  return std::max(2, static_cast<int>(std::lround(opt.smoothing / log.period())));
}

EvaluationPoints evaluation_points(const logs::Log& log, std::size_t before, std::size_t after, const InertiaFitOptions& opt) {
  const double h = log.period();
  const auto per_block = static_cast<std::size_t>(std::max(1.0, std::round(opt.block / h)));
  const auto dec = static_cast<std::size_t>(std::max(1, opt.decimation));
  EvaluationPoints f;
  for (const auto& seg : log.segments) {
    if (seg.size() < before + after + 1) continue;
    const std::size_t first = seg.begin + before, last = seg.end - after;
    std::size_t block_start = first;
    for (std::size_t k = first; k < last; k += dec) {
      if (k - block_start >= per_block || f.blocks == 0) {
        ++f.blocks;
        block_start = k;
      }
      f.k.push_back(k);
      f.block.push_back(f.blocks - 1);
    }
  }
  return f;
}

ceres::Solver::Options gmm_solver_options(const InertiaFitOptions& opt) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = opt.max_iterations;
  so.num_threads = opt.threads;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  stop_on_interrupt(&so);
  return so;
}

Eigen::MatrixXd moment_whitening(const Eigen::MatrixXd& mb) {
  const auto nb = static_cast<double>(mb.rows());
  const Eigen::Index q = mb.cols();
  const Eigen::RowVectorXd mean = mb.colwise().mean();
  const Eigen::MatrixXd c = mb.rowwise() - mean;
  Eigen::MatrixXd S = c.transpose() * c * (nb / std::max(1.0, nb - 1.0));
  S += 1e-12 * S.diagonal().maxCoeff() * Eigen::MatrixXd::Identity(q, q);
  // U^T U = S^-1:  S = L L^T  ->  U = L^-1.
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  return Eigen::MatrixXd(llt.matrixL().solve(Eigen::MatrixXd::Identity(q, q)));
}

void mark_not_fitted(InertiaFitResult* out, std::span<const int> ids, std::span<const double> values,
                     const FitParameters& params, const std::string& warning, const std::string& note) {
  out->warnings.push_back(warning);
  for (std::size_t j = 0; j < ids.size(); ++j) {
    ParamEstimate& e = out->params[static_cast<std::size_t>(ids[j])];
    e.value = e.lo = e.hi = values[j];
    e.fixed = params[ids[j]].fixed;
    e.estimated = false;
    e.identifiable = e.fixed;
    e.note = e.fixed ? "fixed" : note;
  }
}

void set_estimates(InertiaFitResult* out, std::span<const int> ids, std::span<const double> values,
                   const FitParameters& params) {
  for (std::size_t j = 0; j < ids.size(); ++j) {
    ParamEstimate& e = out->params[static_cast<std::size_t>(ids[j])];
    e.value = e.lo = e.hi = values[j];
    e.fixed = params[ids[j]].fixed;
    e.estimated = !e.fixed;
    if (e.fixed) e.note = "fixed";
  }
}

FreeParameters bound_parameters(ceres::Problem* problem, std::span<const int> ids, std::span<double> values,
                                const FitParameters& params) {
  FreeParameters fitted;
  for (std::size_t j = 0; j < ids.size(); ++j) {
    if (params[ids[j]].fixed) {
      problem->SetParameterBlockConstant(&values[j]);
      continue;
    }
    problem->SetParameterLowerBound(&values[j], 0, 1e-3 * values[j]);
    fitted.index.push_back(static_cast<int>(j));
    fitted.params.push_back(ids[j]);
    fitted.blocks.push_back(&values[j]);
  }
  return fitted;
}

void two_step_solve(const ceres::Solver::Options& options, ceres::Problem* problem, const std::function<void()>& reweight,
                    ceres::Solver::Summary* summary, int* iterations) {
  ceres::Solve(options, problem, summary);  // step 1: S at the starting values
  *iterations += static_cast<int>(summary->iterations.size());
  reweight();                               // step 2: S at step 1's estimate
  ceres::Solve(options, problem, summary);
  *iterations += static_cast<int>(summary->iterations.size());
}

namespace {

/// True for the command scales (a correlation with one makes a parameter not identifiable).
bool is_scale(int p) { return p >= kThrustScale && p <= kTorqueYawScale; }

/// The name of free parameter i, free_params being the free parameters' Param ids.
std::string free_name(const std::vector<int>& free_params, int i) {
  return std::string(param_name(free_params[static_cast<std::size_t>(i)]));
}

/// Ceres' rank-revealing (J^T J)^+ of the free blocks (the GMM covariance, residuals being
/// whitened); zeros and a warning when Ceres cannot compute it.
Eigen::MatrixXd free_covariance(ceres::Problem* problem, const std::vector<double*>& fb, const InertiaFitOptions& opt,
                                InertiaFitResult* out) {
  const int nf = static_cast<int>(fb.size());
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(nf, nf);
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;  // drop directions whose eigenvalue ratio is below the tolerance
  co.min_reciprocal_condition_number = 1e-14;
  co.num_threads = opt.threads;
  ceres::Covariance cov(co);
  std::vector<const double*> cfb(fb.begin(), fb.end());
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t a = 0; a < cfb.size(); ++a)
    for (std::size_t b = a; b < cfb.size(); ++b) pairs.emplace_back(cfb[a], cfb[b]);
  if (cov.Compute(pairs, problem)) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Cm(nf, nf);
    cov.GetCovarianceMatrix(cfb, Cm.data());
    V = Cm;
  } else {
    out->warnings.push_back("Ceres could not compute the covariance; standard deviations are unknown");
  }
  return V;
}

/// J^T J of the free blocks at the solution.
Eigen::MatrixXd jacobian_gram(ceres::Problem* problem, const std::vector<double*>& fb) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = fb;
  ceres::CRSMatrix J;
  problem->Evaluate(eo, nullptr, nullptr, nullptr, &J);
  Eigen::MatrixXd Jd = Eigen::MatrixXd::Zero(J.num_rows, J.num_cols);
  for (int r = 0; r < J.num_rows; ++r)
    for (int i = J.rows[static_cast<std::size_t>(r)]; i < J.rows[static_cast<std::size_t>(r) + 1]; ++i)
      Jd(r, J.cols[static_cast<std::size_t>(i)]) = J.values[static_cast<std::size_t>(i)];
  return Jd.transpose() * Jd;
}

/// The rank, singular values and flat directions of H = J^T J with normalised columns into
/// out->diagnostics; returns which free parameters lie in a flat direction (or have no curvature).
std::vector<bool> flat_parameters(const Eigen::MatrixXd& H, const std::vector<int>& free_params, InertiaFitResult* out) {
  const auto nf = static_cast<int>(H.rows());
  const double hmax = std::max(H.diagonal().maxCoeff(), 1e-300);
  std::vector<bool> flat(static_cast<std::size_t>(nf), false);
  for (int i = 0; i < nf; ++i)
    if (H(i, i) <= 1e-20 * hmax) flat[static_cast<std::size_t>(i)] = true;
  const Eigen::VectorXd d = H.diagonal().cwiseMax(1e-20 * hmax).cwiseSqrt();
  const Eigen::MatrixXd Hn = d.asDiagonal().inverse() * H * d.asDiagonal().inverse();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Hn, Eigen::ComputeFullU);
  const Eigen::VectorXd sv = svd.singularValues();
  for (int i = 0; i < nf; ++i) {
    out->diagnostics.singular_values.push_back(sv[i]);
    if (sv[i] > 1e-10 * std::max(sv[0], 1e-300)) {
      ++out->diagnostics.rank;
      continue;
    }
    std::string dir;
    const Eigen::VectorXd u = svd.matrixU().col(i);
    for (int j = 0; j < nf; ++j) {
      if (std::abs(u[j]) < 0.1) continue;
      flat[static_cast<std::size_t>(j)] = true;
      dir += (dir.empty() ? (u[j] < 0 ? "-" : "") : (u[j] < 0 ? " - " : " + ")) + format_number(std::abs(u[j]), 2) + " " +
             free_name(free_params, j);
    }
    out->diagnostics.flat_directions.push_back(dir);
  }
  return flat;
}

/// What gmm_diagnostics knows of the free parameters after the solve.
struct FreeInference {
  const std::vector<int>& params;        // Param ids
  const Eigen::MatrixXd& V;              // covariance
  const std::vector<bool>& flat;         // in a flat direction
  const std::vector<double>& std_floor;  // optional, one per free parameter
  const std::vector<double>& dof;        // optional, one per free parameter
  std::string name_of(int a) const { return free_name(params, a); }
};

/// Free parameter a's std, interval, the correlated pairs it leads and its identifiability and note.
void assess_parameter(const FreeInference& fi, int a, const InertiaFitOptions& opt,
                      const std::function<std::string(int)>& excited_by, std::size_t blocks, InertiaFitResult* out) {
  const Eigen::MatrixXd& V = fi.V;
  const int pa = fi.params[static_cast<std::size_t>(a)];
  ParamEstimate& e = out->params[static_cast<std::size_t>(pa)];
  e.std = std::sqrt(std::max(0.0, V(a, a)));
  if (!fi.std_floor.empty()) e.std = std::max(e.std, fi.std_floor[static_cast<std::size_t>(a)]);
  if (!fi.dof.empty()) e.dof = fi.dof[static_cast<std::size_t>(a)];
  const double half = e.dof > 0 ? t_quantile_975(e.dof) : 1.96;
  e.lo = e.value - half * e.std;
  e.hi = e.value + half * e.std;
  for (int b = 0; b < static_cast<int>(fi.params.size()); ++b) {
    if (b == a || V(a, a) <= 0 || V(b, b) <= 0) continue;
    const double rho = V(a, b) / std::sqrt(V(a, a) * V(b, b));
    const int pb = fi.params[static_cast<std::size_t>(b)];
    if (std::abs(rho) <= 0.95) continue;
    if (b > a) out->diagnostics.correlated_pairs.push_back(fi.name_of(a) + " ~ " + fi.name_of(b) + ": " + format_number(rho, 3));
    if (is_scale(pb) || is_scale(pa)) {
      e.identifiable = false;
      e.note = "trades off against " + fi.name_of(b) + " (correlation " + format_number(rho, 3) + "): fix one of them";
    }
  }
  if (fi.flat[static_cast<std::size_t>(a)]) {
    e.identifiable = false;
    e.note = "lies in a flat direction of the Jacobian: the log does not determine it";
  } else if (e.identifiable && !(e.std <= opt.excitation_limit * std::abs(e.value))) {
    e.identifiable = false;
    e.note = "too little excitation of " + excited_by(pa) + ": std is " + format_number(100 * e.std / std::abs(e.value), 3) +
             " % of the value";
  }
  if (e.identifiable && e.note.empty())
    e.note = "instrumental-variable GMM, " + std::to_string(blocks) + " blocks of " + format_number(opt.block, 3) + " s";
}

}  // namespace

void gmm_diagnostics(ceres::Problem* problem, const std::vector<double*>& fb, const std::vector<int>& free_params,
                     const InertiaFitOptions& opt, const std::function<std::string(int)>& excited_by, std::size_t blocks,
                     InertiaFitResult* out, const std::vector<double>& std_floor, const std::vector<double>& dof) {
  const int nf = static_cast<int>(fb.size());
  out->diagnostics.free_parameters = nf;
  if (nf == 0) return;
  const Eigen::MatrixXd V = free_covariance(problem, fb, opt, out);
  const std::vector<bool> flat = flat_parameters(jacobian_gram(problem, fb), free_params, out);
  const FreeInference fi{free_params, V, flat, std_floor, dof};
  for (int a = 0; a < nf; ++a) assess_parameter(fi, a, opt, excited_by, blocks, out);
}

double f_distribution_tail(double d1, double d2, double x) {
  if (!(x > 0)) return 1.0;
  return Eigen::numext::betainc(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * x));
}

namespace {
/// The GMM estimate of the free parameters from summed moments A theta - c and the whitening U
/// (fixed parameters at theta's values): least squares on U (A_f theta_f - (c - A_x theta_x)).
struct LinearGmm {
  Eigen::VectorXd theta;
  Eigen::Index rank = 0;
  double objective = 0;
};
LinearGmm linear_gmm(const Eigen::MatrixXd& A, const Eigen::VectorXd& c, const Eigen::MatrixXd& U,
                     const Eigen::VectorXd& theta, const std::vector<int>& free) {
  const auto nf = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd Af(A.rows(), nf);
  Eigen::VectorXd fixed_theta = theta;
  for (Eigen::Index j = 0; j < nf; ++j) {
    Af.col(j) = A.col(free[static_cast<std::size_t>(j)]);
    fixed_theta[free[static_cast<std::size_t>(j)]] = 0;
  }
  const Eigen::VectorXd rhs = U * (c - A * fixed_theta);
  const Eigen::MatrixXd W = U * Af;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  LinearGmm g;
  g.theta = qr.solve(rhs);
  g.rank = qr.rank();
  g.objective = (W * g.theta - rhs).squaredNorm();
  return g;
}

/// theta with its free entries replaced by the estimate `free_values`.
Eigen::VectorXd with_free(Eigen::VectorXd theta, const std::vector<int>& free, const Eigen::VectorXd& free_values) {
  for (std::size_t j = 0; j < free.size(); ++j) theta[free[j]] = free_values[static_cast<Eigen::Index>(j)];
  return theta;
}
}  // namespace

BlockInference::BlockInference(std::vector<BlockMoments> blocks, Eigen::VectorXd theta_hat, std::vector<int> free)
    : blocks_(std::move(blocks)), theta_(std::move(theta_hat)), free_(std::move(free)) {
  if (blocks_.empty()) return;
  const Eigen::Index q = blocks_.front().A.rows();
  values_.resize(static_cast<Eigen::Index>(blocks_.size()), q);
  A_ = Eigen::MatrixXd::Zero(q, theta_.size());
  c_ = Eigen::VectorXd::Zero(q);
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    values_.row(static_cast<Eigen::Index>(b)) = (blocks_[b].A * theta_ - blocks_[b].c).transpose();
    A_ += blocks_[b].A;
    c_ += blocks_[b].c;
  }
  if (blocks_.size() >= 3) U_ = moment_whitening(values_);
  // Exactly identified: as many moments as free parameters, all of them determined.
  if (free_.empty() || q != static_cast<Eigen::Index>(free_.size())) return;
  Eigen::MatrixXd Af(q, q);
  for (std::size_t j = 0; j < free_.size(); ++j) Af.col(static_cast<Eigen::Index>(j)) = A_.col(free_[j]);
  exact_ = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(Af).rank() == q;
}

bool BlockInference::usable() const { return blocks_.size() >= 3 && !free_.empty(); }

std::vector<double> BlockInference::effective_dof() const {
  if (!usable()) return {};
  const auto nb = values_.rows();
  const Eigen::MatrixXd centred = values_.rowwise() - values_.colwise().mean();
  Eigen::MatrixXd D(A_.rows(), static_cast<Eigen::Index>(free_.size()));
  for (std::size_t j = 0; j < free_.size(); ++j) D.col(static_cast<Eigen::Index>(j)) = A_.col(free_[j]);
  // H = (D^T S^-1 D)^-1 D^T S^-1 = (UD)^+ U, by least squares on the whitened system.
  const Eigen::MatrixXd UD = U_ * D;
  const Eigen::MatrixXd H = UD.completeOrthogonalDecomposition().solve(U_);
  const Eigen::MatrixXd scores = centred * H.transpose();  // (T1): row b is s_b^T
  std::vector<double> nu(free_.size(), static_cast<double>(nb - 1));
  for (std::size_t j = 0; j < free_.size(); ++j) {
    const Eigen::VectorXd s2 = scores.col(static_cast<Eigen::Index>(j)).array().square();
    const double sum2 = s2.sum(), sum4 = s2.squaredNorm();
    if (sum4 > 0) nu[j] = std::clamp(3 * sum2 * sum2 / sum4, 1.0, static_cast<double>(nb - 1));  // (T2)
  }
  return nu;
}

Eigen::VectorXd BlockInference::leave_out_estimate(std::size_t left_out) const {
  const Eigen::MatrixXd A = A_ - blocks_[left_out].A;
  const Eigen::VectorXd c = c_ - blocks_[left_out].c;
  // (J1) exactly identified, the weight does not move the estimate; with no more blocks left
  // than moments, S of the remaining blocks is singular: the full log's weight in both cases.
  if (exact_ || values_.rows() - 1 <= values_.cols()) return linear_gmm(A, c, U_, theta_, free_).theta;
  // (J1) over-identified: the fit's two steps on the remaining blocks, started at the estimate.
  const auto remaining = [&](const Eigen::VectorXd& at) {
    Eigen::MatrixXd v(values_.rows() - 1, values_.cols());
    Eigen::Index r = 0;
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      if (b != left_out) v.row(r++) = (blocks_[b].A * at - blocks_[b].c).transpose();
    return v;
  };
  const Eigen::VectorXd step1 = linear_gmm(A, c, moment_whitening(remaining(theta_)), theta_, free_).theta;
  return linear_gmm(A, c, moment_whitening(remaining(with_free(theta_, free_, step1))), theta_, free_).theta;
}

std::vector<double> BlockInference::jackknife_std() const {
  std::vector<double> out(free_.size(), 0.0);
  if (!usable()) return out;
  const auto nb = static_cast<double>(blocks_.size());
  std::vector<Eigen::VectorXd> estimates;  // (J1): theta_(b), block b left out
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free_.size()));
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    if (interrupt_requested()) return out;  // run_fit throws Interrupted: nothing of this is kept
    estimates.push_back(leave_out_estimate(b));
    mean += estimates.back() / nb;
  }
  for (std::size_t j = 0; j < free_.size(); ++j) {
    double ss = 0;
    for (const auto& e : estimates) ss += (e[static_cast<Eigen::Index>(j)] - mean[static_cast<Eigen::Index>(j)]) *
                                          (e[static_cast<Eigen::Index>(j)] - mean[static_cast<Eigen::Index>(j)]);
    out[j] = std::sqrt((nb - 1) / nb * ss);  // (J2)
  }
  return out;
}

SpecificationTest BlockInference::overidentification_test(double alpha, const std::string& instruments) const {
  SpecificationTest t;
  t.alpha = alpha;
  t.instruments = instruments;
  t.blocks = static_cast<int>(blocks_.size());
  if (blocks_.size() < 3) return t;
  // The fixed parameters move to the constant side; J = min over the free ones (least squares).
  const LinearGmm g = linear_gmm(A_, c_, U_, theta_, free_);
  t.moments = static_cast<int>(A_.rows());
  t.parameters = static_cast<int>(g.rank);
  t.df = t.moments - t.parameters;
  if (t.df <= 0 || t.blocks < t.df + 5) return t;
  t.computed = true;
  t.statistic = g.objective;
  const double G = t.blocks, df = t.df;
  t.p_value = f_distribution_tail(df, G - df, t.statistic * (G - df) / (df * (G - 1)));
  t.rejected = t.p_value < alpha;
  return t;
}

double t_quantile_975(double nu) {
  // P(|t_nu| > x) = P(F(1, nu) > x^2) = 0.05, by bisection on [1.959, 12.71] (nu = 1 gives 12.706).
  double lo = 1.959, hi = 12.71;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f_distribution_tail(1, nu, mid * mid) > 0.05 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace wallpush::fit
