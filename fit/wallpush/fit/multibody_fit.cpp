// wallpush/fit/multibody_fit.cpp: the instrumental-variable GMM fit of the exact model's
// principal inertias (see the formula block in multibody_fit.hpp).
#include "wallpush/fit/multibody_fit.hpp"

#include "wallpush/error.hpp"  // format_number

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "wallpush/fit/gmm.hpp"
#include "wallpush/multibody/multibody_coordinates.hpp"
#include "wallpush/multibody/multibody_plant.hpp"

namespace wallpush::fit {

namespace mb = wallpush::multibody;

namespace {

/// (K1) at one state: M(q, I) = M_m + sum_j I_j M_j, M_m = m Jv^T Jv, (M_j)_il = b_i[j] b_l[j].
struct MassMatrix {
  double Mm[4][4] = {}, Mj[3][4][4] = {};
  template <class T>
  T entry(int i, int l, const T* I) const {
    T v(Mm[i][l]);
    for (int j = 0; j < 3; ++j) v += I[j] * Mj[j][i][l];
    return v;
  }
};

MassMatrix mass_matrix(const std::array<double, mb::kMultibodyStateSize>& x, const mb::MultibodyCoefficients<double>& c) {
  const auto k = mb::multibody_kinematics<double>(x, c.contact_distance);
  // The body components b_i = R^T a_i of the joint axes, Jv_1 = a_1 x p, Jv_2 = a_2 x p.
  const mb::Vec3<double>* a[4] = {&k.a1, &k.a2, &k.a3, &k.a4};
  mb::Vec3<double> b[4];
  for (int i = 0; i < 4; ++i) b[i] = mb::mul_transposed(k.R, *a[i]);
  const mb::Vec3<double> Jv[2] = {mb::cross(k.a1, k.p), mb::cross(k.a2, k.p)};
  MassMatrix M;
  for (int i = 0; i < 4; ++i)
    for (int l = 0; l < 4; ++l) {
      if (i < 2 && l < 2) M.Mm[i][l] = c.mass * mb::dot(Jv[i], Jv[l]);
      for (int j = 0; j < 3; ++j) M.Mj[j][i][l] = b[i][j] * b[l][j];
    }
  return M;
}

}  // namespace

KaneTerms kane_terms(const std::array<double, mb::kMultibodyStateSize>& x, const std::array<double, 4>& qdd, double thrust,
                     double tau_x, double tau_y, double tau_z, const mb::MultibodyCoefficients<double>& c) {
  using J3 = ceres::Jet<double, 3>;
  const MassMatrix M = mass_matrix(x, c);
  KaneTerms out;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t l = 0; l < 4; ++l) {
      out.inertial[0][i] += M.Mm[i][l] * qdd[l];
      for (std::size_t j = 0; j < 3; ++j) out.inertial[j + 1][i] += M.Mj[j][i][l] * qdd[l];
    }
  // (K2): f = M(q, I) q''(I) on jets in I (exact: f is linear in I).
  const mb::MultibodyCoefficients<J3> cj{J3(c.mass),          J3(c.contact_distance), J3(c.gravity),
                                         J3(c.inertia_roll, 0), J3(c.inertia_pitch, 1), J3(c.inertia_yaw, 2)};
  const auto kj = mb::multibody_kinematics<J3>(x, cj.contact_distance);
  const auto acc = mb::multibody_accelerations<J3>(x, J3(thrust), J3(tau_x), J3(tau_y), J3(tau_z), cj, kj);
  const J3 I[3] = {cj.inertia_roll, cj.inertia_pitch, cj.inertia_yaw};
  for (int i = 0; i < 4; ++i) {
    J3 f(0.0);
    for (int l = 0; l < 4; ++l) f += M.entry(i, l, I) * acc.qdd[static_cast<std::size_t>(l)];
    double constant = f.a;
    for (int j = 0; j < 3; ++j) {
      out.applied[static_cast<std::size_t>(j) + 1][static_cast<std::size_t>(i)] = f.v[j];
      constant -= f.v[j] * I[j].a;
    }
    out.applied[0][static_cast<std::size_t>(i)] = constant;
  }
  return out;
}

