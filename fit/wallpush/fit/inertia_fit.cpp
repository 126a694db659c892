// wallpush/fit/inertia_fit.cpp: the instrumental-variable (GMM) fit of the rigid model's
// inertias on Ceres (see the formula block in inertia_fit.hpp).
#include "wallpush/fit/inertia_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <span>

#include "wallpush/fit/gmm.hpp"
#include "wallpush/rigid_model.hpp"

namespace wallpush::fit {

namespace {

constexpr int kAxes = 4;  // contact_yaw, contact_pitch, roll, pitch (RigidAccelerations order)
constexpr std::array<const char*, kAxes> kAxisNames{"contact_yaw", "contact_pitch", "roll", "pitch"};
constexpr std::array<const char*, kAxes> kEquationNames{"eq8_contact_yaw", "eq18_contact_pitch", "eq15_roll",
                                                        "pitch"};
/// The inertia parameter of each axis.
constexpr std::array<int, kAxes> kAxisInertia{kInertiaContactYaw, kInertiaContactPitch, kInertiaRoll, kInertiaPitch};
/// The Ceres parameter blocks, in this order: the four inertias then the four scales.
constexpr std::array<int, 8> kBlocks{kInertiaRoll,  kInertiaPitch,    kInertiaContactYaw, kInertiaContactPitch,
                                     kThrustScale, kTorqueRollScale, kTorquePitchScale,  kTorqueYawScale};

/// Central-difference rate of x inside each segment, rad/s.
std::vector<double> derivative(std::span<const double> t, std::span<const double> x, const std::vector<logs::Segment>& segs) {
  std::vector<double> d(x.size(), 0.0);
  for (const auto& s : segs)
    for (std::size_t k = s.begin; k < s.end; ++k) {
      const std::size_t a = k > s.begin ? k - 1 : k, b = k + 1 < s.end ? k + 1 : k;
      if (b > a) d[k] = (x[b] - x[a]) / (t[b] - t[a]);
    }
  return d;
}

/// The log's columns the fit reads, as views of the log (no copy: a 600,000-row log's twelve
/// columns are 58 MB); the contact rates derived when not logged, held here.
struct Series {
  std::vector<double> derived_cyaw_rate, derived_cpitch_rate;  // rad/s, empty when logged
  std::span<const double> t, cyaw, cyaw_rate, cpitch, cpitch_rate, roll, pitch, thrust, tr, tp, ty, fn;
  double mass = 0, r = 0, g = kGravity;

  Series(const logs::Log& log, const VehicleParams& v)
      : t(log.t), cyaw(log.at("contact_yaw")), cpitch(log.at("contact_pitch")), roll(log.at("roll")),
        pitch(log.at("pitch")), thrust(log.at("thrust")), tr(log.at("torque_roll")), tp(log.at("torque_pitch")),
        ty(log.at("torque_yaw")), fn(log.at("force_normal")), mass(v.mass), r(v.contact_distance) {
    if (log.has("contact_yaw_rate")) cyaw_rate = log.at("contact_yaw_rate");
    else cyaw_rate = derived_cyaw_rate = derivative(t, cyaw, log.segments);
    if (log.has("contact_pitch_rate")) cpitch_rate = log.at("contact_pitch_rate");
    else cpitch_rate = derived_cpitch_rate = derivative(t, cpitch, log.segments);
  }
  Series(const Series&) = delete;  // the spans may point into the derived rates
  Series& operator=(const Series&) = delete;
  std::span<const double> angle(int a) const { return a == 0 ? cyaw : a == 1 ? cpitch : a == 2 ? roll : pitch; }
};

/// The model's accelerations at sample k for the current parameters (eqs. 8, 15, 18, pitch).
template <class T>
RigidAccelerations<T> model_at(const Series& s, std::size_t k, const T* const* p) {
  const RigidCoefficients<T> c{T(s.mass), T(s.r), T(s.g), *p[0], *p[1], *p[2], *p[3]};
  return rigid_accelerations(T(s.roll[k]), T(s.pitch[k]), T(s.cpitch[k]), *p[4] * s.thrust[k], *p[5] * s.tr[k],
                             *p[6] * s.tp[k], *p[7] * s.ty[k], c);
}

/// The force equation at one sample (see the header), N / sigma_F.
struct ForceCost {
  const Series* s;
  std::size_t k;
  const double* inv_sigma;

