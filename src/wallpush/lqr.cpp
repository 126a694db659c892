// wallpush/lqr.cpp: CARE / LQR by the ordered complex Schur form of the Hamiltonian.
//
// CARE:        A^T X + X A - X G X + Q = 0,   G = B R^{-1} B^T,   K = R^{-1} B^T X.
// Hamiltonian: H = [ A  -G ; -Q  -A^T ]  (2n x 2n). Its eigenvalues come in pairs (l, -conj(l)).
// Schur:       H = U T U^*, T upper triangular (Eigen::ComplexSchur). Adjacent diagonal entries
//              are swapped by 2x2 unitary rotations until the n eigenvalues with Re < 0 lead;
//              then span(U(:, 0:n)) is the stable invariant subspace [I; X] U11, so
//              X = Re(U21 U11^{-1})  (solved, not inverted), symmetrised.
// Newton-Kleinman: K_k = R^{-1} B^T X_k, A_k = A - B K_k, X_{k+1} solves the Lyapunov equation
//              A_k^T X + X A_k + Q + K_k^T R K_k = 0 (Bartels-Stewart on the complex Schur form
//              of A_k), computed as X_{k+1} = X_k + D with A_k^T D + D A_k + CARE(X_k) = 0
//              (the same step); kept only if it lowers the residual (at most 3 steps).
// Residual:    ||A^T X + X A - X G X + Q||_F / (||Q||_F + 2 ||A||_F ||X||_F + ||X||_F^2 ||G||_F),
//              the backward error: the CARE residual relative to the size of the terms that
//              cancel (scale-free; rounding level is ~1e-16 whatever the scaling of the problem).
// Checks:      PBH stabilisability rank [A - l I, B] = n and detectability
//              rank [A - l I; Q^{1/2}] = n for eigenvalues l of A with Re(l) >= -1e-9;
//              Hamiltonian eigenvalues with |Re| <= 1e-10 ||H||_F mean no stabilising solution.
#include "wallpush/lqr.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace wallpush {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using cplx = std::complex<double>;

constexpr double kRankRelTol = 1e-10;    // singular values below this * sigma_max count as zero
constexpr double kSymRelTol = 1e-10;     // ||M - M^T||_F allowed relative to ||M||_F
constexpr double kPsdRelTol = 1e-12;     // min eigenvalue of Q allowed down to -this * ||Q||_2
constexpr double kAxisRelTol = 1e-10;    // |Re(l)| <= this * ||H||_F: on the imaginary axis
constexpr double kU11MinRcond = 1e-12;   // sigma_min / sigma_max of U11 below this: singular
constexpr int kMaxNewtonSteps = 3;

// Formats a complex number as "a + bi" / "a - bi" with 6 significant digits.
std::string format_complex(cplx z) {
  const double re = z.real() + 0.0;  // + 0.0 turns -0 into 0
  const double im = z.imag() + 0.0;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.6g %c %.6gi", re, im < 0.0 ? '-' : '+', std::abs(im));
  return buf;
}

// Formats the dimensions of a matrix as "rows x cols".
std::string dims(const MatrixXd& M) {
  return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
}

// True when every entry of M is finite.
bool all_finite(const MatrixXd& M) { return M.allFinite(); }

// Numerical rank of M with a threshold relative to its largest singular value.
Index numerical_rank(const MatrixXcd& M) {
  if (M.size() == 0) return 0;
  Eigen::JacobiSVD<MatrixXcd> svd(M);
  const Eigen::VectorXd& s = svd.singularValues();
  if (s.size() == 0 || !(s(0) > 0.0)) return 0;
  const double thresh = kRankRelTol * s(0);
  Index r = 0;
  for (Index i = 0; i < s.size(); ++i)
    if (s(i) > thresh) ++r;
  return r;
}

// Eigenvalues of a real square matrix; false if the QR iteration did not converge.
bool real_eigenvalues(const MatrixXd& A, VectorXcd& ev) {
  Eigen::EigenSolver<MatrixXd> es(A, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) return false;
  ev = es.eigenvalues();
  return true;
}

