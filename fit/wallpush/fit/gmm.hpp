// wallpush/fit/gmm.hpp: what the two inertia fits share (the report's model in inertia_fit.cpp,
// the multibody model in multibody_fit.cpp): the filter pair, the evaluation points and their
// blocks, the whitening of the moment covariance, the parameters' Ceres blocks and estimates,
// the two-step solve, the covariance and identifiability diagnostics of a solved Ceres problem,
// and Hansen's J test of the overidentifying restrictions.
//
// J test (both models). The fit's moments are linear in the parameters theta; per block b of
// `block` seconds, m_b(theta) = A_b theta - c_b. With an augmented instrument set (q moments, more
// than the p free parameters), S the centred block covariance of m_b at the fit's estimate (as in
// the fit's second step) and mbar = sum_b m_b:
//   J = min_theta mbar(theta)^T S^-1 mbar(theta)
// When every moment condition holds, J ~ chi^2(q - p) as the blocks G grow (Hansen 1982); for G
// blocks of Gaussian moments with S their sample covariance, J is exactly Hotelling's statistic of
// the q - p contrasts orthogonal to the parameters,
//   J (G - df) / (df (G - 1)) ~ F(df, G - df),  df = q - p,
// which the p-value uses (with 120 blocks and df = 29 the chi^2 form would reject 3 to 4 times too
// often: E[J] is 1.3 df; tests/fit measured 1.36 df). A model that misses dynamics the data
// contain makes the instruments disagree: J grows with the log's length. `rejected` when
// p < alpha. Not computed when G < df + 5.
//
// Intervals: Student's t with the variance's effective degrees of freedom (both models). The
// block covariance estimates each free parameter's variance from the blocks' contributions to its
// estimate, with H = (D^T S^-1 D)^-1 D^T S^-1 (D = d mbar / d theta, free columns) and m~_b the
// centred block moments at the estimate:
//   (T1) s_b = H m~_b,   V_jj = G/(G-1) sum_b s_bj^2       (= (D^T S^-1 D)^-1_jj, the GMM variance)
// The excitation of a closed-loop identification log comes in bursts (setpoint steps), so a
// parameter's information sits in few blocks and V_jj is itself noisy: with Gaussian s_b of
// variances sigma_b^2 it is sigma^2 chi^2_nu / nu with Satterthwaite's
//   (T2) nu_j = (sum_b sigma_bj^2)^2 / sum_b sigma_bj^4   (Bell and McCaffrey 2002, Imbens and
//        Kolesar 2016), estimated by nu_j = 3 (sum_b s_bj^2)^2 / sum_b s_bj^4 (E s^4 = 3 sigma^4),
//        in [1, G - 1]; heavier-tailed contributions give fewer degrees of freedom, as they should.
//   (T3) the 95 % interval: value -+ t_{0.975, nu_j} std.
// The same bursts give the blocks that carry the information leverage over the estimate, so
// their residuals at the estimate are smaller than their errors and (T1) is biased low, by about
// 1/nu in variance. The block jackknife (Quenouille, Tukey; the CR3 cluster variance) undoes it
// to first order, and the reported std is at least its:
//   (J1) theta_(b) = the fit's estimate without block b: exactly identified (as many moments as
//        free parameters, all determined: the report's model with its command scales fixed, the
//        default, or only torque_yaw_scale free), the GMM estimate of the remaining blocks with
//        the full log's weight (no weight can move it); over-identified (the exact model's 32
//        moments; the report's with a free torque_roll or torque_pitch scale, which enters two
//        axes), the fit's two steps on the remaining blocks started at the estimate: step 1 with
//        S of the remaining blocks at theta^, step 2 with S at step 1's (the full log's weight
//        when no more blocks than moments remain: their S is singular),
//   (J2) std_j = sqrt((G-1)/G sum_b (theta_(b)j - mean_b theta_(b)j)^2).
// Re-estimating S in (J1) is what the two-step covariance (D^T S^-1 D)^-1 misses with many
// moments: S^-1 from G blocks of q moments is noisy (a measure of it: its inverse-Wishart mean
// is (G-1)/(G-q-2) times Sigma^-1, 1.38 for 32 moments in 120 blocks), and the dispersion of
// the weight's shape moves the estimate (Windmeijer 2005). The re-estimating jackknife puts that
// movement in the std; its variance is biased upwards (Efron and Stein 1981), so the exact
// model's intervals are conservative (their coverage: fit/README.md).
// (T2)'s nu is small where the excitation comes in bursts: on the rigid identification log a
// parameter's information sits in a few dozen of the 120 blocks, so -+ 1.96 std under-covers
// and the t quantile does not.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/logs/log.hpp"