  template <class T>
  bool operator()(const T* i_roll, const T* i_pitch, const T* i_cyaw, const T* i_cpitch, const T* s_thrust,
                  const T* s_roll, const T* s_pitch, const T* s_yaw, T* res) const {
    const T* p[8] = {i_roll, i_pitch, i_cyaw, i_cpitch, s_thrust, s_roll, s_pitch, s_yaw};
    const RigidAccelerations<T> a = model_at(*s, k, p);
    const RigidCoefficients<T> c{T(s->mass), T(s->r), T(s->g), *i_roll, *i_pitch, *i_cyaw, *i_cpitch};
    T f[3];
    rigid_wall_force(T(s->cyaw[k]), T(s->cyaw_rate[k]), a.contact_yaw, T(s->cpitch[k]), T(s->cpitch_rate[k]),
                     a.contact_pitch, T(s->roll[k]), T(s->pitch[k]), *s_thrust * s->thrust[k], c, f);
    res[0] = (s->fn[k] - f[0]) * *inv_sigma;
    return true;
  }
};

using ForceFunction = ceres::AutoDiffCostFunction<ForceCost, 1, 1, 1, 1, 1, 1, 1, 1, 1>;

double robust_sigma(std::vector<double> r) {
  if (r.empty()) return 1.0;
  for (double& x : r) x = std::abs(x);
  auto mid = r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return std::max(1.4826 * *mid, 1e-9);
}

/// The right-hand sides g_a = G_a0 + sum_j s_j G_aj of every axis at the samples [begin, end),
/// from the Jet derivatives of rigid_accelerations with unit inertias (exact: g is linear in
/// the scales). Computed a chunk of samples at a time (filter_log): the whole log's would be
/// 20 columns (96 MB for 600,000 rows).
struct Basis {
  std::size_t begin = 0;                                    // the first sample
  std::array<std::array<std::vector<double>, 5>, kAxes> G;  // [axis][0 = constant, 1..4 = scale j][k - begin]
  std::array<std::array<bool, 5>, kAxes> nonzero{};         // some G[a][i] of the range is not 0
};

void make_basis(const Series& s, const std::array<double, 4>& s0, std::size_t begin, std::size_t end, Basis* b) {
  using J4 = ceres::Jet<double, 4>;
  b->begin = begin;
  b->nonzero = {};
  for (auto& ax : b->G)
    for (auto& v : ax) v.resize(end - begin);
  const J4 one(1.0);
  J4 sc[4];
  for (int j = 0; j < 4; ++j) sc[j] = J4(s0[static_cast<std::size_t>(j)], j);
  const J4* p[8] = {&one, &one, &one, &one, &sc[0], &sc[1], &sc[2], &sc[3]};
  for (std::size_t k = begin; k < end; ++k) {
    const RigidAccelerations<J4> acc = model_at<J4>(s, k, p);
    const J4* av[kAxes] = {&acc.contact_yaw, &acc.contact_pitch, &acc.roll, &acc.pitch};
    for (std::size_t a = 0; a < kAxes; ++a) {
      double c = av[a]->a;
      for (int j = 0; j < 4; ++j) {
        const double d = av[a]->v[j];
        b->G[a][static_cast<std::size_t>(j) + 1][k - begin] = d;
        c -= s0[static_cast<std::size_t>(j)] * d;
        if (d != 0) b->nonzero[a][static_cast<std::size_t>(j) + 1] = true;
      }
      b->G[a][0][k - begin] = c;
      if (c != 0) b->nonzero[a][0] = true;
    }
  }
}

/// Filtered signals at the evaluation points: D2[y_a], F[G_ai] at k, and the instruments'
/// F[G_ai] at k - L.
struct Filtered {
  std::vector<std::size_t> k;                                   // evaluation samples
  std::vector<std::size_t> block;                               // block index of each point
  std::array<std::vector<double>, kAxes> acc;                   // D2[y_a](k), rad/s^2
  std::array<std::array<std::vector<double>, 5>, kAxes> G, Z;   // F[G_ai](k), F[G_ai](k - L)
  std::array<std::vector<double>, kAxes> lagged_angles;         // F[y_a](k - L), rad (the J test's)
  std::array<std::array<bool, 5>, kAxes> nonzero{};             // G_ai is not 0 at some sample of the log
  std::size_t blocks = 0;
};

/// Samples of the basis computed at a time (5 MB of it), plus the filters' reach on each side.
constexpr std::size_t kBasisChunk = 1 << 15;

/// The filtered signals of the basis at scales s0. The basis is computed chunk by chunk, each
/// with the samples before and after it that the filters read (F[.](k - L) reaches back to
/// k - L - m - 1, F[.](k) forward to k + m); a chunk whose basis column is zero throughout gives
/// the filters' exact 0 without evaluating them.
Filtered filter_log(const logs::Log& log, const Series& s, const std::array<double, 4>& s0, const InertiaFitOptions& opt,
                    bool instruments) {
  const Kernel sg(kernel_half_width(log, opt), log.period(), opt.discretisation);
  const std::size_t R = sg.reach();
  const std::size_t L = instruments ? 2 * R + 1 : 0;
  const EvaluationPoints points = evaluation_points(log, R + L, R, opt);
  Filtered f;
  f.k = points.k;
  f.block = points.block;
  f.blocks = points.blocks;
  const std::size_t np = f.k.size(), n = s.t.size();
  for (std::size_t a = 0; a < kAxes; ++a) {
    f.acc[a].reserve(np);
    if (instruments) f.lagged_angles[a].reserve(np);
    for (std::size_t i = 0; i < 5; ++i) {
      f.G[a][i].reserve(np);
      f.Z[a][i].reserve(np);
    }
  }
  Basis b;
  std::size_t p = 0;
  for (std::size_t c0 = 0; c0 < n; c0 += kBasisChunk) {
    const std::size_t c1 = std::min(n, c0 + kBasisChunk);
    const std::size_t from = c0 >= L + R ? c0 - (L + R) : 0, to = std::min(n, c1 + R);
    make_basis(s, s0, from, to, &b);
    for (std::size_t a = 0; a < kAxes; ++a)
      for (std::size_t i = 0; i < 5; ++i) f.nonzero[a][i] = f.nonzero[a][i] || b.nonzero[a][i];
    for (; p < np && f.k[p] < c1; ++p) {
      const std::size_t k = f.k[p];
      for (std::size_t a = 0; a < kAxes; ++a) {
        // The smoothed signals of the axis in one pass: windows of F[.](k) and F[.](k - L).
        std::array<const double*, 11> win{};
        std::array<double, 11> val{};
        std::size_t nw = 0;
        const std::span<const double> y = s.angle(static_cast<int>(a));
        f.acc[a].push_back(sg.second(y, k));
        if (instruments) win[nw++] = y.data() + (k - L - R);
        for (std::size_t i = 0; i < 5; ++i) {
          if (!b.nonzero[a][i]) continue;
          win[nw++] = b.G[a][i].data() + (k - from - R);
          if (instruments) win[nw++] = b.G[a][i].data() + (k - L - from - R);
        }
        sg.smooth(std::span<const double* const>(win.data(), nw), val.data());
        std::size_t w = 0;
        if (instruments) f.lagged_angles[a].push_back(val[w++]);
        for (std::size_t i = 0; i < 5; ++i) {
          if (!b.nonzero[a][i]) {
            f.G[a][i].push_back(0);
            f.Z[a][i].push_back(0);
            continue;
          }
          f.G[a][i].push_back(val[w++]);
          f.Z[a][i].push_back(instruments ? val[w++] : 0.0);
        }
      }
    }
  }
  return f;
}

/// One moment condition: sum over points of z (I_a D2[y_a] - F[G_a0] - sum_j s_j F[G_aj]),
/// kept as its sufficient statistics (the moment is linear in the parameters).
struct Moment {
  std::size_t axis = 0;
  double A = 0, B0 = 0;
  std::array<double, 4> B{};
  template <class T>
  T value(const T* const* p) const {
    T v = *p[kAxisInertia[axis] == kInertiaRoll ? 0 : kAxisInertia[axis] == kInertiaPitch ? 1
                                                        : kAxisInertia[axis] == kInertiaContactYaw ? 2 : 3] * A - B0;
    for (int j = 0; j < 4; ++j) v -= *p[4 + j] * B[static_cast<std::size_t>(j)];
    return v;
  }
};

/// The whitened GMM residual U mbar(theta) (see the header).
struct GmmCost {
  std::vector<Moment> moments;
  Eigen::MatrixXd U;
  template <class T>
  bool operator()(const T* i_roll, const T* i_pitch, const T* i_cyaw, const T* i_cpitch, const T* s_thrust,
                  const T* s_roll, const T* s_pitch, const T* s_yaw, T* res) const {
    const T* p[8] = {i_roll, i_pitch, i_cyaw, i_cpitch, s_thrust, s_roll, s_pitch, s_yaw};
    std::vector<T> m(moments.size());
    for (std::size_t i = 0; i < moments.size(); ++i) m[i] = moments[i].value(p);
    for (Eigen::Index r = 0; r < U.rows(); ++r) {
      T acc(0.0);
      for (Eigen::Index c = 0; c < U.cols(); ++c) acc += U(r, c) * m[static_cast<std::size_t>(c)];
      res[r] = acc;
    }
    return true;
  }
};
using GmmFunction = ceres::AutoDiffCostFunction<GmmCost, ceres::DYNAMIC, 1, 1, 1, 1, 1, 1, 1, 1>;

/// The sufficient statistics of each moment per block (for S), the instrument of moment i being
/// zs[i] at the points; the moments (statistics zero on entry) receive their totals.
std::vector<std::vector<Moment>> block_statistics(std::vector<Moment>* moments, const std::vector<std::vector<double>>& zs,
                                                  const Filtered& f) {
  const std::size_t q = moments->size(), nb = f.blocks;
  std::vector<std::vector<Moment>> per_block(nb, *moments);
  for (std::size_t i = 0; i < q; ++i) {
    const std::size_t a = (*moments)[i].axis;
    for (std::size_t p = 0; p < f.k.size(); ++p) {
      Moment& mb = per_block[f.block[p]][i];
      const double z = zs[i][p];
      mb.A += z * f.acc[a][p];
      mb.B0 += z * f.G[a][0][p];
      for (std::size_t j = 0; j < 4; ++j) mb.B[j] += z * f.G[a][j + 1][p];
    }
    for (std::size_t b = 0; b < nb; ++b) {
      (*moments)[i].A += per_block[b][i].A;
      (*moments)[i].B0 += per_block[b][i].B0;
      for (std::size_t j = 0; j < 4; ++j) (*moments)[i].B[j] += per_block[b][i].B[j];
    }
  }
  return per_block;
}

/// The instrument F[g_a(s0)](k - L) of axis a at the points.
std::vector<double> rhs_instrument(const Filtered& f, std::size_t a, const std::array<double, 4>& s0) {
  std::vector<double> z0(f.k.size());
  for (std::size_t i = 0; i < f.k.size(); ++i) {
    double g = f.Z[a][0][i];
    for (int j = 0; j < 4; ++j) g += s0[static_cast<std::size_t>(j)] * f.Z[a][static_cast<std::size_t>(j) + 1][i];
    z0[i] = g;
  }
  return z0;
}

/// Each block's moments, Moment's value I_a A - B0 - sum_j s_j B_j, as A_b theta - c_b (theta:
/// the eight parameters in kBlocks order).
std::vector<BlockMoments> as_block_moments(const std::vector<std::vector<Moment>>& per_block) {
  std::vector<BlockMoments> blocks(per_block.size());
  for (std::size_t b = 0; b < per_block.size(); ++b) {
    const auto q = static_cast<Eigen::Index>(per_block[b].size());
    blocks[b].A = Eigen::MatrixXd::Zero(q, 8);
    blocks[b].c.resize(q);
    for (Eigen::Index i = 0; i < q; ++i) {
      const Moment& m = per_block[b][static_cast<std::size_t>(i)];
      const auto inertia = std::find(kBlocks.begin(), kBlocks.end(), kAxisInertia[m.axis]) - kBlocks.begin();
      blocks[b].A(i, inertia) = m.A;
      for (Eigen::Index j = 0; j < 4; ++j) blocks[b].A(i, 4 + j) = -m.B[static_cast<std::size_t>(j)];
      blocks[b].c[i] = m.B0;
    }
  }
  return blocks;
}

/// The J test (gmm.hpp) of the report's model: the fit's moments plus, per axis in them, the
/// lagged angles F[y_b](k - L) of all four axes; Moment's value I_a A - B0 - sum_j s_j B_j as
/// A_b theta - c_b.
SpecificationTest report_specification(std::vector<Moment> moments, std::vector<std::vector<double>> zs, const Filtered& f,
                                       const std::array<double, 8>& x,
                                       const std::vector<int>& free_idx, double alpha,
                                       const std::array<std::vector<double>, kAxes>& lagged_angles) {
  const std::size_t base = moments.size();
  for (std::size_t i = 0; i < base; ++i) {
    if (i > 0 && moments[i].axis == moments[i - 1].axis) continue;  // one set per axis
    for (const auto& z : lagged_angles) {
      zs.push_back(z);
      moments.push_back({moments[i].axis});
    }
  }
  const BlockInference inference(as_block_moments(block_statistics(&moments, zs, f)),
                                 Eigen::Map<const Eigen::VectorXd>(x.data(), 8), free_idx);
  return inference.overidentification_test(
      alpha, "the fit's instruments plus, per axis, the lagged angles of all four axes F[y_b](k - L)");
}

/// The fit's moments with their instruments (values at the points, one per moment).
struct FitMoments {
  std::vector<Moment> moments;
  std::vector<std::vector<double>> zs;
};

/// Per axis with a free inertia or scale, the instruments z = F[g_a(s0)](k-L) and F[G_aj](k-L)
/// for each free scale j that enters the axis (the first scale's replacing z0 when the inertia
/// is fixed); statistics zero.
FitMoments fit_moments(const Filtered& f, const std::array<double, 4>& s0, const FitParameters& params) {
  FitMoments m;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const bool inertia_free = !params[kAxisInertia[a]].fixed;
    std::vector<int> free_scales;
    for (int j = 0; j < 4; ++j)
      if (!params[kThrustScale + j].fixed && f.nonzero[a][static_cast<std::size_t>(j) + 1]) free_scales.push_back(j);
    if (!inertia_free && free_scales.empty()) continue;
    m.zs.push_back(rhs_instrument(f, a, s0));
    m.moments.push_back({a});
    for (int j : free_scales) {
      if (!inertia_free && j == free_scales.front()) {
        m.zs.back() = f.Z[a][static_cast<std::size_t>(j) + 1];
        continue;
      }
      m.zs.push_back(f.Z[a][static_cast<std::size_t>(j) + 1]);
      m.moments.push_back({a});
    }
  }
  return m;
}

/// The whitening U of S, the centred block covariance of the moments at parameters `at`.
Eigen::MatrixXd whitening_at(const std::vector<std::vector<Moment>>& per_block, const std::array<double, 8>& at) {
  const std::size_t nb = per_block.size(), q = per_block.empty() ? 0 : per_block.front().size();
  const double* p[8];
  for (std::size_t j = 0; j < 8; ++j) p[j] = &at[j];
  Eigen::MatrixXd mb(static_cast<Eigen::Index>(nb), static_cast<Eigen::Index>(q));
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t i = 0; i < q; ++i) mb(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(i)) = per_block[b][i].value(p);
  return moment_whitening(mb);
}