namespace {

constexpr std::size_t kCoords = 4;  // Psi, Theta, rho, s
constexpr std::array<const char*, kCoords> kCoordNames{"contact_yaw", "contact_pitch", "arm_roll", "servo_angle"};
/// The parameters, in the order of the Ceres blocks and of I in KaneTerms.
constexpr std::array<int, 3> kInertias{kInertiaRoll, kInertiaPitch, kInertiaYaw};

/// Per-sample or per-point values of the coordinates as pieces in I (value = piece 0 +
/// sum_j I_j piece 1 + j): [piece][coordinate][sample or point].
using Pieces = std::array<std::array<std::vector<double>, kCoords>, 4>;

/// The log in the exact model's coordinates: raw q (C1-C3), the smoothed q^ and q^' of (K3) (set
/// inside each segment, m + 1 samples from its ends), the commands times their scales.
struct Coordinates {
  explicit Coordinates(Kernel k) : kernel(std::move(k)) {}
  Kernel kernel;
  std::array<std::vector<double>, kCoords> q, qs, qd;  // rad, rad, rad/s
  std::vector<double> thrust, tx, ty, tz;              // N, N m
  std::string problem;                                 // why there are none (empty: fine)
  /// The state (MultibodyIndex order) from q^, q^' at sample i.
  std::array<double, mb::kMultibodyStateSize> state(std::size_t i) const {
    return {qs[0][i], qd[0][i], qs[1][i], qd[1][i], qs[2][i], qd[2][i], qs[3][i], qd[3][i]};
  }
  /// f(i, first) for the samples i where q^ and q^' are set, first being the first such sample
  /// of i's segment.
  template <class F>
  void each_smoothed(const logs::Log& log, F&& f) const {
    for (const auto& seg : log.segments)
      if (seg.size() > 2 * kernel.reach())
        for (std::size_t i = seg.begin + kernel.reach(); i + kernel.reach() < seg.end; ++i) f(i, seg.begin + kernel.reach());
  }
};

Coordinates make_coordinates(const logs::Log& log, const std::array<double, 4>& scales, const InertiaFitOptions& opt) {
  Coordinates c(Kernel(kernel_half_width(log, opt), log.period(), opt.discretisation));
  const std::size_t n = log.size();
  const auto& cyaw = log.at("contact_yaw");
  const auto& cpitch = log.at("contact_pitch");
  const auto& roll = log.at("roll");
  const auto& pitch = log.at("pitch");
  for (auto* v : {&c.q, &c.qs, &c.qd})
    for (auto& x : *v) x.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    mb::MultibodyCoordinates<double> mc{};
    if (!mb::multibody_coordinates(cyaw[i], cpitch[i], roll[i], pitch[i], &mc)) {
      c.problem = "no arm roll and servo angle give the logged attitude at t = " + format_number(log.t[i], 6) +
                  " s (multibody_coordinates.hpp, C2): nothing fitted";
      return c;
    }
    c.q[0][i] = cyaw[i];
    c.q[1][i] = cpitch[i];
    c.q[2][i] = mc.arm_roll;
    c.q[3][i] = mc.servo_angle;
  }
  c.each_smoothed(log, [&](std::size_t i, std::size_t) {
    for (std::size_t a = 0; a < kCoords; ++a) {
      c.qs[a][i] = c.kernel.centred(c.q[a], i);
      c.qd[a][i] = c.kernel.first(c.q[a], i);
    }
  });
  const std::pair<const char*, std::vector<double>*> cmds[] = {
      {"thrust", &c.thrust}, {"torque_roll", &c.tx}, {"torque_pitch", &c.ty}, {"torque_yaw", &c.tz}};
  for (std::size_t j = 0; j < 4; ++j) {
    *cmds[j].second = log.at(cmds[j].first);
    for (double& v : *cmds[j].second) v *= scales[j];
  }
  return c;
}

