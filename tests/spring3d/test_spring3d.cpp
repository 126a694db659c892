// tests/spring3d/test_spring3d.cpp: the 3-D spring plant against what it must obey
// independently of its own equations: the energy balance of the mechanism computed from its
// definition (kinetic, spring and gravity energy from positions alone, powers of thrust,
// torques, damping and the wall), the multibody plant it converges to as the arm stiffens, the
// friction cone's onset and sliding in several directions of the wall plane, the static
// vertical bound |T cos(theta) - m g| <= mu T sin(theta), and lift-off and landing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim2d/helpers.hpp"
#include "measured.hpp"
#include "spring3d/slip_rows.hpp"
#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/spring3d/spring3d_plant.hpp"

namespace wallpush::spring3d {
namespace {

using sim2d::test::Capture;
using sim2d::test::shipped;
using Array = std::array<double, kSpring3dStateSize>;

static_assert(Plant<Spring3dPlant>, "the spring3d plant satisfies the core's Plant concept");

// ---- energy from the definition --------------------------------------------------------------

/// R = Rz(Psi) Ry(Theta) Rx(rho) Ry(s) and u = Rz(Psi) Ry(Theta) e_x by Eigen's rotations (not the
/// model's formulas).
Eigen::Matrix3d rotation(const Array& q) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(q[multibody::kPsi], Vector3d::UnitZ()) * AngleAxisd(q[multibody::kTheta], Vector3d::UnitY()) *
          AngleAxisd(q[multibody::kRho], Vector3d::UnitX()) * AngleAxisd(q[multibody::kServo], Vector3d::UnitY()))
      .toRotationMatrix();
}
Eigen::Vector3d centre_of_mass(const Array& q) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const Vector3d u = (AngleAxisd(q[multibody::kPsi], Vector3d::UnitZ()) *
                      AngleAxisd(q[multibody::kTheta], Vector3d::UnitY())) * Vector3d::UnitX();
  return Vector3d(q[kTipX], q[kTipY], q[kTipZ]) - q[kArmLength] * u;
}
/// q moved by e along its own rates (positions only): q(t + e) to first order.
Array drift(const Array& q, double e) {
  Array r = q;
  for (int i = 0; i < kSpring3dStateSize; i += 2) r[i] += e * q[i + 1];
  return r;
}
/// The centre of mass velocity and the angular velocity (W) by central differences of positions.
void velocities(const Array& q, Eigen::Vector3d& v, Eigen::Vector3d& w) {
  const double e = 1e-6;
  v = (centre_of_mass(drift(q, e)) - centre_of_mass(drift(q, -e))) / (2 * e);
  const Eigen::Matrix3d W = (rotation(drift(q, e)) - rotation(drift(q, -e))) / (2 * e) * rotation(q).transpose();
  w = Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

struct Mechanism {
  Spring3dCoefficients<double> c;
  double energy(const Array& q) const {
    Eigen::Vector3d v, w;
    velocities(q, v, w);
    const Eigen::Matrix3d R = rotation(q);
    const Eigen::Vector3d I(c.body.inertia_roll, c.body.inertia_pitch, c.body.inertia_yaw);
    const Eigen::Vector3d wb = R.transpose() * w;
    const Eigen::Vector3d ve(q[kTipXRate], q[kTipYRate], q[kTipZRate]);
    const double stretch = q[kArmLength] - c.body.contact_distance;
    return 0.5 * c.body.mass * v.squaredNorm() + 0.5 * wb.dot(I.cwiseProduct(wb)) + 0.5 * c.ee_mass * ve.squaredNorm() +
           0.5 * c.stiffness * stretch * stretch + c.body.gravity * (c.body.mass * centre_of_mass(q).z() + c.ee_mass * q[kTipZ]);
  }
  /// Power of thrust, body torques, the arm's damper and the wall's force on the tip, W.
  double power(const Array& q, const Command& u, const Vec3<double>& contact) const {
    Eigen::Vector3d v, w;
    velocities(q, v, w);
    const Eigen::Matrix3d R = rotation(q);
    const Eigen::Vector3d tau = R * Eigen::Vector3d(u.torque_roll, u.torque_pitch, u.torque_yaw);
    return u.thrust * R.col(2).dot(v) + tau.dot(w) - c.damping * q[kArmLengthRate] * q[kArmLengthRate] +
           contact[0] * q[kTipXRate] + contact[1] * q[kTipYRate] + contact[2] * q[kTipZRate];
  }
};

/// Integrates (S2)-(S7) in one mode with the test's own RK4 (no events) and returns the largest
/// |E(t) - E(0) - integral of the power| over the run, relative to the kinetic scale; `planar`:
/// with (S9), (S10) (sliding along +y), and *held_moved (if given) set to the largest
/// |Theta - Theta_0| + |z_e - z_e0| on the way.
double energy_balance_error(ContactMode mode, const Array& q0, const Command& u, double damping, double* moved,
                            bool planar = false, double* held_moved = nullptr) {
  Mechanism mech;
  const VehicleParams v;
  mech.c = {multibody::multibody_coefficients(v), v.end_effector_mass, 1e5, damping, planar};
  const double mu_k = 0.6, dy = planar ? 1.0 : std::cos(0.7), dz = planar ? 0.0 : std::sin(0.7);
  const auto accel = [&](const Array& q) {
    return spring3d_accelerations<double>(q, mode, mu_k, dy, dz, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw,
                                          mech.c);
  };
  const auto f = [&](const Array& q) {
    const auto a = accel(q);
    Array d{};
    for (int i = 0; i < 4; ++i) d[2 * i] = q[2 * i + 1], d[2 * i + 1] = a.qdd[i];
    d[kArmLength] = q[kArmLengthRate], d[kArmLengthRate] = a.ldd;
    for (int i = 0; i < 3; ++i) d[kTipX + 2 * i] = q[kTipXRate + 2 * i], d[kTipXRate + 2 * i] = a.a_e[i];
    return d;
  };
  const double h = 2e-6;
  Array q = q0;
  const double E0 = mech.energy(q);
  double work = 0, worst = 0, scale = 0;
  double p_prev = mech.power(q, u, accel(q).contact);
  for (int k = 0; k < 5000; ++k) {
    q = integrate_step(Integrator::rk4, q, f, h);
    const double p = mech.power(q, u, accel(q).contact);
    work += 0.5 * h * (p_prev + p);  // trapezoid: O(h^2) on a smooth power
    p_prev = p;
    scale = std::max(scale, std::abs(work));
    worst = std::max(worst, std::abs(mech.energy(q) - E0 - work));
    if (held_moved)
      *held_moved = std::max(*held_moved, std::abs(q[multibody::kTheta] - q0[multibody::kTheta]) + std::abs(q[kTipZ] - q0[kTipZ]));
  }
  *moved = std::hypot(q[kTipY] - q0[kTipY], q[kTipZ] - q0[kTipZ]) + std::abs(q[kTipX] - q0[kTipX]);
  return worst / std::max(scale, 1e-3);
}

/// A state with every coordinate away from its special values and every rate non-zero.
Array generic_state(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> a(-0.3, 0.3), r(-1.0, 1.0);
  Array q{};
  for (int i = 0; i < 4; ++i) q[2 * i] = a(g), q[2 * i + 1] = r(g);
  q[kArmLength] = 0.5 + 0.002 * r(g);
  q[kArmLengthRate] = 0.05 * r(g);
  q[kTipY] = 0.1 * r(g), q[kTipZ] = 0.1 * r(g);
  return q;
}

TEST(Spring3dModel, EveryModeObeysTheEnergyBalanceOfTheMechanism) {
  // dE/dt = thrust, torque, damper and wall power, with E from positions alone: any error in the
  // mass matrix, the Coriolis terms, (S3)'s centripetal term, the apparent mass (S5) or the
  // contact force breaks it by far more than the integration's 1e-7.
  const Command u{12.0, 0.05, -0.08, 0.02};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    double moved = 0;
    Array q = generic_state(seed);
    q[kTipX] = -0.05, q[kTipXRate] = 0.2 * (seed == 2 ? -1 : 1), q[kTipYRate] = 0.3, q[kTipZRate] = -0.2;
    const double lifted = energy_balance_error(ContactMode::lifted, q, u, 0.0, &moved);
    EXPECT_LT(lifted, 1e-6) << "lifted, seed " << seed;
    EXPECT_GT(moved, 1e-3);
    EXPECT_LT(energy_balance_error(ContactMode::lifted, q, u, 60.0, &moved), 1e-6) << "lifted, damped, seed " << seed;
    q[kTipX] = 0, q[kTipXRate] = 0;
    EXPECT_LT(energy_balance_error(ContactMode::sliding, q, u, 60.0, &moved), 1e-6) << "sliding, seed " << seed;
    EXPECT_GT(moved, 1e-3);
    q[kTipYRate] = q[kTipZRate] = 0;
    EXPECT_LT(energy_balance_error(ContactMode::stuck, q, u, 60.0, &moved), 1e-6) << "stuck, seed " << seed;
    EXPECT_EQ(moved, 0.0);
  }
}