/// The force equation in the fit (thrust_scale free): a Huber-weighted residual at every
/// stride-th sample of the segments (about 20,000 in all), in units of sigma_F.
struct ForceEquation {
  double inv_sigma = 10;  // 1/sigma_F, 1/(0.1 N) until the first step
  std::vector<ceres::CostFunction*> blocks;

  /// Adds the residuals to the problem (which owns them).
  void add(ceres::Problem* problem, ceres::LossFunction* loss, const logs::Log& log, const Series& s,
           const std::vector<double*>& ptrs) {
    std::size_t total = 0;
    for (const auto& seg : log.segments) total += seg.size();
    const std::size_t stride = std::max<std::size_t>(1, total / 20000);
    for (const auto& seg : log.segments)
      for (std::size_t k = seg.begin; k < seg.end; k += stride) {
        auto* cf = new ForceFunction(new ForceCost{&s, k, &inv_sigma});
        problem->AddResidualBlock(cf, loss, ptrs);
        blocks.push_back(cf);
      }
  }
  /// The residuals in N at the parameters `ptrs` point to.
  std::vector<double> residuals(const std::vector<double*>& ptrs) const {
    std::vector<double> r;
    const double* pp[8];
    for (std::size_t j = 0; j < 8; ++j) pp[j] = ptrs[j];
    for (auto* cf : blocks) {
      double v = 0;
      cf->Evaluate(pp, &v, nullptr);
      r.push_back(v / inv_sigma);
    }
    return r;
  }
};