// PBH test of (A, B) for modes with Re >= -tol; returns "" or a message naming the mode.
std::string pbh_stabilisability(const MatrixXd& A, const MatrixXd& B, double tol) {
  const Index n = A.rows(), m = B.cols();
  VectorXcd ev;
  if (!real_eigenvalues(A, ev))
    return "the eigenvalues of A could not be computed (QR iteration did not converge)";
  MatrixXcd M(n, n + m);
  M.rightCols(m) = B.cast<cplx>();
  for (Index i = 0; i < ev.size(); ++i) {
    if (ev(i).real() < -tol) continue;
    M.leftCols(n) = A.cast<cplx>() - ev(i) * MatrixXcd::Identity(n, n);
    if (numerical_rank(M) < n)
      return "the pair (A, B) is not stabilisable: the mode at lambda = " + format_complex(ev(i)) +
             " is not controllable";
  }
  return {};
}

// PBH test of (C, A) for modes with Re >= -tol; returns "" or a message naming the mode.
std::string pbh_detectability(const MatrixXd& A, const MatrixXd& C, double tol) {
  const Index n = A.rows(), p = C.rows();
  VectorXcd ev;
  if (!real_eigenvalues(A, ev))
    return "the eigenvalues of A could not be computed (QR iteration did not converge)";
  MatrixXcd M(n + p, n);
  M.bottomRows(p) = C.cast<cplx>();
  for (Index i = 0; i < ev.size(); ++i) {
    if (ev(i).real() < -tol) continue;
    M.topRows(n) = A.cast<cplx>() - ev(i) * MatrixXcd::Identity(n, n);
    if (numerical_rank(M) < n)
      return "the pair (Q^{1/2}, A) is not detectable: the mode at lambda = " +
             format_complex(ev(i)) + " is not observable in Q";
  }
  return {};
}

// Checks sizes and finiteness of A and B for the PBH test; returns "" or the problem.
std::string check_ab(const MatrixXd& A, const MatrixXd& B) {
  if (A.rows() == 0 || A.rows() != A.cols()) return "A must be square and non-empty, got " + dims(A);
  if (B.rows() != A.rows() || B.cols() == 0)
    return "B must be " + std::to_string(A.rows()) + " x m with m >= 1, got " + dims(B);
  if (!all_finite(A)) return "A has a non-finite entry";
  if (!all_finite(B)) return "B has a non-finite entry";
  return {};
}

// Swaps the adjacent diagonal entries k, k+1 of the upper-triangular T = U^* H U, updating U.
void swap_adjacent(MatrixXcd& T, MatrixXcd& U, Index k) {
  const cplx t11 = T(k, k), t22 = T(k + 1, k + 1);
  // Eigenvector of [[t11, t12], [0, t22]] for t22 is x = (t12, t22 - t11); the unitary
  // G = [x/|x|, x_perp] maps e1 to it, so G^* T2 G = [[t22, *], [0, t11]].
  const cplx x1 = T(k, k + 1), x2 = t22 - t11;
  const double nx = std::hypot(std::abs(x1), std::abs(x2));
  if (!(nx > 0.0)) return;  // equal eigenvalues and zero coupling: nothing to swap
  Eigen::Matrix2cd G;
  G << x1 / nx, -std::conj(x2) / nx,
       x2 / nx, std::conj(x1) / nx;
  T.middleRows(k, 2) = G.adjoint() * T.middleRows(k, 2);
  T.middleCols(k, 2) = T.middleCols(k, 2) * G;
  U.middleCols(k, 2) = U.middleCols(k, 2) * G;
  T(k, k) = t22;
  T(k + 1, k + 1) = t11;
  T(k + 1, k) = 0.0;
}

// Reorders the complex Schur form so that entries with Re < 0 come first; returns their count.
Index reorder_stable_first(MatrixXcd& T, MatrixXcd& U) {
  const Index N = T.rows();
  Index top = 0;
  for (Index j = 0; j < N; ++j) {
    if (!(T(j, j).real() < 0.0)) continue;
    for (Index k = j; k > top; --k) swap_adjacent(T, U, k - 1);
    ++top;
  }
  return top;
}