TEST(Spring3dModel, ThePlanarConstraintIsWorklessAndHoldsThePlane) {
  // (S9), (S10): with contact pitch and the tip's height held (their rates 0), the constraint
  // forces do no work, so the same energy balance holds in every mode, with the rail's vertical
  // reaction in the wall power; Theta and z_e do not move (exactly: their rates stay 0).
  // Measured: at most 1.0e-6 (the integration's, as unconstrained, hence 2e-6). Jv_2 is left out
  // of (S4)-(S5) under the constraint, because with it the balance breaks by 5.9e-5 to 3.6e-2.
  const Command u{12.0, 0.05, -0.08, 0.02};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    double moved = 0, held = 0;
    Array q = generic_state(seed);
    q[multibody::kThetaRate] = 0, q[kTipZRate] = 0;
    q[kTipX] = -0.05, q[kTipXRate] = 0.2 * (seed == 2 ? -1 : 1), q[kTipYRate] = 0.3;
    const double e_lifted = energy_balance_error(ContactMode::lifted, q, u, 60.0, &moved, true, &held);
    wallpush::test::record_measured("lifted seed " + std::to_string(seed), "planar lifted seed %d: %.3g", int(seed),
                                    e_lifted);
    EXPECT_LT(e_lifted, 2e-6) << "lifted, seed " << seed;
    EXPECT_GT(moved, 1e-3);
    q[kTipX] = 0, q[kTipXRate] = 0;
    const double e_sliding = energy_balance_error(ContactMode::sliding, q, u, 60.0, &moved, true, &held);
    wallpush::test::record_measured("sliding seed " + std::to_string(seed), "planar sliding seed %d: %.3g", int(seed),
                                    e_sliding);
    EXPECT_LT(e_sliding, 2e-6) << "sliding, seed " << seed;
    EXPECT_GT(moved, 1e-3);
    q[kTipYRate] = 0;
    EXPECT_LT(energy_balance_error(ContactMode::stuck, q, u, 60.0, &moved, true, &held), 1e-6) << "stuck, seed " << seed;
    EXPECT_EQ(held, 0.0) << "seed " << seed;
  }
}

