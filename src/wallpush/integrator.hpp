// wallpush/integrator.hpp: the fixed-step integrators of every plant and path (scalar plants,
// the lock-step kernel), written once on a generic scalar T and state size N.
//
// With the input and the disturbance held over the step (zero-order hold), f(x) = x':
//   Euler:  x+ = x + h f(x)                                        (the report's)
//   RK4:    k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
//           x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4)                  (classical Runge-Kutta)
// Each entry is computed in the order written (no reassociation, no contraction), so a double
// run and a lane of the kernel give the same bits.
#pragma once

#include <array>
#include <string_view>

namespace wallpush {

/// Fixed-step integration method.
enum class Integrator { euler, rk4 };

/// Name as used in scenarios ("euler", "rk4").
constexpr std::string_view integrator_name(Integrator i) { return i == Integrator::euler ? "euler" : "rk4"; }

/// Euler's formula for one entry: x+_i = x_i + h f_i (the plants that write their Euler step on
/// their own state, to keep it in registers, use it entry by entry).
template <class T>
[[gnu::always_inline]] constexpr T euler_entry(T x, T h, T f) {
  return x + h * f;
}

/// One step of length h (s) of x' = f(x) by `method` (see the formula block).
template <class T, std::size_t N, class F>
[[gnu::always_inline]] inline std::array<T, N> integrate_step(Integrator method, const std::array<T, N>& x, const F& f,
                                                              T h) {
  std::array<T, N> out;
  const std::array<T, N> k1 = f(x);
  if (method == Integrator::euler) {
    for (std::size_t i = 0; i < N; ++i) out[i] = euler_entry(x[i], h, k1[i]);
    return out;
  }
  const T half = T(0.5) * h, sixth = h / T(6.0);
  std::array<T, N> xt;
  for (std::size_t i = 0; i < N; ++i) xt[i] = x[i] + half * k1[i];
  const std::array<T, N> k2 = f(xt);
  for (std::size_t i = 0; i < N; ++i) xt[i] = x[i] + half * k2[i];
  const std::array<T, N> k3 = f(xt);
  for (std::size_t i = 0; i < N; ++i) xt[i] = x[i] + h * k3[i];
  const std::array<T, N> k4 = f(xt);
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + sixth * (k1[i] + T(2.0) * k2[i] + T(2.0) * k3[i] + k4[i]);
  return out;
}

}  // namespace wallpush