// Solves Ac^T X + X Ac + C = 0 (C symmetric, Ac Hurwitz) by Bartels-Stewart; false otherwise.
bool solve_lyapunov(const MatrixXd& Ac, const MatrixXd& C, MatrixXd& X) {
  const Index n = Ac.rows();
  Eigen::ComplexSchur<MatrixXcd> cs(Ac.cast<cplx>());
  if (cs.info() != Eigen::Success) return false;
  const MatrixXcd& S = cs.matrixT();  // Ac = V S V^*, so Ac^T = V S^* V^* (Ac real)
  const MatrixXcd& V = cs.matrixU();
  for (Index i = 0; i < n; ++i)
    if (!(S(i, i).real() < 0.0)) return false;  // Newton only from a stabilising gain
  const MatrixXcd F = V.adjoint() * C.cast<cplx>() * V;
  // S^* Y + Y S = -F, element (i, j) depends on Y(k < i, j) and Y(i, l < j).
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  for (Index j = 0; j < n; ++j) {
    for (Index i = 0; i < n; ++i) {
      cplx rhs = -F(i, j);
      for (Index k = 0; k < i; ++k) rhs -= std::conj(S(k, i)) * Y(k, j);
      for (Index l = 0; l < j; ++l) rhs -= Y(i, l) * S(l, j);
      const cplx den = std::conj(S(i, i)) + S(j, j);
      if (std::abs(den) == 0.0) return false;
      Y(i, j) = rhs / den;
    }
  }
  const MatrixXd Xr = (V * Y * V.adjoint()).real();
  X = 0.5 * (Xr + Xr.transpose());
  return X.allFinite();
}

// The CARE residual matrix A^T X + X A - X G X + Q, symmetrised.
MatrixXd care_residual_matrix(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q,
                              const MatrixXd& X) {
  const MatrixXd XA = X * A;
  MatrixXd res = XA.transpose() + XA - X * G * X + Q;
  return 0.5 * (res + res.transpose());
}

// Fills a failure result with the given status and message.
RiccatiResult fail(RiccatiStatus status, std::string message) {
  RiccatiResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

// A validated problem: Q and R symmetrised, Q's eigen-decomposition and R's Cholesky factor.
struct LqrProblem {
  MatrixXd Q, R;
  Eigen::SelfAdjointEigenSolver<MatrixXd> qes;
  Eigen::LLT<MatrixXd> rllt;
};

// Checks the shapes, finiteness, symmetry and definiteness of (A, B, Q, R) and fills p; returns
// the failure, or nothing.
std::optional<RiccatiResult> validate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q_in, const MatrixXd& R_in,
                                      LqrProblem& p) {
  if (std::string e = check_ab(A, B); !e.empty()) return fail(RiccatiStatus::bad_input, e);
  const Index n = A.rows(), m = B.cols();
  if (Q_in.rows() != n || Q_in.cols() != n)
    return fail(RiccatiStatus::bad_input,
                "Q must be " + std::to_string(n) + " x " + std::to_string(n) + ", got " + dims(Q_in));
  if (R_in.rows() != m || R_in.cols() != m)
    return fail(RiccatiStatus::bad_input,
                "R must be " + std::to_string(m) + " x " + std::to_string(m) + ", got " + dims(R_in));
  if (!all_finite(Q_in)) return fail(RiccatiStatus::bad_input, "Q has a non-finite entry");
  if (!all_finite(R_in)) return fail(RiccatiStatus::bad_input, "R has a non-finite entry");
  if ((Q_in - Q_in.transpose()).norm() > kSymRelTol * Q_in.norm())
    return fail(RiccatiStatus::bad_input, "Q is not symmetric");
  if ((R_in - R_in.transpose()).norm() > kSymRelTol * R_in.norm())
    return fail(RiccatiStatus::bad_input, "R is not symmetric");
  p.Q = 0.5 * (Q_in + Q_in.transpose());
  p.R = 0.5 * (R_in + R_in.transpose());
  p.qes.compute(p.Q);
  if (p.qes.info() != Eigen::Success)
    return fail(RiccatiStatus::bad_input, "the eigenvalues of Q could not be computed");
  const Eigen::VectorXd qev = p.qes.eigenvalues();  // ascending
  const double qnorm = qev.cwiseAbs().maxCoeff();
  if (qev(0) < -kPsdRelTol * qnorm) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "Q is not positive semi-definite (smallest eigenvalue %.6g)", qev(0));
    return fail(RiccatiStatus::bad_input, buf);
  }
  p.rllt.compute(p.R);
  if (p.rllt.info() != Eigen::Success)
    return fail(RiccatiStatus::bad_input, "R is not positive definite (Cholesky failed)");
  return std::nullopt;
}