TEST(Spring3dModel, TheEnergyTestSeesAWrongApparentMass) {
  // The same balance with the tip 10 % heavier in the tip's equation than in the energy fails:
  // the test above has the power to see an error of that size.
  Array q = generic_state(4);
  q[kTipX] = -0.05, q[kTipXRate] = 0.2, q[kTipYRate] = 0.3, q[kTipZRate] = -0.2;
  Mechanism mech;
  const VehicleParams v;
  mech.c = {multibody::multibody_coefficients(v), v.end_effector_mass, 1e5, 0.0};
  Spring3dCoefficients<double> wrong = mech.c;
  wrong.ee_mass *= 1.1;
  const Command u{12.0, 0.05, -0.08, 0.02};
  const auto f = [&](const Array& s) {
    const auto a = spring3d_accelerations<double>(s, ContactMode::lifted, 0.6, 1.0, 0.0, u.thrust, u.torque_roll,
                                                  u.torque_pitch, u.torque_yaw, wrong);
    Array d{};
    for (int i = 0; i < 4; ++i) d[2 * i] = s[2 * i + 1], d[2 * i + 1] = a.qdd[i];
    d[kArmLength] = s[kArmLengthRate], d[kArmLengthRate] = a.ldd;
    for (int i = 0; i < 3; ++i) d[kTipX + 2 * i] = s[kTipXRate + 2 * i], d[kTipXRate + 2 * i] = a.a_e[i];
    return d;
  };
  const double E0 = mech.energy(q);
  double work = 0, p_prev = mech.power(q, u, {0, 0, 0});
  for (int k = 0; k < 5000; ++k) {
    q = integrate_step(Integrator::rk4, q, f, 2e-6);
    const double p = mech.power(q, u, {0, 0, 0});
    work += 1e-6 * (p_prev + p);
    p_prev = p;
  }
  EXPECT_GT(std::abs(mech.energy(q) - E0 - work) / std::abs(work), 1e-3);
}

// ---- the plant in scenarios ------------------------------------------------------------------

Capture run(const std::string& file, std::vector<std::string> sets, RunSummary* summary = nullptr) {
  Scenario s = shipped(file, sets);
  Capture c;
  const RunSummary r = run_on_plant(s, &c);
  if (summary) *summary = r;
  return c;
}