/// (K5)'s f~_i = f(q^_{i-m-1}, q^'_{i-m-1}, u_i; I) as pieces in I (f~ = piece 0 + sum_j I_j
/// piece 1 + j), at every sample from m + 1 after the first smoothed one of its segment (reading
/// raw angles up to i only), N m [piece][coordinate][sample].
Pieces lagged_forces(const logs::Log& log, const Coordinates& c, const mb::MultibodyCoefficients<double>& coeff) {
  Pieces out;
  for (auto& piece : out)
    for (auto& v : piece) v.assign(log.size(), 0.0);
  const std::size_t reach = c.kernel.reach();
  c.each_smoothed(log, [&](std::size_t i, std::size_t first) {
    if (i < first + reach) return;
    const KaneTerms t = kane_terms(c.state(i - reach), {}, c.thrust[i], c.tx[i], c.ty[i], c.tz[i], coeff);
    for (std::size_t p = 0; p < 4; ++p)
      for (std::size_t k = 0; k < kCoords; ++k) out[p][k][i] = t.applied[p][k];
  });
  return out;
}

/// The model's generalised accelerations q''(q^_i, q^'_i, u_i; I) at every smoothed sample, rad/s^2.
std::array<std::vector<double>, kCoords> model_accelerations(const logs::Log& log, const Coordinates& c,
                                                             const mb::MultibodyCoefficients<double>& coeff) {
  std::array<std::vector<double>, kCoords> out;
  for (auto& v : out) v.assign(log.size(), 0.0);
  c.each_smoothed(log, [&](std::size_t i, std::size_t) {
    const auto x = c.state(i);
    const auto k = mb::multibody_kinematics<double>(x, coeff.contact_distance);
    const auto a = mb::multibody_accelerations<double>(x, c.thrust[i], c.tx[i], c.ty[i], c.tz[i], coeff, k);
    for (std::size_t j = 0; j < kCoords; ++j) out[j][i] = a.qdd[j];
  });
  return out;
}

/// Passes of the GMM with the instruments at the last estimate (see fit_multibody_inertias).
constexpr int kInstrumentPasses = 30;

/// The instrument lag L of (K5), samples (that of inertia_fit.hpp).
std::size_t instrument_lag(const Kernel& k) { return 2 * k.reach() + 1; }

/// The whitened moments U (A theta - c) with their Jacobian U A: the GMM residual of a model
/// whose moments are linear (one parameter block of size 1 per column of A).
class LinearGmmCost : public ceres::CostFunction {
 public:
  LinearGmmCost(Eigen::MatrixXd A, Eigen::VectorXd c, Eigen::MatrixXd U) : A_(std::move(A)), c_(std::move(c)), U_(std::move(U)) {
    set_num_residuals(static_cast<int>(A_.rows()));
    for (Eigen::Index j = 0; j < A_.cols(); ++j) mutable_parameter_block_sizes()->push_back(1);
  }
  void set_whitening(Eigen::MatrixXd U) { U_ = std::move(U); }
  void set_moments(Eigen::MatrixXd A, Eigen::VectorXd c, Eigen::MatrixXd U) {
    A_ = std::move(A);
    c_ = std::move(c);
    U_ = std::move(U);
  }
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    Eigen::VectorXd theta(A_.cols());
    for (Eigen::Index j = 0; j < A_.cols(); ++j) theta[j] = p[j][0];
    Eigen::Map<Eigen::VectorXd>(residuals, A_.rows()) = U_ * (A_ * theta - c_);
    if (jacobians) {
      const Eigen::MatrixXd UA = U_ * A_;
      for (Eigen::Index j = 0; j < A_.cols(); ++j)
        if (jacobians[j]) Eigen::Map<Eigen::VectorXd>(jacobians[j], A_.rows()) = UA.col(j);
    }
    return true;
  }

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd c_;
  Eigen::MatrixXd U_;
};

