// tests/core/test_model.cpp: known-answer tests of the vehicle, the rigid model (eqs. 8, 15,
// 18), its wall force and integrators, and the mixer.
#include <gtest/gtest.h>

#include <cmath>

#include "wallpush/mixer.hpp"
#include "wallpush/rigid_plant.hpp"

using namespace wallpush;

TEST(Vehicle, Section3InertiasAndDerivedNumbers) {
  const VehicleParams v;
  const Inertias I = inertias(v);
  // report-notes: I_phi = I_theta = 0.028056, I_psi = 0.056113, I_Psi = 0.40611, I_Theta = 0.37806.
  EXPECT_NEAR(I.roll, 0.028056, 1e-6);
  EXPECT_NEAR(I.pitch, 0.028056, 1e-6);
  EXPECT_NEAR(I.yaw, 0.056113, 1e-6);
  EXPECT_NEAR(I.contact_yaw, 0.40611, 1e-5);
  EXPECT_NEAR(I.contact_pitch, 0.37806, 1e-5);
  EXPECT_NEAR(max_pitch(v), 1.155, 1e-3);             // eq. 10 (report prints 1.159, see notes)
  EXPECT_NEAR(pitch_for_force(v, 15.0), 0.8294, 1e-4);  // eq. 11
  EXPECT_NEAR(pitch_for_force(v, 2.0), 0.1446, 1e-4);
}

TEST(Vehicle, OverridesAndValidation) {
  VehicleParams v;
  v.inertia.contact_yaw = 0.5;
  EXPECT_DOUBLE_EQ(inertias(v).contact_yaw, 0.5);
  EXPECT_EQ(vehicle_problem(v), "");
  v.mass = -1;
  EXPECT_NE(vehicle_problem(v).find("mass"), std::string::npos);
  v = VehicleParams{};
  v.max_motor_thrust = 3.0;  // 12 N < m g = 13.7 N
  EXPECT_NE(vehicle_problem(v).find("hover is infeasible"), std::string::npos);
}

namespace {
RigidState state(double psi, double dpsi, double th, double dth, double phi, double dphi, double pitch, double dpitch) {
  RigidState x;
  x << psi, dpsi, th, dth, phi, dphi, pitch, dpitch;
  return x;
}
}  // namespace

TEST(RigidModel, Eq8And18KnownValues) {
  const VehicleParams v;
  const auto c = rigid_coefficients(v);
  const double phi = 0.05, theta = 0.487, Th = 0.1, T = 15.5, tp = 0.3, tq = -0.2, ty = 0.1;
  const auto a = rigid_accelerations(phi, theta, Th, T, tp, tq, ty, c);
  const double expect_psi = (-std::sin(theta) * tp + std::cos(theta) * std::sin(phi) * tq +
                             std::cos(theta) * std::cos(phi) * ty + std::sin(phi) * T * 0.5) / 0.406113;
  EXPECT_NEAR(a.contact_yaw, expect_psi, 1e-4);
  EXPECT_NEAR(a.roll, tp / 0.028056, 1e-3);
  EXPECT_NEAR(a.pitch, tq / 0.028056, 1e-3);
  EXPECT_NEAR(a.contact_pitch, 0.5 * std::cos(Th) * (std::cos(phi) * std::cos(theta) * T - 1.4 * 9.81) / 0.378056, 1e-4);
}

TEST(RigidPlant, EquilibriumStaysAtRestAndNormalForceIsTSinTheta) {
  const VehicleParams v;
  for (Integrator integ : {Integrator::euler, Integrator::rk4}) {
    const RigidPlant p(v, integ);
    const double theta = 0.6;
    const double T = v.mass * kGravity / std::cos(theta);  // vertical balance, eq. 9 with phi = 0
    const Command u{T, 0, 0, 0};
    RigidState x = state(0, 0, 0, 0, 0, 0, theta, 0);
    for (int k = 0; k < 10000; ++k) x = p.step(x, u, {}, 1e-3);
    EXPECT_LT((x - state(0, 0, 0, 0, 0, 0, theta, 0)).cwiseAbs().maxCoeff(), 1e-12);
    const WallForce f = p.wall_force(x, u);
    EXPECT_NEAR(f.normal, T * std::sin(theta) * std::cos(0.0), 1e-9);
    EXPECT_NEAR(f.lateral, 0.0, 1e-9);
    EXPECT_NEAR(f.vertical, 0.0, 1e-9);
  }
}