TEST(Spring3dPlant, ConvergesToTheMultibodyPlantAsTheArmStiffens) {
  // The contact-yaw step of fig. 10 at 6 and 15 N on spring3d within 0.5 % of
  // the step of the multibody plant at k = 1e5 N/m, and closer at 1e6.
  for (const char* force : {"6", "15"}) {
    const std::vector<std::string> common{"setpoints.force=" + std::string(force), "integrator=rk4", "output.rate=1000"};
    auto sets = common;
    sets.push_back("plant=multibody");
    const Capture mb = run("report-step-response.yaml", sets);
    double previous = 1;
    for (const char* k : {"1e5", "1e6"}) {
      auto s3 = common;
      s3.push_back("plant=spring3d");
      s3.push_back("spring.stiffness=" + std::string(k));
      const Capture sp = run("report-step-response.yaml", s3);
      ASSERT_EQ(sp.rows.size(), mb.rows.size());
      const auto a = mb.column("contact_yaw"), b = sp.column("contact_yaw"), stick = sp.column("stick");
      double worst = 0;
      for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
      const double rel = worst / 0.2;  // of the 0.2 rad step
      wallpush::test::record_measured(std::string("force ") + force + " N, k " + k + " N/m",
                                      "force %s N, k %s N/m: max |Psi_spring3d - Psi_multibody| = %.3g of the step",
                                      force, k, rel);
      EXPECT_LT(rel, 0.005) << force << " N, k " << k;
      EXPECT_LT(rel, previous) << "no closer at k = " << k;
      previous = rel;
      for (double v : stick) ASSERT_EQ(v, 1.0);  // it never slipped: the high-friction overlap
    }
  }
}

/// The onset and the first sliding of a run whose mu_s falls slowly under a steady load.
struct Onset {
  bool slipped = false;
  double ratio = 0, mu_s = 0;           ///< force ratio and mu_s on the last stuck row
  double load_direction = 0;            ///< atan2(F_vertical, F_lateral) on that row, rad
  double slip_direction = 0;            ///< the summary's first_slip_direction, rad
  double sliding_ratio_error = 0;       ///< largest |ratio / mu_k - 1| over the sliding rows in contact
  double moved_along = 0, moved = 0;    ///< tip displacement over the first 20 ms of the slip: along the slip direction, in all
  double thrust = 0, pitch = 0, roll = 0;  ///< on the last stuck row (N, rad)
};

/// The onset of the first slip on report-step-response.yaml under `sets`; unless
/// `ramp_friction` is false, mu_s falls from 0.8 to 0 over 40 s (2e-5 a step), mu_k = 0.75 mu_s.
Onset onset(std::vector<std::string> sets, bool ramp_friction = true) {
  sets.insert(sets.end(), {"plant=spring3d", "duration=40", "output.rate=1000"});
  if (ramp_friction) sets.insert(sets.end(), {"friction.static=[[0, 0.8], [40, 0]]", "friction.kinetic=[[0, 0.6], [40, 0]]"});
  RunSummary r;
  const Capture c = run("report-step-response.yaml", sets, &r);
  Onset o;
  const int stick = c.col("stick"), contact = c.col("contact"), ratio = c.col("force_ratio"), mus = c.col("mu_static"),
            muk = c.col("mu_kinetic"), fl = c.col("force_lateral"), fv = c.col("force_vertical"), ey = c.col("ee_y"),
            ez = c.col("ee_z"), th = c.col("thrust"), pi = c.col("pitch"), ro = c.col("roll");
  const std::size_t first = test::first_slip_row(c);
  if (first == 0) return o;
  o.slipped = true;
  const auto& last = c.rows[first - 1];
  o.ratio = last[ratio], o.mu_s = last[mus];
  o.load_direction = std::atan2(last[fv], last[fl]);
  o.slip_direction = r.plant_metrics.empty() ? 0 : [&] {
    for (const auto& [k, v] : r.plant_metrics)
      if (k.name == "first_slip_direction") return v;
    return 0.0;
  }();
  o.thrust = last[th], o.pitch = last[pi], o.roll = last[ro];
  for (std::size_t i = first; i < c.rows.size() && i < first + 20; ++i) {
    const auto& row = c.rows[i];
    if (row[stick] == 0 && row[contact] == 1)
      o.sliding_ratio_error = std::max(o.sliding_ratio_error, std::abs(row[ratio] / row[muk] - 1));
  }
  const std::size_t end = std::min(first + 20, c.rows.size() - 1);
  const double dy = c.rows[end][ey] - last[ey], dz = c.rows[end][ez] - last[ez];
  o.moved = std::hypot(dy, dz);
  o.moved_along = dy * std::cos(o.slip_direction) + dz * std::sin(o.slip_direction);
  return o;
}