/// Per block, the moments sum_k z_b(k) E_c(k) of the (coordinate c, instrument b) pairs, as
/// A theta - c in the three inertias (E = R_0 + sum_j I_j R_j: A = sum z R_j, c = -sum z R_0).
std::vector<BlockMoments> block_moments(const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                        const EvaluationPoints& pts, const Pieces& R,
                                        const std::vector<std::vector<double>>& Z) {
  const auto q = static_cast<Eigen::Index>(pairs.size());
  std::vector<BlockMoments> blocks(pts.blocks, BlockMoments{Eigen::MatrixXd::Zero(q, 3), Eigen::VectorXd::Zero(q)});
  for (std::size_t p = 0; p < pts.k.size(); ++p) {
    BlockMoments& b = blocks[pts.block[p]];
    for (Eigen::Index i = 0; i < q; ++i) {
      const auto [c, inst] = pairs[static_cast<std::size_t>(i)];
      const double z = Z[inst][p];
      for (Eigen::Index j = 0; j < 3; ++j) b.A(i, j) += z * R[static_cast<std::size_t>(j) + 1][c][p];
      b.c[i] -= z * R[0][c][p];
    }
  }
  return blocks;
}

/// The (coordinate, instrument) pairs of the moments: the instruments are Z[b] = F[f~_b](k - L)
/// for b < 4 and Z[4 + b] = F[q_b](k - L).
struct InstrumentSet {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::size_t instruments = 0;  ///< per coordinate
  std::string description;
};
InstrumentSet instrument_set(std::size_t blocks) {
  InstrumentSet s;
  s.instruments = blocks >= 2 * 8 * kCoords ? 2 * kCoords : blocks >= 2 * kCoords * kCoords ? kCoords : 1;
  for (std::size_t a = 0; a < kCoords; ++a)
    for (std::size_t b = 0; b < s.instruments; ++b) {
      if (s.instruments == 1) s.pairs.emplace_back(a, a);
      else s.pairs.emplace_back(a, b);
    }
  s.description = s.instruments == 2 * kCoords ? "per coordinate, the lagged generalised forces F[f~_b](k - L) and "
                                                 "the lagged coordinates F[q_b](k - L) of all four"
                  : s.instruments == kCoords ? "per coordinate, the lagged generalised forces F[f~_b](k - L) of all four"
                                             : "per coordinate, its own lagged generalised force F[f~_c](k - L)";
  return s;
}

/// The block values of the moments at theta (rows: blocks), for the whitening.
Eigen::MatrixXd block_values(const std::vector<BlockMoments>& blocks, const Eigen::VectorXd& theta) {
  Eigen::MatrixXd v(static_cast<Eigen::Index>(blocks.size()), blocks.front().A.rows());
  for (std::size_t b = 0; b < blocks.size(); ++b) v.row(static_cast<Eigen::Index>(b)) = (blocks[b].A * theta - blocks[b].c).transpose();
  return v;
}

mb::MultibodyCoefficients<double> coefficients(const VehicleParams& v, double roll, double pitch, double yaw) {
  mb::MultibodyCoefficients<double> c = mb::multibody_coefficients(v);
  c.inertia_roll = roll;
  c.inertia_pitch = pitch;
  c.inertia_yaw = yaw;
  return c;
}