TEST(RigidPlant, WallForceAtRollIncludesLateralThrust) {
  // At rest with roll phi (held by zero rates), the force is eq. 5 rotated by Psi.
  const VehicleParams v;
  const RigidPlant p(v, Integrator::euler);
  const double psi = 0.2, phi = 0.1, theta = 0.5, T = 16;
  const WallForce f = p.wall_force(state(psi, 0, 0, 0, phi, 0, theta, 0), {T, 0, 0, 0});
  // Inertial term: only the tangential acceleration r * Psi'' (eq. 8 with phi != 0) remains.
  const auto c = rigid_coefficients(v);
  const double psi_acc = std::sin(phi) * T * 0.5 / c.inertia_contact_yaw;
  const double fx = std::sin(theta) * std::cos(phi) * T, fy = -std::sin(phi) * T;
  const double th_acc = 0.5 * (std::cos(phi) * std::cos(theta) * T - v.mass * kGravity) / c.inertia_contact_pitch;
  // a_com = -r (u_P Psi'' + u_T Theta'') with Theta = 0: u_P = [-sP, cP, 0], u_T = [0, 0, -1] (cP sT = 0).
  const double ax = 0.5 * std::sin(psi) * psi_acc, ay = -0.5 * std::cos(psi) * psi_acc, az = 0.5 * th_acc;
  EXPECT_NEAR(f.normal, std::cos(psi) * fx - std::sin(psi) * fy - v.mass * ax, 1e-9);
  EXPECT_NEAR(f.lateral, std::sin(psi) * fx + std::cos(psi) * fy - v.mass * ay, 1e-9);
  EXPECT_NEAR(f.vertical, std::cos(theta) * std::cos(phi) * T - v.mass * kGravity - v.mass * az, 1e-9);
}

TEST(RigidModel, ComAccelerationMatchesFiniteDifferencesOfPosition) {
  // p(t) = -r u(Psi(t), Theta(t)) along a smooth trajectory; compare a_com with d2p/dt2.
  const double r = 0.5;
  const auto psi = [](double t) { return 0.3 * std::sin(2 * t) + 0.1 * t; };
  const auto th = [](double t) { return 0.2 * std::cos(3 * t); };
  const auto pos = [&](double t, int i) {
    const double P = psi(t), T = th(t);
    const double u[3] = {std::cos(T) * std::cos(P), std::cos(T) * std::sin(P), -std::sin(T)};
    return -r * u[i];
  };
  for (double t : {0.1, 0.7, 1.3}) {
    const double e = 1e-4;
    const double dP = (psi(t + e) - psi(t - e)) / (2 * e), ddP = (psi(t + e) - 2 * psi(t) + psi(t - e)) / (e * e);
    const double dT = (th(t + e) - th(t - e)) / (2 * e), ddT = (th(t + e) - 2 * th(t) + th(t - e)) / (e * e);
    double a[3];
    rigid_com_acceleration(psi(t), dP, ddP, th(t), dT, ddT, r, a);
    for (int i = 0; i < 3; ++i) {
      const double fd = (pos(t + e, i) - 2 * pos(t, i) + pos(t - e, i)) / (e * e);
      EXPECT_NEAR(a[i], fd, 2e-5) << "component " << i << " at t=" << t;
    }
  }
}