/// Residual RMS per equation: D2[y_a] - F[g_a]/I_a at the points (rad/s^2); the force
/// equation's in N when it is in the fit.
void residual_rms(const Filtered& f, const std::array<double, 8>& x, const ForceEquation* force,
                  const std::vector<double*>& ptrs, InertiaFitResult* out) {
  for (std::size_t a = 0; a < kAxes; ++a) {
    const std::size_t ib = static_cast<std::size_t>(
        std::find(kBlocks.begin(), kBlocks.end(), kAxisInertia[a]) - kBlocks.begin());
    double ss = 0;
    for (std::size_t p = 0; p < f.k.size(); ++p) {
      double g = f.G[a][0][p];
      for (std::size_t j = 0; j < 4; ++j) g += x[4 + j] * f.G[a][j + 1][p];
      const double e = f.acc[a][p] - g / x[ib];
      ss += e * e;
    }
    out->residual_rms[kEquationNames[a]] = std::sqrt(ss / static_cast<double>(f.k.size()));
  }
  if (!force) return;
  double ss = 0;
  const auto r = force->residuals(ptrs);
  for (double v : r) ss += v * v;
  out->residual_rms["force_normal"] = std::sqrt(ss / std::max<std::size_t>(1, r.size()));
}

/// What excites parameter p, for the diagnostics' notes.
std::string axis_exciting(int p) {
  for (std::size_t k = 0; k < kAxes; ++k)
    if (kAxisInertia[k] == p) return std::string("the ") + kAxisNames[k] + " axis";
  return std::string("its command");
}

}  // namespace