// The structural conditions of a stabilising solution: (A, B) stabilisable, (A, Q^1/2) detectable.
std::optional<RiccatiResult> check_structure(const MatrixXd& A, const MatrixXd& B, const LqrProblem& p) {
  const double mode_tol = 1e-9;
  if (std::string e = pbh_stabilisability(A, B, mode_tol); !e.empty()) return fail(RiccatiStatus::not_stabilisable, e);
  const Eigen::VectorXd qev = p.qes.eigenvalues();
  const MatrixXd Qhalf =
      p.qes.eigenvectors() * qev.cwiseMax(0.0).cwiseSqrt().asDiagonal() * p.qes.eigenvectors().transpose();
  if (std::string e = pbh_detectability(A, Qhalf, mode_tol); !e.empty()) return fail(RiccatiStatus::not_detectable, e);
  return std::nullopt;
}

// The stabilising solution X from the ordered Schur form of the Hamiltonian [A -G; -Q -A^T]:
// X U11 = U21 on its stable invariant subspace. Returns the failure, or nothing with X filled.
std::optional<RiccatiResult> schur_solution(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q, MatrixXd& X) {
  const Index n = A.rows();
  MatrixXd H(2 * n, 2 * n);
  H << A, -G, -Q, -A.transpose();
  Eigen::ComplexSchur<MatrixXcd> schur(H.cast<cplx>());
  if (schur.info() != Eigen::Success)
    return fail(RiccatiStatus::no_solution, "the Schur form of the Hamiltonian did not converge");
  MatrixXcd T = schur.matrixT();
  MatrixXcd U = schur.matrixU();
  const double axis_tol = kAxisRelTol * H.norm();
  for (Index i = 0; i < 2 * n; ++i) {
    if (std::abs(T(i, i).real()) <= axis_tol)
      return fail(RiccatiStatus::no_solution,
                  "the Hamiltonian has an eigenvalue on the imaginary axis, lambda = " + format_complex(T(i, i)));
  }
  if (reorder_stable_first(T, U) != n)
    return fail(RiccatiStatus::no_solution, "the Hamiltonian does not have exactly n stable eigenvalues");
  const MatrixXcd U11 = U.topLeftCorner(n, n);
  const MatrixXcd U21 = U.bottomLeftCorner(n, n);
  {
    Eigen::JacobiSVD<MatrixXcd> svd(U11);
    const Eigen::VectorXd& s = svd.singularValues();
    if (!(s(n - 1) > kU11MinRcond * s(0)))
      return fail(RiccatiStatus::no_solution, "the stable invariant subspace is not a graph (U11 is singular)");
  }
  // X U11 = U21  <=>  U11^T X^T = U21^T.
  const MatrixXcd Xt = U11.transpose().fullPivLu().solve(U21.transpose());
  X = Xt.transpose().real();
  X = 0.5 * (X + X.transpose()).eval();
  if (!X.allFinite()) return fail(RiccatiStatus::no_solution, "the Schur solution has non-finite entries");
  return std::nullopt;
}