TEST(RigidPlant, Rk4IsFourthOrderAndEulerFirst) {
  const VehicleParams v;
  const Command u{15.0, 0.02, 0.01, 0.01};
  const RigidState x0 = state(0.05, 0, 0.02, 0, 0.01, 0, 0.45, 0);
  const auto run = [&](Integrator integ, double h) {
    const RigidPlant p(v, integ);
    RigidState x = x0;
    const int n = static_cast<int>(std::lround(0.5 / h));
    for (int k = 0; k < n; ++k) x = p.step(x, u, {}, h);
    return x;
  };
  const RigidState ref = run(Integrator::rk4, 1e-4);
  const double e_rk_1 = (run(Integrator::rk4, 1e-2) - ref).norm(), e_rk_2 = (run(Integrator::rk4, 5e-3) - ref).norm();
  const double e_eu_1 = (run(Integrator::euler, 1e-3) - ref).norm(), e_eu_2 = (run(Integrator::euler, 5e-4) - ref).norm();
  EXPECT_NEAR(std::log2(e_rk_1 / e_rk_2), 4.0, 0.3);
  EXPECT_NEAR(std::log2(e_eu_1 / e_eu_2), 1.0, 0.1);
}

// The Euler step, written out on the state and inlined into the loop, is integrator.hpp's
// x+ = x + h f(x) to the bit (f from derivative(), the array path RK4 and the kernel use), and
// within 1e-12 of the same step with f evaluated from eqs. 8, 15, 18 by std::sin and std::cos
// (fast_sincos is within 2 ulp of them): a wrong index or a lost disturbance term fails both.
TEST(RigidPlant, EulerStepIsXPlusHTimesTheDerivativeToTheBit) {
  const VehicleParams v;
  const RigidPlant p(v, Integrator::euler);
  const auto c = rigid_coefficients(v);
  const double h = 1e-3;
  const RigidState xs[] = {state(0.05, -0.3, 0.02, 0.1, 0.01, 0.2, 0.45, -0.05),
                           state(-0.7, 1.2, -0.4, -0.9, -0.6, 0.8, -1.3, 2.0),
                           state(2.9, 0, 0.9, 0, 0.95, 0, 1.5, 0)};
  const Command us[] = {{15.0, 0.02, 0.01, 0.01}, {3.0, -0.4, 0.3, -0.2}};
  const AngularDisturbance ws[] = {{}, {0.8, -1.1, 2.3, -0.7}};
  int checked = 0;
  for (const RigidState& x : xs)
    for (const Command& u : us)
      for (const AngularDisturbance& w : ws) {
        const RigidState got = p.step(x, u, w, h);
        const RigidState d = p.derivative(x, u, w);
        const double sp = std::sin(x[kRoll]), cp = std::cos(x[kRoll]), st = std::sin(x[kPitch]),
                     ct = std::cos(x[kPitch]);
        const double ref[kRigidStateSize] = {
            x[kContactYawRate],
            (-st * u.torque_roll + ct * sp * u.torque_pitch + ct * cp * u.torque_yaw +
             sp * u.thrust * c.contact_distance) / c.inertia_contact_yaw + w.contact_yaw,
            x[kContactPitchRate],
            c.contact_distance * std::cos(x[kContactPitch]) * (cp * ct * u.thrust - c.mass * c.gravity) /
                    c.inertia_contact_pitch + w.contact_pitch,
            x[kRollRate], u.torque_roll / c.inertia_roll + w.roll,
            x[kPitchRate], u.torque_pitch / c.inertia_pitch + w.pitch};
        for (int i = 0; i < kRigidStateSize; ++i) {
          EXPECT_EQ(got[i], x[i] + h * d[i]) << "entry " << i;
          EXPECT_NEAR(got[i], x[i] + h * ref[i], 1e-12 * (1 + std::abs(x[i]))) << "entry " << i;
          ++checked;
        }
      }
  EXPECT_EQ(checked, 3 * 2 * 2 * kRigidStateSize);
}