/// The residuals (K3) per sample, as pieces in I (exact whatever the expansion point c0), then
/// filtered (K4) at the points.
Pieces filtered_residuals(const logs::Log& log, const Coordinates& c, const mb::MultibodyCoefficients<double>& c0,
                          const EvaluationPoints& pts) {
  Pieces e;
  for (auto& piece : e)
    for (auto& v : piece) v.assign(log.size(), 0.0);
  KaneTerms previous;
  const double h2 = c.kernel.h * c.kernel.h;
  c.each_smoothed(log, [&](std::size_t i, std::size_t first) {
    std::array<double, 4> a{};
    for (std::size_t k = 0; k < kCoords; ++k) a[k] = (c.q[k][i + 1] - 2 * c.q[k][i] + c.q[k][i - 1]) / h2;
    const KaneTerms t = kane_terms(c.state(i), a, c.thrust[i], c.tx[i], c.ty[i], c.tz[i], c0);
    if (i == first) previous = t;
    for (std::size_t k = 0; k < kCoords; ++k)
      for (std::size_t p = 0; p < 4; ++p)
        e[p][k][i] = t.inertial[p][k] - (c.kernel.w_prev * previous.applied[p][k] + c.kernel.w_next * t.applied[p][k]);
    previous = t;
  });
  Pieces R;
  for (const std::size_t k : pts.k)
    for (std::size_t a = 0; a < kCoords; ++a)
      for (std::size_t p = 0; p < 4; ++p) R[p][a].push_back(c.kernel.centred(e[p][a], k));
  return R;
}

/// The moments (K6) of the fit, per block and summed: A theta - c.
struct Moments {
  std::vector<BlockMoments> blocks;
  Eigen::MatrixXd A;
  Eigen::VectorXd c;
};

/// The instruments (K5) at the points, F[f~_b](k - L) as pieces in I and F[q_b](k - L), and the
/// moments (K6) of the instrument set with them at given inertias.
class MomentBuilder {
 public:
  MomentBuilder(const logs::Log& log, const Coordinates& c, const mb::MultibodyCoefficients<double>& c0,
                const EvaluationPoints& pts, const InstrumentSet& set)
      : pts_(pts), set_(set), R_(filtered_residuals(log, c, c0, pts)), Z_(2 * kCoords) {
    const std::size_t L = instrument_lag(c.kernel);
    const auto f = lagged_forces(log, c, c0);
    for (const std::size_t k : pts.k)
      for (std::size_t a = 0; a < kCoords; ++a) {
        for (std::size_t p = 0; p < 4; ++p) Zf_[p][a].push_back(c.kernel.smooth(f[p][a], k - L));
        Z_[kCoords + a].push_back(c.kernel.smooth(c.q[a], k - L));
      }
  }
  /// The moments with the generalised-force instruments F[f~_b](k - L) at inertias I.
  Moments at(const std::array<double, 3>& I) {
    for (std::size_t a = 0; a < kCoords; ++a) {
      Z_[a] = Zf_[0][a];
      for (std::size_t p = 0; p < Z_[a].size(); ++p)
        for (std::size_t j = 0; j < 3; ++j) Z_[a][p] += I[j] * Zf_[j + 1][a][p];
    }
    Moments m;
    const auto& pairs = set_.pairs;
    m.blocks = block_moments(pairs, pts_, R_, Z_);
    m.A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(pairs.size()), 3);
    m.c = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pairs.size()));
    for (const auto& b : m.blocks) {
      m.A += b.A;
      m.c += b.c;
    }
    return m;
  }

 private:
  const EvaluationPoints& pts_;
  const InstrumentSet& set_;
  Pieces R_;                            // (K4) at the points
  Pieces Zf_;                           // F[f~_b](k - L) at the points, pieces in I
  std::vector<std::vector<double>> Z_;  // Z[b] of InstrumentSet at the points
};

/// The three inertias as theta.
Eigen::Vector3d theta_of(const std::array<double, 3>& x) { return Eigen::Vector3d(x[0], x[1], x[2]); }