// Newton-Kleinman refinement of X while the residual falls; returns the residual matrix of the
// X kept. The step X+ solving A_k^T X+ + X+ A_k + Q + K_k^T R K_k = 0 is taken in its equivalent
// correction form X+ = X + D, A_k^T D + D A_k + Res(X) = 0, which keeps the rounding of the
// right-hand side at the size of the residual instead of the size of X.
MatrixXd newton_refine(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const LqrProblem& p, MatrixXd& X) {
  const MatrixXd& Q = p.Q;
  MatrixXd Res = care_residual_matrix(A, G, Q, X);
  double residual = Res.norm() / std::max(1.0, Q.norm());
  for (int step = 0; step < kMaxNewtonSteps; ++step) {
    const MatrixXd Kk = p.rllt.solve(B.transpose() * X);
    const MatrixXd Ak = A - B * Kk;
    MatrixXd D;
    if (!solve_lyapunov(Ak, Res, D)) break;
    const MatrixXd Xn = X + D;
    const MatrixXd Resn = care_residual_matrix(A, G, Q, Xn);
    const double rn = Resn.norm() / std::max(1.0, Q.norm());
    if (!(rn < residual)) break;
    X = Xn;
    Res = Resn;
    residual = rn;
  }
  return Res;
}

// The gain K = R^-1 B^T X and the closed-loop poles of A - B K, sorted by real then imaginary
// part; a failure unless every pole is stable.
RiccatiResult gain_and_poles(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const LqrProblem& p,
                             const MatrixXd& X, const MatrixXd& Res) {
  const MatrixXd K = p.rllt.solve(B.transpose() * X);
  VectorXcd poles;
  if (!real_eigenvalues(A - B * K, poles))
    return fail(RiccatiStatus::no_solution, "the closed-loop eigenvalues could not be computed");
  std::sort(poles.data(), poles.data() + poles.size(), [](const cplx& a, const cplx& b) {
    return a.real() < b.real() || (a.real() == b.real() && a.imag() < b.imag());
  });
  for (Index i = 0; i < poles.size(); ++i) {
    if (!(poles(i).real() < 0.0))
      return fail(RiccatiStatus::no_solution,
                  "the computed gain does not stabilise A - B K (closed-loop pole " + format_complex(poles(i)) + ")");
  }
  RiccatiResult r;
  r.status = RiccatiStatus::ok;
  r.X = X;
  r.K = K;
  r.closed_loop_poles = poles;
  r.residual = Res.norm() / (p.Q.norm() + 2.0 * A.norm() * X.norm() + X.squaredNorm() * G.norm());
  return r;
}

// The body of lqr(); may only throw std::bad_alloc (caught by the caller).
RiccatiResult lqr_impl(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q_in, const MatrixXd& R_in) {
  LqrProblem p;
  if (auto f = validate(A, B, Q_in, R_in, p)) return *f;
  if (auto f = check_structure(A, B, p)) return *f;
  const MatrixXd RinvBt = p.rllt.solve(B.transpose());  // m x n
  MatrixXd G = B * RinvBt;
  G = 0.5 * (G + G.transpose()).eval();
  MatrixXd X;
  if (auto f = schur_solution(A, G, p.Q, X)) return *f;
  const MatrixXd Res = newton_refine(A, B, G, p, X);
  return gain_and_poles(A, B, G, p, X, Res);
}

}  // namespace

// Validates, checks stabilisability/detectability, solves by ordered Schur, refines by Newton.
RiccatiResult lqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  try {
    return lqr_impl(A, B, Q, R);
  } catch (...) {  // only std::bad_alloc can get here
    RiccatiResult r;
    r.status = RiccatiStatus::no_solution;
    r.message = "out of memory";  // short enough for the small-string buffer: no allocation
    return r;
  }
}

// PBH stabilisability test; "" when (A, B) is stabilisable, else the offending mode.
std::string stabilisability_problem(const MatrixXd& A, const MatrixXd& B, double tol) {
  try {
    if (std::string p = check_ab(A, B); !p.empty()) return p;
    return pbh_stabilisability(A, B, tol);
  } catch (...) {  // only std::bad_alloc can get here
    return "out of memory";  // short enough for the small-string buffer: no allocation
  }
}

}  // namespace wallpush