TEST(RigidPlant, MeasurementGeometry) {
  const RigidPlant p(VehicleParams{}, Integrator::euler);
  const Measurement y = p.measure(state(0.3, 0.1, 0.2, -0.05, 0, 0, 0.4, 0));
  EXPECT_NEAR(std::hypot(std::hypot(y.x, y.y), y.z), 0.5, 1e-12);  // on the sphere of radius r
  EXPECT_NEAR(y.z, 0.5 * std::sin(0.2), 1e-12);
  EXPECT_NEAR(y.yaw, 0.3, 0);
  // Velocity is tangent to the sphere.
  EXPECT_NEAR(y.x * y.vx + y.y * y.vy + y.z * y.vz, 0.0, 1e-12);
}

TEST(Mixer, HoverGivesFourEqualThrustsAndRoundTrips) {
  const VehicleParams v;
  const Mixer m(v, true);
  const auto f = m.motor_thrusts({v.mass * kGravity, 0, 0, 0});
  for (double fi : f) EXPECT_NEAR(fi, v.mass * kGravity / 4, 1e-12);
  const Command c{15.0, 0.3, -0.2, 0.05};
  const Command back = m.from_motors(m.motor_thrusts(c));
  EXPECT_NEAR(back.thrust, c.thrust, 1e-12);
  EXPECT_NEAR(back.torque_roll, c.torque_roll, 1e-12);
  EXPECT_NEAR(back.torque_pitch, c.torque_pitch, 1e-12);
  EXPECT_NEAR(back.torque_yaw, c.torque_yaw, 1e-12);
  // Positive roll torque lifts the left (+y) motors; positive pitch the rear (-x) ones.
  const auto fr = m.motor_thrusts({0, 1, 0, 0});
  EXPECT_GT(fr[1], 0); EXPECT_GT(fr[2], 0); EXPECT_LT(fr[0], 0); EXPECT_LT(fr[3], 0);
}

TEST(Mixer, SaturationClipsAndIsReported) {
  const VehicleParams v;
  const Mixer m(v, true), ideal(v, false);
  bool sat = false;
  const Command ok = m.deliver({14.0, 0.1, 0.1, 0.01}, &sat);
  EXPECT_FALSE(sat);
  EXPECT_NEAR(ok.thrust, 14.0, 1e-12);
  const Command big{40.0, 0, 0, 0};  // 10 N per motor > 8.5 N
  const Command d = m.deliver(big, &sat);
  EXPECT_TRUE(sat);
  EXPECT_NEAR(d.thrust, 4 * 8.5, 1e-12);
  for (double fi : m.motor_thrusts(d)) {
    EXPECT_GE(fi, -1e-12);
    EXPECT_LE(fi, 8.5 + 1e-12);
  }
  const Command y = m.deliver({5.0, 0, 0, 0.5}, &sat);  // yaw demand drives two motors below 0
  EXPECT_TRUE(sat);
  EXPECT_LT(y.torque_yaw, 0.5);
  const Command id = ideal.deliver(big, &sat);
  EXPECT_FALSE(sat);
  EXPECT_EQ(id.thrust, 40.0);
}

#include "wallpush/scenario.hpp"

TEST(Vehicle, ShippedVehicleFileEqualsTheBuiltIn) {
  const VehicleParams f = load_vehicle_file(std::string(WALLPUSH_SCENARIOS) + "/vehicles/report-quadrotor.yaml");
  const VehicleParams b;
  EXPECT_EQ(f.mass, b.mass);
  EXPECT_EQ(f.arm_mass, b.arm_mass);
  EXPECT_EQ(f.arm_length, b.arm_length);
  EXPECT_EQ(f.contact_distance, b.contact_distance);
  EXPECT_EQ(f.max_motor_thrust, b.max_motor_thrust);
  EXPECT_EQ(f.yaw_moment_coefficient, b.yaw_moment_coefficient);
  EXPECT_EQ(f.end_effector_mass, b.end_effector_mass);
  EXPECT_FALSE(f.inertia.roll.has_value());
  EXPECT_FALSE(f.friction.has_value());
}