/// The two-step GMM, repeated with the instruments (K5) at the last estimate until it moves by
/// less than 1e-5 (relative, a thousandth of its std): the result does not depend on the
/// starting inertias. *m: the moments at the last pass's instruments.
void instrument_passes(ceres::Problem* problem, LinearGmmCost* gmm, std::array<double, 3>& x, MomentBuilder& builder,
                       Moments* m, const InertiaFitOptions& opt, InertiaFitResult* out) {
  const ceres::Solver::Options so = gmm_solver_options(opt);
  ceres::Solver::Summary summary;
  bool settled = false;
  int pass = 0;
  for (; pass < kInstrumentPasses && !settled; ++pass) {
    const Eigen::Vector3d before = theta_of(x);
    if (pass > 0) {
      *m = builder.at(x);
      gmm->set_moments(m->A, m->c, moment_whitening(block_values(m->blocks, theta_of(x))));
    }
    two_step_solve(so, problem, [&] { gmm->set_whitening(moment_whitening(block_values(m->blocks, theta_of(x)))); },
                   &summary, &out->iterations);
    settled = pass > 0 && ((theta_of(x) - before).cwiseQuotient(before).cwiseAbs().maxCoeff() < 1e-5);
  }
  out->converged = summary.termination_type == ceres::CONVERGENCE && settled;
  out->solver_message = summary.BriefReport() + "; " + std::to_string(pass) + " instrument passes";
  if (!settled)
    out->warnings.push_back("the multibody fit's instruments did not settle in " + std::to_string(kInstrumentPasses) +
                            " passes: the estimate depends on the starting inertias");
}

/// Residual RMS per coordinate: D2[q_c] - F[q''_c] with the model's coefficients (rad/s^2).
void coordinate_rms(const logs::Log& log, const Coordinates& c, const EvaluationPoints& pts,
                    const mb::MultibodyCoefficients<double>& coeff, InertiaFitResult* out) {
  const auto qdd = model_accelerations(log, c, coeff);
  for (std::size_t a = 0; a < kCoords; ++a) {
    double ss = 0;
    for (const std::size_t k : pts.k) {
      const double r = c.kernel.second(c.q[a], k) - c.kernel.smooth(qdd[a], k);
      ss += r * r;
    }
    out->residual_rms[std::string("M7_") + kCoordNames[a]] = std::sqrt(ss / static_cast<double>(pts.k.size()));
  }
}

/// What excites inertia p, for the diagnostics' notes.
std::string coordinate_exciting(int p) {
  return std::string(p == kInertiaRoll    ? "the arm_roll coordinate"
                     : p == kInertiaPitch ? "the servo_angle coordinate"
                                          : "the contact_yaw and arm_roll coordinates");
}

/// The command scales, fixed in this fit, at their values into out->params.
void fix_scales(const FitParameters& params, InertiaFitResult* out) {
  for (int s = kThrustScale; s <= kTorqueYawScale; ++s) {
    ParamEstimate& e = out->params[static_cast<std::size_t>(s)];
    e.value = e.lo = e.hi = params[s].initial;
    e.fixed = true;
    e.note = "fixed";
  }
}

}  // namespace