TEST(Spring3dPlant, SlipStartsAtMuStaticAndSlidesAtMuKineticInEveryDirection) {
  // The load's direction in the wall plane set by the contact-yaw setpoint
  // (lateral) and by a controller model heavier or lighter than the vehicle (vertical: the arm,
  // massless on a free servo hinge, carries force along itself in the vertical plane, so the
  // vertical load follows the arm's inclination; a heavier model leaves the vehicle above the
  // contact (contact pitch +0.18 rad at 1.8 kg) and pushes the tip down, a lighter one lets it
  // sag below (-0.29 rad at 1.0 kg) and pushes it up); the
  // tip must start to slide when the force ratio reaches mu_s (within 1 %), slide at mu_k
  // (within 1 %) and move along its first-slip direction. That direction is near the load's but
  // not on it (within 0.2 rad): the tip's apparent mass is anisotropic (light across the arm in
  // the vertical plane, the servo hinge being free), so the slide starts where the acceleration
  // friction leaves points along the motion (Spring3dPlant::set_consistent_direction).
  struct Case {
    const char* name;
    std::vector<std::string> sets;
    double direction_lo, direction_hi;  // where the load must point, rad (0 = +y, pi/2 = up)
  };
  const double pi = std::numbers::pi;
  const std::vector<Case> cases{
      {"lateral +", {"setpoints.contact_yaw=[[0, 0], [1, 0], [1, 0.3]]"}, -0.3, 0.3},
      {"lateral -", {"setpoints.contact_yaw=[[0, 0], [1, 0], [1, -0.3]]"}, pi - 0.3, pi + 0.3},
      {"down", {"setpoints.contact_yaw=0", "controller.model.mass=1.8"}, -pi / 2 - 0.3, -pi / 2 + 0.3},
      {"up", {"setpoints.contact_yaw=0", "controller.model.mass=1.0"}, pi / 2 - 0.3, pi / 2 + 0.3},
      {"diagonal", {"setpoints.contact_yaw=[[0, 0], [1, 0], [1, 0.3]]", "controller.model.mass=1.0"}, 0, pi / 2},
  };
  for (const Case& k : cases) {
    const Onset o = onset(k.sets);
    ASSERT_TRUE(o.slipped) << k.name;
    double dir = o.load_direction;
    if (dir < k.direction_lo) dir += 2 * pi;
    wallpush::test::record_measured(
        std::string("onset ") + k.name,
        "%s onset at ratio %.4f with mu_s %.4f, load %.3f rad, slip %.3f rad, sliding |ratio/mu_k - 1| <= %.2g, "
        "moved %.3g m (%.3g along)",
        k.name, o.ratio, o.mu_s, o.load_direction, o.slip_direction, o.sliding_ratio_error, o.moved, o.moved_along);
    EXPECT_GT(dir, k.direction_lo) << k.name;
    EXPECT_LT(dir, k.direction_hi) << k.name;
    EXPECT_NEAR(o.ratio / o.mu_s, 1.0, 0.01) << k.name;
    EXPECT_NEAR(std::remainder(o.slip_direction - o.load_direction, 2 * pi), 0.0, 0.2) << k.name;
    EXPECT_LT(o.sliding_ratio_error, 0.01) << k.name;
    EXPECT_GT(o.moved, 1e-6) << k.name;
    EXPECT_GT(o.moved_along, 0.99 * o.moved) << k.name;
  }
}

TEST(Spring3dPlant, VerticalSlipStartsAtTheStaticBound) {
  // The literature's static contact limit |T cos(theta) - m g| <= mu_s T sin(theta) at the
  // onset of the downward slip (the heavier controller model): within 3 % (the vehicle is not
  // quite at rest; m is the vehicle's mass and the tip's; roll enters the thrust's vertical).
  const Onset o = onset({"setpoints.contact_yaw=0", "controller.model.mass=1.8"});
  ASSERT_TRUE(o.slipped);
  const VehicleParams v;
  const double m = v.mass + v.end_effector_mass;
  const double bound = std::abs(o.thrust * std::cos(o.pitch) * std::cos(o.roll) - m * kGravity) / (o.thrust * std::sin(o.pitch));
  wallpush::test::record_measured("onset down",
                                  "down: onset at mu_s %.4f; static bound |T cos(theta) - m g| / (T sin(theta)) = %.4f",
                                  o.mu_s, bound);
  EXPECT_NEAR(bound / o.mu_s, 1.0, 0.03);
}

