// tests/multibody/test_multibody.cpp: the multibody plant (multibody_model.hpp, eqs. M1-M11)
// against an independent MuJoCo 2.2 model of the same mechanism (mujoco_mechanism.hpp), both at
// RK4 1 ms, fed the same inputs: every coordinate within 1e-6 rad over 4 s and the wall force
// within 1e-4 N, open loop with random torques and closed loop with the
// contact controller (contact-yaw steps at 2, 6 and 15 N, a contact-pitch release, the report's
// 20 dBW disturbance with the same draws fed to both). Plus known answers: the static balance
// of eq. 11 and the report's model as the small-pitch limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "measured.hpp"
#include "mujoco_mechanism.hpp"
#include "validation_rows.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/disturbance.hpp"
#include "wallpush/mixer.hpp"
#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/noise.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::multibody {
namespace {

using test::MechanismParams;
using test::MujocoMechanism;

constexpr double kH = 1e-3;  // s

MechanismParams mechanism_of(const VehicleParams& v) {
  const auto c = multibody_coefficients(v);
  return {c.mass, c.contact_distance, c.inertia_roll, c.inertia_pitch, c.inertia_yaw, kH};
}

std::array<double, 4> q_of(const MultibodyState& x) { return {x[kPsi], x[kTheta], x[kRho], x[kServo]}; }
std::array<double, 4> qd_of(const MultibodyState& x) { return {x[kPsiRate], x[kThetaRate], x[kRhoRate], x[kServoRate]}; }
MultibodyState state_of(const MujocoMechanism& m) {
  MultibodyState x;
  const auto q = m.q(), qd = m.qdot();
  for (int i = 0; i < 4; ++i) {
    x[2 * i] = q[i];
    x[2 * i + 1] = qd[i];
  }
  return x;
}

/// Largest differences seen over a run.
struct Worst {
  double angle = 0, rate = 0, force = 0, euler = 0;
};

/// Steps both from x0 for `duration` s: the command of `command(k, measurement)` (held), the
/// disturbance `w(k)` (rad/s^2 on Psi, Theta, rho, s); each side measures its own state.
template <class Command_, class W>
Worst compare(const VehicleParams& v, const MultibodyState& x0, double duration, Command_&& command, W&& w) {
  const MultibodyPlant plant(v, Integrator::rk4);
  MujocoMechanism mj(mechanism_of(v));
  mj.set_state(q_of(x0), qd_of(x0));
  MultibodyState x = x0;
  Worst worst;
  const long n = std::lround(duration / kH);
  for (long k = 0; k < n; ++k) {
    const Command u = command(k, plant.measure(x));
    // The same controller state must not be updated twice: the MuJoCo side gets the same u
    // (its own measurement is compared below instead).
    const WallForce f = plant.wall_force(x, u);
    const auto fm = mj.wall_force(u.thrust, {u.torque_roll, u.torque_pitch, u.torque_yaw});
    worst.force = std::max({worst.force, std::abs(f.normal - fm[0]), std::abs(f.lateral - fm[1]), std::abs(f.vertical - fm[2])});
    const auto wk = w(k);
    const AngularDisturbance wd{wk[0], wk[1], wk[2], wk[3]};
    x = plant.step(x, u, wd, kH);
    mj.step(u.thrust, {u.torque_roll, u.torque_pitch, u.torque_yaw}, wk);
    const MultibodyState xm = state_of(mj);
    for (int i = 0; i < 4; ++i) {
      worst.angle = std::max(worst.angle, std::abs(x[2 * i] - xm[2 * i]));
      worst.rate = std::max(worst.rate, std::abs(x[2 * i + 1] - xm[2 * i + 1]));
    }
    // (M10) against MuJoCo's own orientation.
    const Measurement y = plant.measure(x);
    const auto e = mj.zyx_euler();
    worst.euler = std::max({worst.euler, std::abs(y.roll - e[0]), std::abs(y.pitch - e[1]), std::abs(y.yaw - e[2])});
    if (!x.allFinite()) break;
  }
  return worst;
}

/// Records a run's largest differences to MuJoCo as the test's property `key`.
void record_worst(const std::string& key, const Worst& w) {
  test::record_measured(
      key, "largest differences to MuJoCo: angle %.2e rad, rate %.2e rad/s, wall force %.2e N, Euler %.2e rad", w.angle,
      w.rate, w.force, w.euler);
}

const std::array<double, 4> kNoW{0, 0, 0, 0};

TEST(MultibodyPlant, StaticBalanceOfEq11) {
  // Pushing F with the vehicle pitched by eq. 11 and thrust m g / cos(theta): at rest, the wall
  // force is F along x, on both the plant and MuJoCo.
  const VehicleParams v;
  const MultibodyPlant plant(v, Integrator::rk4);
  for (double F : {2.0, 7.27, 15.0}) {
    RigidState r = RigidState::Zero();
    r[kPitch] = pitch_for_force(v, F);
    const MultibodyState x0 = plant.initial_state(r);
    EXPECT_NEAR(x0[kServo], r[kPitch], 1e-15);
    const Command u{v.mass * kGravity / std::cos(r[kPitch]), 0, 0, 0};
    MultibodyState x = x0;
    for (int k = 0; k < 1000; ++k) x = plant.step(x, u, {}, kH);
    EXPECT_LT((x - x0).cwiseAbs().maxCoeff(), 1e-12) << F;
    const WallForce f = plant.wall_force(x, u);
    EXPECT_NEAR(f.normal, F, 1e-9);
    EXPECT_NEAR(f.lateral, 0, 1e-12);
    EXPECT_NEAR(f.vertical, 0, 1e-9);
  }
}

TEST(MultibodyModel, ClosedFormSolveIsTheLdltOfTheAssembledMassMatrix) {
  // (M15)-(M18) against (M14): the plant's closed form and the L D L^T of M assembled entry by
  // entry from the dot products of (M7), at 2000 random states (angles within 1.2 rad, rates
  // 4 rad/s), thrusts and torques, on a vehicle with three distinct inertias. An entry of M
  // that the closed form got wrong (a dropped coupling, a sign) moves q'' by far more than the
  // 1e-10 relative tolerance (rounding: about 1e-14).
  VehicleParams v;
  const MultibodyCoefficients<double> c = multibody_coefficients(v);
  ASSERT_GT(std::abs(c.inertia_yaw - c.inertia_roll), 1e-3 * c.inertia_yaw);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-4, 4), torque(-0.5, 0.5), thrust(0, 30);
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    std::array<double, kMultibodyStateSize> x;
    for (int i = 0; i < kMultibodyStateSize; ++i) x[i] = i % 2 == 0 ? angle(rng) : rate(rng);
    const auto k = multibody_body_kinematics<double>(x, c.contact_distance);
    const auto s = multibody_body_system<double>(x, thrust(rng), torque(rng), torque(rng), torque(rng), c, k);
    const std::array<double, 4> ref = ldlt4_solve(ldlt4_factor(s.M), s.f);
    const std::array<double, 4> q = multibody_solve<double>(s, c, k);
    double scale = 0;
    for (double r : ref) scale = std::max(scale, std::abs(r));
    for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(q[i] - ref[i]) / scale);
  }
  test::record_measured("largest relative difference", "%.2e", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(MultibodyPlant, InitialStateMeasuresTheRigidStatesAngles) {
  const VehicleParams v;
  const MultibodyPlant plant(v, Integrator::euler);
  RigidState r;
  r << 0.2, -0.3, 0.1, 0.05, 0.15, 0.4, 0.6, -0.2;
  const Measurement y = plant.measure(plant.initial_state(r));
  EXPECT_NEAR(y.contact_yaw, 0.2, 1e-15);
  EXPECT_NEAR(y.contact_pitch, 0.1, 1e-15);
  EXPECT_NEAR(y.roll, 0.15, 1e-12);
  EXPECT_NEAR(y.pitch, 0.6, 1e-12);
  EXPECT_NEAR(y.roll_rate, 0.4, 1e-9);
  EXPECT_NEAR(y.pitch_rate, -0.2, 1e-9);
}

using test::peak;
using test::step_run;

TEST(MultibodyPlant, AgreesWithTheReportsModelWhenHardlyPitched) {
  // The 0.08 rad contact-yaw step under the contact controller at 0.01 N: the vehicle is almost
  // upright, the terms the report drops (products of the pitch with the other angles) vanish and
  // the two plants agree; at 15 N they do not (0.0803 / 0.0955 rad peaks).
  const auto peak_difference = [](double force) {
    const auto f = "setpoints.force=" + std::to_string(force);
    const auto rigid = step_run({f, "plant=rigid"}).yaw, exact = step_run({f, "plant=multibody"}).yaw;
    EXPECT_EQ(rigid.size(), exact.size());
    double worst = 0, peak_r = 0, peak_m = 0;
    for (std::size_t k = 0; k < std::min(rigid.size(), exact.size()); ++k) {
      worst = std::max(worst, std::abs(rigid[k] - exact[k]));
      peak_r = std::max(peak_r, rigid[k]);
      peak_m = std::max(peak_m, exact[k]);
    }
    return std::array<double, 3>{worst, peak_r, peak_m};
  };
  const auto small = peak_difference(0.01), large = peak_difference(15.0);
  EXPECT_LT(small[0], 2e-5);
  EXPECT_NEAR(small[1], small[2], 1e-5);
  EXPECT_GT(large[0], 0.01);
  EXPECT_NEAR(large[1], 0.0803, 5e-4);  // the rigid plant: the report's model
  EXPECT_NEAR(large[2], 0.0955, 1e-3);  // the exact plant, as an independent MuJoCo model
}

TEST(MultibodyPlant, WhatTheReportsModelMisses) {
  // The 0.08 rad contact-yaw step under the report's gains (designed on
  // eq. 17), no motor limits, 6 s, from 2 to 31 N on both plants: the rows of docs/results.md's
  // table (validation_rows.hpp; bench/validation_tables prints it). The exact plant overshoots more and
  // pushes harder sideways, increasingly with the force up to 24 N (19 % at 15 N, as in an
  // independent MuJoCo model; above 20 % from 20 N), settles later, and from 28 N does not
  // settle within 2 % by 6 s; both stay stable to 31 N.
  double last_ratio = 0;
  for (double F : test::kYawStepForces) {
    const test::YawStepRow row = test::yaw_step_row(F);
    const test::StepRun &r = row.rigid, &m = row.multibody;
    EXPECT_TRUE(r.summary.stable && m.summary.stable) << F;
    const double ratio = peak(m.lateral, true) / peak(r.lateral, true);
    if (F >= 6) {
      EXPECT_GT(peak(m.yaw), peak(r.yaw) + 0.003) << F;
      if (F <= 24) { EXPECT_GT(ratio, last_ratio) << F; }  // the lateral force the report misses grows with the force
      if (F >= 20) { EXPECT_GT(ratio, 1.2) << F; }          // and stays above 20 % beyond
    }
    if (F == 15.0) {
      EXPECT_NEAR(peak(m.yaw) / peak(r.yaw), 1.19, 0.01);
      EXPECT_NEAR(ratio, 1.19, 0.01);
    }
    if (F >= 28) { EXPECT_FALSE(m.summary.settling_time_contact_yaw.has_value()) << F; }
    last_ratio = ratio;
  }
}

TEST(MultibodyVsMujoco, OpenLoopRandomTorques) {
  // Piecewise-constant random torques (changed every 20 ms) around the hover thrust of a 7.27 N
  // push, from a perturbed state; 4 s at RK4 1 ms.
  const VehicleParams v;
  const MultibodyPlant plant(v, Integrator::rk4);
  RigidState r = RigidState::Zero();
  r[kPitch] = pitch_for_force(v, 7.27);
  r[kContactYaw] = 0.05;
  r[kRoll] = -0.03;
  r[kContactPitchRate] = 0.1;
  const MultibodyState x0 = plant.initial_state(r);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> tau(-0.02, 0.02), thrust(-0.5, 0.5);
  Command u{};
  const double hover = v.mass * kGravity / std::cos(r[kPitch]);
  const Worst w = compare(v, x0, 4.0,
                          [&](long k, const Measurement&) {
                            if (k % 20 == 0) u = Command{hover + thrust(rng), tau(rng), tau(rng), tau(rng)};
                            return u;
                          },
                          [](long) { return kNoW; });
  record_worst("largest differences", w);
  EXPECT_LT(w.angle, 1e-6);
  EXPECT_LT(w.rate, 1e-5);
  EXPECT_LT(w.force, 1e-4);
  EXPECT_LT(w.euler, 1e-6);
}

/// The contact controller at 50 Hz (gains designed on eq. 17 for the report's vehicle) driving
/// both plants; returns the worst differences.
Worst closed_loop(double force, const Schedule& yaw_sp, const RigidState& start, double dbw) {
  const VehicleParams v;
  ContactGains g;
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  g.K = d.K;
  g.N = d.N;
  ContactController c(v, g, 0.02);
  const Mixer mixer(v, false);
  const MultibodyPlant plant(v, Integrator::rk4);
  RigidState r = start;
  r[kPitch] = pitch_for_force(v, force);
  const MultibodyState x0 = plant.initial_state(r);
  NormalStream noise(11);
  const double sigma = dbw > -100 ? sigma_from_dbw(dbw) : 0.0;
  Command u{};
  bool sat = false;
  return compare(v, x0, 4.0,
                 [&](long k, const Measurement& y) {
                   const double t = static_cast<double>(k) * kH;
                   if (k % 20 == 0) u = mixer.deliver(c.update(t, y, {force, yaw_sp(t), 0, 0}), &sat);
                   return u;
                 },
                 [&](long) {
                   if (sigma == 0) return kNoW;
                   const auto n = noise.next4();
                   return std::array<double, 4>{sigma * n[0], sigma * n[1], sigma * n[2], sigma * n[3]};
                 });
}

TEST(MultibodyVsMujoco, ClosedLoopContactYawStepsAt2And6And15N) {
  const Schedule step({{0, 0}, {0.4, 0}, {0.4, 0.08}});
  for (double F : {2.0, 6.0, 15.0}) {
    const Worst w = closed_loop(F, step, RigidState::Zero(), -1000);
    record_worst("largest differences at " + std::to_string(int(F)) + " N", w);
    EXPECT_LT(w.angle, 1e-6) << F << " N";
    EXPECT_LT(w.force, 1e-4) << F << " N";
    EXPECT_LT(w.euler, 1e-6) << F << " N";
  }
}

TEST(MultibodyVsMujoco, ClosedLoopContactPitchRelease) {
  RigidState start = RigidState::Zero();
  start[kContactPitch] = 0.1;
  const Worst w = closed_loop(6.0, Schedule(0.0), start, -1000);
  record_worst("largest differences", w);
  EXPECT_LT(w.angle, 1e-6);
  EXPECT_LT(w.force, 1e-4);
}

TEST(MultibodyVsMujoco, ClosedLoopUnderTheReportsDisturbance) {
  // 20 dBW on every coordinate, the same draws to both (MuJoCo: qfrc_applied = M(q) w).
  const Worst w = closed_loop(7.27, Schedule(0.0), RigidState::Zero(), 20);
  record_worst("largest differences", w);
  EXPECT_LT(w.angle, 1e-6);
  EXPECT_LT(w.force, 1e-4);
}

}  // namespace
}  // namespace wallpush::multibody