InertiaFitResult fit_multibody_inertias(const logs::Log& log, const VehicleParams& vehicle, const FitParameters& params,
                                        const InertiaFitOptions& opt) {
  InertiaFitResult out;
  out.model = FitModel::multibody;
  out.discretisation = opt.discretisation;
  std::array<double, 3> x{};
  for (std::size_t j = 0; j < 3; ++j) x[j] = params[kInertias[j]].initial;
  const std::array<double, 4> scales{params[kThrustScale].initial, params[kTorqueRollScale].initial,
                                     params[kTorquePitchScale].initial, params[kTorqueYawScale].initial};
  fix_scales(params, &out);
  const auto not_fitted = [&](const std::string& why) {
    mark_not_fitted(&out, kInertias, x, params, why, "not fitted: " + why);
    return out;
  };
  const Coordinates c = make_coordinates(log, scales, opt);
  if (!c.problem.empty()) return not_fitted(c.problem);
  const std::size_t L = instrument_lag(c.kernel), reach = c.kernel.reach();
  const EvaluationPoints pts = evaluation_points(log, L + 3 * reach, 2 * reach, opt);
  out.blocks = pts.blocks;
  out.samples = pts.k.size() * static_cast<std::size_t>(std::max(1, opt.decimation));
  if (pts.k.size() < 20 || pts.blocks < 2 * kCoords) return not_fitted(kSegmentsTooShort);

  // The moments (K6) with the instruments at inertias I, per block and summed: every instrument
  // for every coordinate when there are at least twice as many blocks as moments (S is estimated
  // from the blocks), else the generalised forces only, else each coordinate's own.
  const InstrumentSet set = instrument_set(pts.blocks);
  if (set.instruments < 2 * kCoords)
    out.warnings.push_back("the log has " + std::to_string(pts.blocks) + " blocks of " + format_number(opt.block, 3) +
                           " s: the multibody fit uses " + std::to_string(set.pairs.size()) +
                           " moments (" + set.description + "); all 32 need 64 blocks");
  MomentBuilder builder(log, c, coefficients(vehicle, x[0], x[1], x[2]), pts, set);
  Moments m = builder.at(x);

  ceres::Problem problem;
  auto* gmm = new LinearGmmCost(m.A, m.c, moment_whitening(block_values(m.blocks, theta_of(x))));
  problem.AddResidualBlock(gmm, nullptr, {&x[0], &x[1], &x[2]});
  const FreeParameters fitted = bound_parameters(&problem, kInertias, x, params);
  if (!fitted.blocks.empty()) {
    instrument_passes(&problem, gmm, x, builder, &m, opt, &out);
  } else {
    out.converged = true;
    out.solver_message = "all parameters fixed";
  }
  set_estimates(&out, kInertias, x, params);
  coordinate_rms(log, c, pts, coefficients(vehicle, x[0], x[1], x[2]), &out);
  // The std at least the jackknife's that re-estimates the weight (gmm.hpp J1-J2): with 32
  // moments the two-step covariance is optimistic.
  const BlockInference inference(std::move(m.blocks), theta_of(x), fitted.index);
  gmm_diagnostics(&problem, fitted.blocks, fitted.params, opt, coordinate_exciting, pts.blocks, &out,
                  inference.jackknife_std(), inference.effective_dof());
  if (!fitted.blocks.empty())
    out.specification = inference.overidentification_test(opt.test_level, "the fit's own: " + set.description);
  return out;
}

AccelerationTrace multibody_acceleration_trace(const logs::Log& log, const VehicleParams& vehicle,
                                               const std::array<double, kParamCount>& values,
                                               const InertiaFitOptions& opt, std::size_t max_rows) {
  AccelerationTrace tr;
  tr.names = {"t"};
  tr.axes.assign(kCoordNames.begin(), kCoordNames.end());
  tr.equations.assign(kCoords, "M7");
  for (const char* a : kCoordNames) {
    tr.names.push_back(std::string(a) + "_acc_measured");
    tr.names.push_back(std::string(a) + "_acc_predicted");
  }
  const Coordinates c = make_coordinates(log,
                                         {values[kThrustScale], values[kTorqueRollScale], values[kTorquePitchScale],
                                          values[kTorqueYawScale]},
                                         opt);
  if (!c.problem.empty()) return tr;
  const auto qdd = model_accelerations(
      log, c, coefficients(vehicle, values[kInertiaRoll], values[kInertiaPitch], values[kInertiaYaw]));
  const EvaluationPoints pts = evaluation_points(log, 2 * c.kernel.reach(), 2 * c.kernel.reach(), opt);
  const std::size_t stride = std::max<std::size_t>(1, pts.k.size() / std::max<std::size_t>(1, max_rows));
  for (std::size_t p = 0; p < pts.k.size(); p += stride) {
    const std::size_t k = pts.k[p];
    std::vector<double> row{log.t[k]};
    for (std::size_t a = 0; a < kCoords; ++a) {
      row.push_back(c.kernel.second(c.q[a], k));
      row.push_back(c.kernel.smooth(qdd[a], k));
    }
    tr.rows.push_back(std::move(row));
  }
  return tr;
}

}  // namespace wallpush::fit
