// wallpush/multibody/multibody_linear.cpp: (L1)-(L3) of multibody_linear.hpp by Ceres jets.
#include "wallpush/multibody/multibody_linear.hpp"

#include <ceres/jet.h>

#include <Eigen/LU>
#include <cmath>

#include "wallpush/multibody/multibody_plant.hpp"

namespace wallpush::multibody {

namespace {

using Jet = ceres::Jet<double, 12>;  // 8 states, then 4 inputs

/// The equilibrium state and input at theta_bar.
void equilibrium(const VehicleParams& v, double theta_bar, double x[8], double u[4]) {
  for (int i = 0; i < 8; ++i) x[i] = 0;
  x[kServo] = theta_bar;
  u[0] = v.mass * kGravity / std::cos(theta_bar);
  u[1] = u[2] = u[3] = 0;
}

/// The vehicle's coefficients on jets J and the equilibrium state at theta_bar, its entries the
/// jets' first 8 directions; u0 the equilibrium input.
template <class J>
void seeded_equilibrium(const VehicleParams& v, double theta_bar, MultibodyCoefficients<J>& cj, std::array<J, 8>& x,
                        double u0[4]) {
  const MultibodyCoefficients<double> c = multibody_coefficients(v);
  cj = {J(c.mass), J(c.contact_distance), J(c.gravity), J(c.inertia_roll), J(c.inertia_pitch), J(c.inertia_yaw)};
  double x0[8];
  equilibrium(v, theta_bar, x0, u0);
  for (int i = 0; i < 8; ++i) x[i] = J(x0[i], i);
}

}  // namespace

MultibodyLinearisation linearise_multibody(const VehicleParams& v, double theta_bar) {
  MultibodyCoefficients<Jet> cj;
  std::array<Jet, 8> x;
  double u0[4];
  seeded_equilibrium(v, theta_bar, cj, x, u0);
  const Jet u[4] = {Jet(u0[0], 8), Jet(u0[1], 9), Jet(u0[2], 10), Jet(u0[3], 11)};
  const Jet w[4] = {Jet(0), Jet(0), Jet(0), Jet(0)};
  MultibodyLinearisation L;
  multibody_derivative(x, u[0], u[1], u[2], u[3], w, cj, [&L](int i, const Jet& d) {
    for (int j = 0; j < 8; ++j) L.A(i, j) = d.v[j];
    for (int j = 0; j < 4; ++j) L.B(i, j) = d.v[8 + j];
  });
  // (L2): the measured roll and its rate against the lateral coordinates.
  const auto k = multibody_kinematics<Jet>(x, cj.contact_distance);
  const auto e = euler_zyx(k.R, k.w);
  const int lateral[4] = {kPsi, kPsiRate, kRho, kRhoRate};
  const Jet* z[4] = {&x[kPsi], &x[kPsiRate], &e.roll, &e.roll_rate};
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) L.C(r, col) = z[r]->v[lateral[col]];
  return L;
}

void exact_contact_yaw_model(const VehicleParams& v, double theta_bar, Eigen::Matrix4d* A,
                             Eigen::Matrix<double, 4, 2>* B) {
  const MultibodyLinearisation L = linearise_multibody(v, theta_bar);
  const int lateral[4] = {kPsi, kPsiRate, kRho, kRhoRate};
  Eigen::Matrix4d Al;
  Eigen::Matrix<double, 4, 2> Bl;
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) Al(r, col) = L.A(lateral[r], lateral[col]);
    Bl(r, 0) = L.B(lateral[r], 1);  // tau_x = tau_phi
    Bl(r, 1) = L.B(lateral[r], 3);  // tau_z = tau_psi
  }
  *A = L.C * Al * L.C.inverse();  // (L3)
  *B = L.C * Bl;
}

Eigen::Matrix<double, 8, 8> multibody_closed_loop(const VehicleParams& v, const ContactLaw& law, double theta_bar) {
  using J8 = ceres::Jet<double, 8>;
  MultibodyCoefficients<J8> cj;
  std::array<J8, 8> x;
  double u0[4];
  seeded_equilibrium(v, theta_bar, cj, x, u0);
  // y(x): what MultibodyPlant::measure gives the controller.
  const auto e = multibody_law_inputs<J8>(x, cj.contact_distance);
  const CommandOf<J8> u = contact_law<J8>(law, x[kPsi], x[kPsiRate], e.roll, e.roll_rate, e.pitch, e.pitch_rate, e.z,
                                          e.vz, J8(theta_bar), J8(0), J8(0));
  const J8 w[4] = {J8(0), J8(0), J8(0), J8(0)};
  Eigen::Matrix<double, 8, 8> A;
  multibody_derivative(x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, w, cj, [&A](int i, const J8& d) {
    for (int j = 0; j < 8; ++j) A(i, j) = d.v[j];
  });
  return A;
}

}  // namespace wallpush::multibody