TEST(Spring3dPlant, AFallingForceSlipsTheTipDownAtTheStaticBound) {
  // The force ramp: the heavier controller model loads the tip down at a
  // nearly constant vertical force while the normal force falls from 12 N to 3 N over 40 s
  // (0.225 N/s) at a fixed mu_s = 0.27: the tip slips down where the cone no longer holds it,
  // with the static bound at the onset within 3 % of mu_s (as above), at a normal force well
  // inside the ramp (the rows of the last stuck step, not an end effect).
  const Onset o = onset({"setpoints.contact_yaw=0", "controller.model.mass=1.8", "setpoints.force=[[0, 12], [40, 3]]",
                         "friction.static=0.27", "friction.kinetic=0.2"},
                        false);
  ASSERT_TRUE(o.slipped);
  const VehicleParams v;
  const double m = v.mass + v.end_effector_mass;
  const double bound = std::abs(o.thrust * std::cos(o.pitch) * std::cos(o.roll) - m * kGravity) / (o.thrust * std::sin(o.pitch));
  wallpush::test::record_measured(
      "onset on the force ramp",
      "force ramp: onset at ratio %.4f (mu_s %.2f), static bound %.4f, slip direction %.3f rad", o.ratio, o.mu_s, bound,
      o.slip_direction);
  EXPECT_NEAR(o.mu_s, 0.27, 1e-12);
  EXPECT_NEAR(o.ratio / o.mu_s, 1.0, 0.01);
  EXPECT_NEAR(bound / o.mu_s, 1.0, 0.03);
  EXPECT_NEAR(o.slip_direction, -std::numbers::pi / 2, 0.05);  // down the wall
}

/// What a wall-traversal run did: where the tip ended, how far it moved after the brake was
/// engaged for good (from `engaged_at`, s), the last time it slid (s), how many rows it was
/// lifted, lift_off_events / time_lifted (s) of the summary, and the rows written (fewer than
/// the duration's when the run diverged).
struct Traversal {
  double y = 0, z = 0, moved_after = 0, last_slid = 0, lifted_rows = 0, lift_offs = 0, time_lifted = 0;
  std::size_t rows = 0;
};

Traversal traverse(const std::string& file, double engaged_at, std::vector<std::string> sets = {}) {
  RunSummary r;
  const Capture c = run(file, std::move(sets), &r);
  const int t = c.col("t"), ey = c.col("ee_y"), ez = c.col("ee_z"), stick = c.col("stick"), contact = c.col("contact");
  Traversal out;
  out.rows = c.rows.size();
  if (c.rows.empty()) return out;
  out.y = c.rows.back()[ey];
  out.z = c.rows.back()[ez];
  const std::vector<double>* engaged = nullptr;
  for (const auto& row : c.rows) {
    if (row[contact] != 1) ++out.lifted_rows;
    if (row[stick] == 0) out.last_slid = std::max(out.last_slid, row[t]);
    if (row[t] >= engaged_at) {
      if (!engaged) engaged = &row;
      out.moved_after = std::max(out.moved_after, std::hypot(row[ey] - (*engaged)[ey], row[ez] - (*engaged)[ez]));
    }
  }
  for (const auto& [k, v] : r.plant_metrics) {
    if (k.name == "lift_off_events") out.lift_offs = v;
    if (k.name == "time_lifted") out.time_lifted = v;
  }
  wallpush::test::record_measured(
      sets.empty() ? std::string("traversal") : "traversal, " + sets[0],
      "%s: tip at (%.5f, %.5f) m, moved %.3g m after %.1f s, last slid at %.3f s, %g lift-offs for %.3f s",
      file.c_str(), out.y, out.z, out.moved_after, engaged_at, out.last_slid, out.lift_offs, out.time_lifted);
  return out;
}

TEST(Spring3dTraversal, SidewaysLandsAndHolds) {
  // Sideways: spring3d-wall-traversal.yaml steps the tip 0.3 m along the
  // wall at constant height, to (0.3, 0) m, in eighteen 0.25 s brake releases (2.5-9.55 s),
  // roll pushing it sideways (W4-W6) and W10 holding its height. The target is a point of the
  // wall plane, so both coordinates are asserted within 1 cm. Measured: it ends at (0.2961,
  // 0.0013) m, 4.1 mm from the target, moves 0 m after the brake is engaged for good (checked
  // from 9.8 s), last slips at 9.15 s, lifts off 5 times for 14 ms in all, after the brake stops
  // a moving tip. Seeds 1-4 give the same figures (no disturbance).
  // Power: with W10 off (step_gain 0: W7-W8 in each release) the tip rises 3.59 cm (measured;
  // one continuous release with W7-W8 rises 5.8 cm), so the height check fails without it.
  const Traversal r = traverse("spring3d-wall-traversal.yaml", 9.8);
  EXPECT_EQ(r.rows, 1501u);  // 15 s at 100 Hz: it ran to the end
  EXPECT_NEAR(r.y, 0.3, 0.01);
  EXPECT_NEAR(r.z, 0.0, 0.01);
  EXPECT_GT(r.last_slid, 7.0);  // it slid in many releases
  EXPECT_LT(r.last_slid, 9.6);  // and not after the brake
  EXPECT_LT(r.moved_after, 1e-4);
  EXPECT_LE(r.time_lifted, 0.03);
  const Traversal off = traverse("spring3d-wall-traversal.yaml", 9.8, {"controller.step_gain=0"});
  EXPECT_GT(std::abs(off.z), 0.02);
}