namespace wallpush::fit {

/// The filter pair of the formula blocks: a raised-cosine kernel c_j (j = -m..m, sum 1) for the
/// right-hand sides, F[g]_k = sum_j c_j (w_- g_{k+j-1} + w_+ g_{k+j}), and the matching
/// second-difference filter for the angles, D2[y]_k = sum_j c_j (y_{k+j+1} - 2 y_{k+j} + y_{k+j-1}) / h^2.
/// The hold weights (w_-, w_+) follow how the log's samples came from the accelerations
/// (Discretisation, D0-D2 in inertia_fit.hpp), so that D2[y] = F[y''] exactly with no smoothing
/// error: (1, 0) for explicit Euler, (1/2, 1/2) for a continuous plant with held accelerations.
struct Kernel {
  int m = 0;
  double h = 0;
  double w_prev = 1, w_next = 0;  // w_-, w_+ (hold_weights)
  std::vector<double> c, w;  // c: j = -m..m; w = c * [1, -2, 1] / h^2: j = -m-1..m+1
  std::vector<double> c_prev, c_next;  // c * w_-, c * w_+: F's taps on g_{k+j-1} and g_{k+j}
  Kernel(int half, double step, Discretisation d);
  /// Samples needed on each side of k.
  std::size_t reach() const { return static_cast<std::size_t>(m) + 1; }
  /// F[x](k) (reads k-m-1..k+m; with euler's weights, w_+ = 0, only k-m-1..k+m-1: the zero taps
  /// on g_{k+j} are skipped, the same bits for finite x).
  double smooth(std::span<const double> x, std::size_t k) const;
  /// F of several arrays at once, out[i] = F[x_i](k_i), given the first sample each reads,
  /// windows[i] = &x_i[k_i - m - 1]: each sum in smooth()'s order (the same bits), the sums
  /// interleaved (so one addition's latency does not bound each step).
  void smooth(std::span<const double* const> windows, double* out) const;
  /// D2[x](k) (reads k-m-1..k+m+1), 1/s^2 times x's unit.
  double second(std::span<const double> x, std::size_t k) const;
  /// sum_j c_j x_{k+j} (reads k-m..k+m): the smoothed value at k.
  double centred(std::span<const double> x, std::size_t k) const;
  /// sum_j c_j (x_{k+j+1} - x_{k+j-1}) / 2h (reads k-m-1..k+m+1): the smoothed rate, 1/s times x's unit.
  double first(std::span<const double> x, std::size_t k) const;
};

/// The weights (w_-, w_+) of g_{i-1} and g_i that make the second difference of sampled angles
/// exact (D1, D2 in inertia_fit.hpp): euler (1, 0), zoh (1/2, 1/2).
std::pair<double, double> hold_weights(Discretisation d);

/// The kernel's half-width m in samples for the log's period: max(2, smoothing / h).
int kernel_half_width(const logs::Log& log, const InertiaFitOptions& opt);

/// Where the moments are evaluated: every `decimation`-th sample k of each segment with
/// `before` samples before it and `after` after it, and the block (of `block` seconds) of each.
struct EvaluationPoints {
  std::vector<std::size_t> k, block;
  std::size_t blocks = 0;
};
EvaluationPoints evaluation_points(const logs::Log& log, std::size_t before, std::size_t after, const InertiaFitOptions& opt);

/// The Ceres options of both fits' solves (dense QR, tolerances 1e-12, silent).
ceres::Solver::Options gmm_solver_options(const InertiaFitOptions& opt);

/// U with U^T U = S^-1, S the centred covariance of the rows of `block_values` (one row per
/// block, one column per moment) times nb / (nb - 1) (see inertia_fit.hpp).
Eigen::MatrixXd moment_whitening(const Eigen::MatrixXd& block_values);

/// The warning of a fit whose log's segments are too short for the filters and instruments.
inline constexpr const char* kSegmentsTooShort =
    "the log's gap-free segments are too short for the filter and instruments: nothing fitted";

/// Records a fit that could not run: the warning, and the parameters `ids` (Param ids) at
/// `values` into out->params, none estimated, each fixed ("fixed") or not fitted (`note`).
void mark_not_fitted(InertiaFitResult* out, std::span<const int> ids, std::span<const double> values,
                     const FitParameters& params, const std::string& warning, const std::string& note);

/// Records the parameters `ids` (Param ids) at `values` into out->params: the interval at the
/// value, fixed ones noted "fixed", the others estimated (gmm_diagnostics adds their std).
void set_estimates(InertiaFitResult* out, std::span<const int> ids, std::span<const double> values,
                   const FitParameters& params);

/// The free parameters of a fit's Ceres problem, in the order of its parameters.
struct FreeParameters {
  std::vector<int> index;       ///< their positions among the fit's parameters
  std::vector<int> params;      ///< their Param ids
  std::vector<double*> blocks;  ///< their Ceres parameter blocks
};

/// Holds the fixed parameters among `ids` (Param ids, Ceres blocks &values[j]) constant and
/// bounds the free ones below by 1e-3 of their starting value; returns the free ones.
FreeParameters bound_parameters(ceres::Problem* problem, std::span<const int> ids, std::span<double> values,
                                const FitParameters& params);

/// Both fits' two-step GMM solve: step 1, then `reweight` (S at step 1's estimate), then step
/// 2; `summary` is step 2's, both steps' iterations are added to *iterations.
void two_step_solve(const ceres::Solver::Options& options, ceres::Problem* problem, const std::function<void()>& reweight,
                    ceres::Solver::Summary* summary, int* iterations);

/// After the solve: standard deviations and 95 % intervals from Ceres' rank-revealing covariance,
/// the rank, flat directions and correlated pairs of the normalised Jacobian, and each free
/// parameter's identifiability and note into out->params and out->diagnostics. `free_blocks`:
/// the Ceres blocks of the free parameters `free_params` (Param ids); `excited_by(p)`: what
/// excites parameter p, for the note ("the roll axis"); `blocks`: the fit's block count;
/// `std_floor` (optional, one per free parameter): a standard deviation the reported one is at
/// least (both fits' block jackknife, J1-J2); `dof` (optional, one per free parameter): the
/// effective degrees of freedom of (T2), the intervals then (T3), else value -+ 1.96 std.
void gmm_diagnostics(ceres::Problem* problem, const std::vector<double*>& free_blocks, const std::vector<int>& free_params,
                     const InertiaFitOptions& opt, const std::function<std::string(int)>& excited_by, std::size_t blocks,
                     InertiaFitResult* out, const std::vector<double>& std_floor = {}, const std::vector<double>& dof = {});

/// Linear moments of one block: m_b(theta) = A theta - c (theta: every parameter of the fit).
struct BlockMoments {
  Eigen::MatrixXd A;
  Eigen::VectorXd c;
};

/// The block inference of a GMM fit whose moments are linear in theta (both fits' are): the
/// blocks' moments at the estimate theta_hat (all parameters), their sums and the whitening of
/// their covariance computed once, and from them the jackknife (J1-J2), the effective degrees
/// of freedom (T1-T2) and the J test of the formula block above. `free`: the indices of the
/// free parameters in theta.
class BlockInference {
 public:
  BlockInference(std::vector<BlockMoments> blocks, Eigen::VectorXd theta_hat, std::vector<int> free);
  /// (J1)-(J2): the free parameters' jackknife standard deviations (zeros with fewer than 3
  /// blocks, or when the interrupt request is set: run_fit then throws Interrupted).
  std::vector<double> jackknife_std() const;
  /// (T1)-(T2): each free parameter's effective degrees of freedom, G - 1 when every block
  /// contributes alike; empty with fewer than 3 blocks.
  std::vector<double> effective_dof() const;
  /// The J test at level alpha; `instruments` describes the instruments for fit.json.
  SpecificationTest overidentification_test(double alpha, const std::string& instruments) const;

 private:
  bool usable() const;
  Eigen::VectorXd leave_out_estimate(std::size_t left_out) const;  ///< (J1), the free parameters
  std::vector<BlockMoments> blocks_;
  Eigen::VectorXd theta_;
  std::vector<int> free_;
  Eigen::MatrixXd values_, A_, U_;  ///< m_b(theta_hat) (rows), sum_b A_b, U^T U = S^-1
  Eigen::VectorXd c_;               ///< sum_b c_b
  bool exact_ = false;              ///< exactly identified: q = free parameters = rank of their columns
};

/// (T3): t_{0.975, nu}, the half-width of a 95 % interval in standard deviations for a variance
/// of nu degrees of freedom (nu >= 1; 1.959964 as nu grows).
double t_quantile_975(double nu);

/// P(F(d1, d2) > x), the F distribution's upper tail (regularised incomplete beta).
double f_distribution_tail(double d1, double d2, double x);


}  // namespace wallpush::fit
