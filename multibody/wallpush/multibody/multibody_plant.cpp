// wallpush/multibody/multibody_plant.cpp: measurement, wall force, initial state and the
// registry entry of the multibody plant (the equations: multibody_model.hpp).
#include "wallpush/multibody/multibody_plant.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wallpush/lockstep.hpp"
#include "wallpush/multibody/multibody_linear.hpp"
#include "wallpush/multibody/multibody_lockstep.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::multibody {

MultibodyCoefficients<double> multibody_coefficients(const VehicleParams& v) {
  const Inertias I = inertias(v);
  return {v.mass, v.contact_distance, kGravity, I.roll, I.pitch, I.yaw};
}

MultibodyPlant::MultibodyPlant(const VehicleParams& vehicle, Integrator integrator)
    : coeff_(multibody_coefficients(vehicle)), integrator_(integrator) {}

Measurement MultibodyPlant::measure(const State& x) const { return multibody_measurement(x, coeff_.contact_distance); }

WallForce MultibodyPlant::wall_force(const State& x, const Command& u) const {
  const auto k = multibody_kinematics<double>(x, coeff_.contact_distance);
  const auto a = multibody_accelerations<double>(x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, coeff_, k);
  const auto f = multibody_wall_force(u.thrust, coeff_, k, a);
  return {f[0], f[1], f[2]};
}

MonitoredAngles MultibodyPlant::angles(const State& x) const {
  double roll, pitch;
  euler_roll_pitch<double>(x, roll, pitch);
  return {x[kPsi], x[kTheta], roll, pitch};
}

MultibodyPlant::State MultibodyPlant::initial_state(const RigidState& x0) const {
  if (!(std::abs(x0[kPitch]) < std::numbers::pi / 2)) throw std::invalid_argument("multibody: |initial pitch| must be below pi/2");
  State x = State::Zero();
  x[kPsi] = x0[kContactYaw];
  x[kTheta] = x0[kContactPitch];
  x[kRho] = x0[kRoll];
  x[kServo] = x0[kPitch] - x0[kContactPitch];  // exact when roll and contact yaw are zero
  // Newton on (rho, s) so that (M10) gives the rigid state's roll and pitch.
  const auto residual = [&](const State& s) {
    double roll, pitch;
    euler_roll_pitch(s, roll, pitch);
    return Eigen::Vector2d(roll - x0[kRoll], pitch - x0[kPitch]);
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = residual(x);
    if (r.norm() < 1e-15) break;
    Eigen::Matrix2d J;
    for (int c = 0; c < 2; ++c) {
      State d = x;
      const int i = c == 0 ? kRho : kServo;
      d[i] += 1e-7;
      J.col(c) = (residual(d) - r) / 1e-7;
    }
    const Eigen::Vector2d step = J.fullPivLu().solve(r);
    x[kRho] -= step[0];
    x[kServo] -= step[1];
  }
  if (!(residual(x).norm() < 1e-9)) throw std::invalid_argument("multibody: no arm roll and servo angle give the initial roll and pitch");
  // Rates: (M11) is linear in (rho', s') for given Psi', Theta'.
  x[kPsiRate] = x0[kContactYawRate];
  x[kThetaRate] = x0[kContactPitchRate];
  const auto rates = [&](double rho_rate, double s_rate) {
    State s = x;
    s[kRhoRate] = rho_rate;
    s[kServoRate] = s_rate;
    const auto k = multibody_kinematics<double>(s, coeff_.contact_distance);
    const auto e = euler_zyx(k.R, k.w);
    return Eigen::Vector2d(e.roll_rate, e.pitch_rate);
  };
  const Eigen::Vector2d r0 = rates(0, 0);
  Eigen::Matrix2d J;
  J.col(0) = rates(1, 0) - r0;
  J.col(1) = rates(0, 1) - r0;
  const Eigen::Vector2d v = J.fullPivLu().solve(Eigen::Vector2d(x0[kRollRate], x0[kPitchRate]) - r0);
  x[kRhoRate] = v[0];
  x[kServoRate] = v[1];
  return x;
}

RunSummary run_multibody(const Scenario& s, SampleSink* sink, Controller* controller) {
  const MultibodyPlant plant(s.vehicle, s.integrator);
  const MultibodyState x0 = plant.initial_state(s.initial);
  return run_scenario(s, plant, x0, sink, controller);
}

std::vector<RunSummary> multibody_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds) {
  const MultibodyPlant plant(s.vehicle, s.integrator);
  std::vector<double> tables;
  kernel::BatchParams P = batch_params(s, tables);
  const MultibodyState x0 = plant.initial_state(s.initial);
  for (int k = 0; k < kMultibodyStateSize; ++k) P.initial[k] = x0[k];
  const MultibodyCoefficients<double> c = plant.coefficients();
  return run_batches(s, P, plant_label<MultibodyPlant>(), seeds,
                     [&](const std::uint64_t* lane_seeds, kernel::LaneResult* out) { multibody_batch(P, c, lane_seeds, out); });
}

PlantModule multibody_plant_module() {
  PlantModule m;
  m.name = "multibody";
  m.description = "the exact rigid-body dynamics of the vehicle on its arm (the report's model is `rigid`)";
  m.run = run_multibody;
  m.columns = MultibodyPlant::kExtraColumns;
  m.contact_yaw_linearisation = exact_contact_yaw_model;  // `lqr.model: multibody`
  m.lockstep = multibody_lockstep;
  return m;
}

}  // namespace wallpush::multibody