TEST(Spring3dTraversal, UpLandsAndHolds) {
  // Up: spring3d-wall-traversal-up.yaml steps the tip 0.3 m up the wall in
  // eleven 0.25 s brake releases (W10, stick-slip). Measured: the tip ends 1.5 mm below 0.3 m,
  // 0 m sideways, moves 0 m after the brake is engaged for good (last release ends at 6.75 s;
  // checked from 7.2 s), lifts off 6 times for 12 ms in all, each just after the brake stops a
  // moving tip. Asserted: within 1 cm, < 0.1 mm after, at most 30 ms lifted. No disturbance, so
  // the seed changes nothing (seeds 1-4 gave the same figures).
  // Power: the same brake schedule with W10 off (step_gain 0: W7-W8 in each release) does not
  // climb: the tip falls and the run diverges at 6.6 s (measured), so the landing is W10's.
  const Traversal r = traverse("spring3d-wall-traversal-up.yaml", 7.2);
  EXPECT_EQ(r.rows, 1201u);  // 12 s at 100 Hz: it ran to the end
  EXPECT_NEAR(r.z, 0.3, 0.01);
  EXPECT_NEAR(r.y, 0.0, 0.01);
  EXPECT_GT(r.last_slid, 4.5);  // it slid in several releases (the last slip: 5.19 s, measured)
  EXPECT_LT(r.last_slid, 7.0);  // and not after the brake
  EXPECT_LT(r.moved_after, 1e-4);
  EXPECT_LE(r.time_lifted, 0.03);
  const Traversal off = traverse("spring3d-wall-traversal-up.yaml", 7.2, {"controller.step_gain=0"});
  EXPECT_GT(std::abs(off.z - 0.3), 0.05);
}

TEST(Spring3dTraversal, DiagonalLandsAndHolds) {
  // Diagonal: spring3d-wall-traversal-diagonal.yaml moves the tip 0.3 m at 45
  // degrees, to (0.3/sqrt2, 0.3/sqrt2) = (0.2121, 0.2121) m, in the eleven releases of the up
  // scenario, roll pushing it sideways (W4-W6) and W10 up. Measured: it ends at (0.2069,
  // 0.2164) m, 6.7 mm from the target, moves 0 m after the brake is engaged for good, and lifts
  // off 18 times for 53 ms in all, after the brake stops a moving tip. Asserted: within 1 cm,
  // < 0.1 mm after, at most 80 ms lifted.
  // Power: with W10 off (step_gain 0) the tip reaches y 0.207 m but slides 0.136 m down
  // (measured), 35 cm from the target.
  const double target = 0.3 / std::numbers::sqrt2;
  const Traversal r = traverse("spring3d-wall-traversal-diagonal.yaml", 7.2);
  EXPECT_EQ(r.rows, 1201u);  // 12 s at 100 Hz: it ran to the end
  EXPECT_LT(std::hypot(r.y - target, r.z - target), 0.01);
  EXPECT_GT(r.last_slid, 6.0);
  EXPECT_LT(r.last_slid, 7.0);
  EXPECT_LT(r.moved_after, 1e-4);
  EXPECT_LE(r.time_lifted, 0.08);
  const Traversal off = traverse("spring3d-wall-traversal-diagonal.yaml", 7.2, {"controller.step_gain=0"});
  EXPECT_GT(std::hypot(off.y - target, off.z - target), 0.1);
}

