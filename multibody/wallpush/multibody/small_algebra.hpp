// wallpush/multibody/small_algebra.hpp: the small dense algebra of the multibody equations on
// a generic scalar T (double, Ceres jets, the lock-step kernel's lanes): 3-vectors, row-major
// 3x3 matrices, and the 4x4 LDL^T of (M14) (multibody_model.hpp's formula block):
//   (M14) M = L D L^T, L unit lower triangular; q = M^-1 f by L y = f, D z = y, L^T q = z.
#pragma once

#include <array>

namespace wallpush::multibody {

/// A 3-vector and a row-major 3x3 matrix on T.
template <class T>
using Vec3 = std::array<T, 3>;
template <class T>
using Mat3 = std::array<T, 9>;

template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
/// R v and R^T v.
template <class T>
inline Vec3<T> mul(const Mat3<T>& R, const Vec3<T>& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
template <class T>
inline Vec3<T> mul_transposed(const Mat3<T>& R, const Vec3<T>& v) {
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}

/// (M14) M = L D L^T of a symmetric positive definite 4x4 matrix: L unit lower triangular and
/// 1 / D, so that several right-hand sides share one factorisation.
template <class T>
struct Ldlt4 {
  T L[4][4];
  T Dinv[4];
};

template <class T>
Ldlt4<T> ldlt4_factor(const T (&M)[4][4]) {
  // E_ij = L_ij D_j is formed first, so a pivot costs one reciprocal and no square root.
  Ldlt4<T> F;
  T E[4][4];
  #pragma GCC unroll 4
  for (int j = 0; j < 4; ++j) {
    T d = M[j][j];
    #pragma GCC unroll 4
    for (int kk = 0; kk < j; ++kk) d = d - E[j][kk] * F.L[j][kk];
    F.Dinv[j] = T(1) / d;
    #pragma GCC unroll 4
    for (int i = j + 1; i < 4; ++i) {
      T e = M[i][j];
      #pragma GCC unroll 4
      for (int kk = 0; kk < j; ++kk) e = e - E[i][kk] * F.L[j][kk];
      E[i][j] = e;
      F.L[i][j] = e * F.Dinv[j];
    }
  }
  return F;
}

/// (M14) L y = f, D z = y, L^T q = z: q = M^-1 f.
template <class T>
std::array<T, 4> ldlt4_solve(const Ldlt4<T>& F, const T (&f)[4]) {
  T y[4];
  #pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) {
    T s = f[i];
    #pragma GCC unroll 4
    for (int kk = 0; kk < i; ++kk) s = s - F.L[i][kk] * y[kk];
    y[i] = s;
  }
  std::array<T, 4> q;
  #pragma GCC unroll 4
  for (int i = 3; i >= 0; --i) {
    T s = y[i] * F.Dinv[i];
    #pragma GCC unroll 4
    for (int kk = i + 1; kk < 4; ++kk) s = s - F.L[kk][i] * q[kk];
    q[i] = s;
  }
  return q;
}

}  // namespace wallpush::multibody