InertiaFitResult fit_inertias(const logs::Log& log, const VehicleParams& vehicle, const FitParameters& params,
                              const InertiaFitOptions& opt) {
  InertiaFitResult out;
  out.discretisation = opt.discretisation;
  const Series s(log, vehicle);
  std::array<double, 8> x{};
  for (std::size_t j = 0; j < kBlocks.size(); ++j) x[j] = params[kBlocks[j]].initial;
  const std::array<double, 4> s0{x[4], x[5], x[6], x[7]};
  const Filtered f = filter_log(log, s, s0, opt, true);
  out.blocks = f.blocks;
  out.samples = f.k.size() * static_cast<std::size_t>(std::max(1, opt.decimation));
  if (f.k.size() < 20 || f.blocks < 3) {
    mark_not_fitted(&out, kBlocks, x, params, kSegmentsTooShort, "not fitted: log too short");
    return out;
  }
  // The moments with their sufficient statistics per block (for S) and in total.
  FitMoments fm = fit_moments(f, s0, params);
  const std::vector<Moment> bare_moments = fm.moments;
  const std::size_t q = fm.moments.size();
  const std::vector<std::vector<Moment>> per_block = block_statistics(&fm.moments, fm.zs, f);

  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::HuberLoss huber(opt.huber);
  std::vector<double*> ptrs;
  for (auto& v : x) ptrs.push_back(&v);
  GmmCost* gmm = nullptr;
  if (q > 0) {
    gmm = new GmmCost{fm.moments, whitening_at(per_block, x)};
    problem.AddResidualBlock(new GmmFunction(gmm, static_cast<int>(q)), nullptr, ptrs);
  }
  const bool use_force = !params[kThrustScale].fixed;
  ForceEquation force;
  if (use_force) force.add(&problem, &huber, log, s, ptrs);
  const FreeParameters fitted = bound_parameters(&problem, kBlocks, x, params);
  if (!fitted.index.empty()) {
    ceres::Solver::Summary summary;
    two_step_solve(gmm_solver_options(opt), &problem, [&] {
      if (gmm) gmm->U = whitening_at(per_block, x);
      if (use_force) force.inv_sigma = 1.0 / robust_sigma(force.residuals(ptrs));
    }, &summary, &out.iterations);
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.solver_message = summary.BriefReport();
  } else {
    out.converged = true;
    out.solver_message = "all parameters fixed";
  }
  residual_rms(f, x, use_force ? &force : nullptr, ptrs, &out);
  set_estimates(&out, kBlocks, x, params);
  // The intervals' degrees of freedom (gmm.hpp T1-T3) from the GMM moments; with the force
  // equation in the fit (thrust_scale free) the moments are not all of the estimate: -+ 1.96 std.
  std::vector<double> dof, jackknife;
  if (q > 0 && !use_force && !fitted.index.empty()) {
    const BlockInference inference(as_block_moments(per_block), Eigen::Map<const Eigen::VectorXd>(x.data(), 8), fitted.index);
    dof = inference.effective_dof();
    jackknife = inference.jackknife_std();
  }
  gmm_diagnostics(&problem, fitted.blocks, fitted.params, opt, axis_exciting, f.blocks, &out, jackknife, dof);
  if (q > 0) out.specification = report_specification(bare_moments, fm.zs, f, x, fitted.index, opt.test_level, f.lagged_angles);
  return out;
}