TEST(Spring3dTraversal, StepKeysAreStrict) {
  // W10's keys: a bad value or a misspelt key is refused at load, the message naming the key.
  const std::string up = sim2d::test::scenario_path("spring3d-wall-traversal-up.yaml");
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"controller.step_gain=-1", "step_gain"},
           {"controller.step_offset=abc", "step_offset"},
           {"controller.max_step_tilt=2", "max_step_tilt"},
           {"controller.step_tolerance=-0.1", "step_tolerance"},
           {"controller.step_gian=1", "step_gian"}}) {
    try {
      load_scenario(up, {set});
      ADD_FAILURE() << set << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(load_scenario(up, {}));
}

TEST(Spring3dPlant, AStuckTipAtNinetyPercentOfTheConeDoesNotMoveForAMinute) {
  // Held at 90 % of mu_s F_n for 60 s, the tip drifts less than 1 um. The
  // load: the 0.3 rad contact-yaw step; mu_s set so that the held ratio is 0.9 mu_s.
  const std::vector<std::string> base{"plant=spring3d", "setpoints.contact_yaw=[[0, 0], [1, 0], [5, 0.3]]",
                                      "output.rate=100", "duration=66"};
  const std::size_t from = 600;  // t = 6 s: settled at the load
  const auto probe = run("report-step-response.yaml", base).column("force_ratio");  // at mu_s 0.8: no slip
  const double held = *std::max_element(probe.begin() + from, probe.end());
  ASSERT_GT(held, 0.2);
  auto sets = base;
  sets.push_back("friction.static=" + std::to_string(held / 0.9));
  sets.push_back("friction.kinetic=" + std::to_string(0.75 * held / 0.9));
  RunSummary r;
  const Capture c = run("report-step-response.yaml", sets, &r);
  const auto y = c.column("ee_y"), z = c.column("ee_z"), ratio = c.column("force_ratio"), mu = c.column("mu_static");
  double drift = 0, use = 0;
  for (std::size_t i = from; i < y.size(); ++i) {
    drift = std::max(drift, std::hypot(y[i] - y[from], z[i] - z[from]));
    use = std::max(use, ratio[i] / mu[i]);
  }
  wallpush::test::record_measured("hold", "held at up to %.4f of mu_s N for %.0f s: tip drift %.3g m", use,
                                  c.rows.back()[0] - 6, drift);
  EXPECT_GT(use, 0.895);
  EXPECT_LT(use, 0.905);
  EXPECT_LT(drift, 1e-6);
  for (const auto& [k, v] : r.plant_metrics)
    if (k.name == "slip_events") { EXPECT_EQ(v, 0.0); }
}

TEST(Spring3dPlant, TheTipLiftsOffFliesAndLandsAndTheRunGoesOn) {
  // The tip launched at the wall from 2 mm away with the vehicle (0.2 m/s, hover thrust): it
  // lands at t = 0.01 s (within a step), never enters the wall, is stopped there (a plastic
  // impact); the compressed arm throws the vehicle back, the tip lifts off again, and nothing
  // in the state is ever non-finite.
  const VehicleParams v;
  const Spring3dPlant plant(v, Spring3dConfig{}, Integrator::rk4, 1e-3);
  Spring3dState x = plant.initial_state(RigidState::Zero());
  x.mode = ContactMode::lifted;
  x.q[kTipX] = -0.002;
  x.q[kTipXRate] = 0.2;
  const Command hover{v.mass * kGravity, 0, 0, 0};
  double landed = -1, lifted_again = -1, deepest = -1;
  int contacts = 0;
  for (int k = 1; k <= 1000; ++k) {
    const ContactMode before = x.mode;
    x = plant.step(x, hover, {}, 1e-3);
    ASSERT_TRUE(Spring3dPlant::finite(x)) << "step " << k;
    deepest = std::max(deepest, x.q[kTipX]);
    if (before == ContactMode::lifted && x.mode != ContactMode::lifted) {
      ++contacts;
      if (landed < 0) landed = k * 1e-3;
      EXPECT_LE(x.q[kTipXRate], 0.0);
    }
    if (landed > 0 && lifted_again < 0 && x.mode == ContactMode::lifted) lifted_again = k * 1e-3;
  }
  wallpush::test::record_measured("landing",
                                  "landed at %.3f s, lifted again at %.3f s, %d landings, deepest x_e %.3g m", landed,
                                  lifted_again, contacts, deepest);
  EXPECT_NEAR(landed, 0.01, 1.5e-3);
  EXPECT_GT(lifted_again, landed);
  EXPECT_LE(deepest, 0.0);
}

TEST(Spring3dPlant, RefusesWhatItCannotIntegrate) {
  // Euler without damping has no stable sub-step for the arm's mode; no tip mass is no point mass.
  EXPECT_EQ(spring3d_substeps(1e5, 0.0, 1.4, 1e-3, Integrator::euler), 0);
  EXPECT_EQ(spring3d_substeps(1e5, 60.0, 1.4, 1e-3, Integrator::rk4), 1);
  EXPECT_EQ(spring3d_substeps(1e5, 60.0, 1.4 * 0.033 / 1.433, 1e-3, Integrator::rk4), 2);
  EXPECT_THROW(load_scenario(sim2d::test::scenario_path("report-step-response.yaml"),
                             {"plant=spring3d", "spring.damping=0"}),
               InputError);
  EXPECT_NO_THROW(load_scenario(sim2d::test::scenario_path("report-step-response.yaml"),
                                {"plant=spring3d", "spring.damping=0", "integrator=rk4"}));
}

}  // namespace
}  // namespace wallpush::spring3d
