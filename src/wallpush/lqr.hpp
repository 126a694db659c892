// wallpush/lqr.hpp: continuous-time algebraic Riccati equation (CARE) and LQR gain design.
//
// Solves  A^T X + X A - X B R^{-1} B^T X + Q = 0  for the stabilising X (A - B K Hurwitz),
// K = R^{-1} B^T X, by the ordered complex Schur form of the Hamiltonian
//   H = [ A   -B R^{-1} B^T ]
//       [ -Q  -A^T          ]
// (Eigen's ComplexSchur, then Givens swaps that move the n stable eigenvalues to the top-left;
//  X = U21 U11^{-1}), refined by Newton-Kleinman steps. Status returns, no exceptions: the
// caller (the design step, the CLI) decides how to report a failure.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace wallpush {

/// Why a Riccati/LQR solve did not give a stabilising solution.
enum class RiccatiStatus {
  ok,                ///< X is the stabilising solution
  bad_input,         ///< wrong sizes, non-finite entries, Q not symmetric PSD, R not SPD
  not_stabilisable,  ///< a mode with Re(lambda) >= 0 is not controllable from B (PBH test)
  not_detectable,    ///< a mode with Re(lambda) >= 0 is not observable in Q
  no_solution        ///< the Hamiltonian has eigenvalues on the imaginary axis, or U11 singular
};

/// Result of solve_care / lqr. On failure, `message` says which mode or check failed.
struct RiccatiResult {
  RiccatiStatus status = RiccatiStatus::bad_input;
  Eigen::MatrixXd X;                 ///< stabilising solution (n x n), empty on failure
  Eigen::MatrixXd K;                 ///< LQR gain R^{-1} B^T X (m x n), empty on failure
  Eigen::VectorXcd closed_loop_poles;///< eigenvalues of A - B K, sorted by real part then imag
  /// Backward error ||CARE(X)||_F / (||Q||_F + 2 ||A||_F ||X||_F + ||X||_F^2 ||B R^-1 B^T||_F).
  double residual = 0.0;
  std::string message;               ///< empty when ok
  bool ok() const { return status == RiccatiStatus::ok; }
};

/// Solves the CARE for the LQR problem min integral x^T Q x + u^T R u, with x' = A x + B u.
/// A: n x n, B: n x m, Q: n x n symmetric positive semi-definite, R: m x m symmetric positive
/// definite. Never throws; check `status`.
RiccatiResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                  const Eigen::MatrixXd& R);

/// The PBH stabilisability test: for every eigenvalue lambda of A with Re(lambda) >= -tol,
/// rank [A - lambda I, B] == n. Returns an empty string when stabilisable, otherwise a message
/// naming the uncontrollable eigenvalue.
std::string stabilisability_problem(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                    double tol = 1e-9);

}  // namespace wallpush