std::array<double, 4> fit_equation_error(const logs::Log& log, const VehicleParams& vehicle, const InertiaFitOptions& opt) {
  const Series s(log, vehicle);
  const Filtered f = filter_log(log, s, {1, 1, 1, 1}, opt, false);
  std::array<double, kAxes> num{}, den{};
  for (std::size_t a = 0; a < kAxes; ++a)
    for (std::size_t p = 0; p < f.k.size(); ++p) {
      double g = 0;
      for (std::size_t i = 0; i < 5; ++i) g += f.G[a][i][p];
      num[a] += g * g;
      den[a] += g * f.acc[a][p];
    }
  return {num[2] / den[2], num[3] / den[3], num[0] / den[0], num[1] / den[1]};
}

AccelerationTrace acceleration_trace(const logs::Log& log, const VehicleParams& vehicle,
                                     const std::array<double, kParamCount>& values, const InertiaFitOptions& opt,
                                     std::size_t max_rows) {
  const Series s(log, vehicle);
  const std::array<double, 4> sc{values[kThrustScale], values[kTorqueRollScale], values[kTorquePitchScale],
                                 values[kTorqueYawScale]};
  const Filtered f = filter_log(log, s, sc, opt, false);
  AccelerationTrace tr;
  tr.names = {"t"};
  tr.axes.assign(kAxisNames.begin(), kAxisNames.end());
  tr.equations = {"eq. 8", "eq. 18", "eq. 15", "pitch"};
  for (const char* a : kAxisNames) {
    tr.names.push_back(std::string(a) + "_acc_measured");
    tr.names.push_back(std::string(a) + "_acc_predicted");
  }
  const std::size_t stride = std::max<std::size_t>(1, f.k.size() / std::max<std::size_t>(1, max_rows));
  for (std::size_t p = 0; p < f.k.size(); p += stride) {
    std::vector<double> row{s.t[f.k[p]]};
    for (std::size_t a = 0; a < kAxes; ++a) {
      double g = f.G[a][0][p];
      for (std::size_t j = 0; j < 4; ++j) g += sc[j] * f.G[a][j + 1][p];
      row.push_back(f.acc[a][p]);
      row.push_back(g / values[static_cast<std::size_t>(kAxisInertia[a])]);
    }
    tr.rows.push_back(std::move(row));
  }
  return tr;
}

}  // namespace wallpush::fit
