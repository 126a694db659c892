// wallpush/multibody/multibody_plant.hpp: `plant: multibody`, the exact rigid-body dynamics of
// the vehicle on its arm (multibody_model.hpp, eqs. M1-M11), beside the report's `rigid` model.
// Same outputs, setpoints, disturbance convention, saturation, integrators and controllers as
// the rigid plant; the controllers measure the vehicle's ZYX Euler roll and pitch (M10, M11).
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "wallpush/plant_outputs.hpp"
#include "wallpush/integrator.hpp"
#include "wallpush/multibody/multibody_model.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {
struct Scenario;
}

namespace wallpush::multibody {

/// The state [Psi, Psi', Theta, Theta', rho, rho', s, s'] (MultibodyIndex), rad and rad/s.
using MultibodyState = Eigen::Matrix<double, kMultibodyStateSize, 1>;

/// What the controllers measure of a state x (MultibodyIndex order, or a longer state that
/// starts with it): contact yaw and pitch with their rates, the vehicle's ZYX Euler angles with
/// theirs (M10, M11), and the centre of mass at p = -l u from the contact point with its
/// velocity w2 x p (M2, M5) for an arm of length l (m).
template <class X>
Measurement multibody_measurement(const X& x, double l) {
  const auto li = multibody_law_inputs<double>(x, l);
  const auto k = multibody_kinematics<double>(x, l);
  Measurement y;
  y.contact_yaw = x[kPsi];
  y.contact_yaw_rate = x[kPsiRate];
  y.contact_pitch = x[kTheta];
  y.contact_pitch_rate = x[kThetaRate];
  y.roll = li.roll;
  y.roll_rate = li.roll_rate;
  y.pitch = li.pitch;
  y.pitch_rate = li.pitch_rate;
  y.yaw = fast_atan2(k.R[3], k.R[0]);  // (M10)
  y.yaw_rate = li.yaw_rate;
  y.x = k.p[0], y.y = k.p[1], y.z = li.z;
  y.vx = k.v[0], y.vy = k.v[1], y.vz = li.vz;
  return y;
}

/// The coefficients of a vehicle: mass, r, g and the section 3 principal inertias.
MultibodyCoefficients<double> multibody_coefficients(const VehicleParams& v);

/// The multibody plant (satisfies wallpush::Plant).
class MultibodyPlant {
 public:
  using State = MultibodyState;
  /// The two coordinates the rigid model has no name for: the arm's roll about its own axis and
  /// the servo angle, rad.
  static constexpr std::array<OutputSpec, 2> kExtraColumns{{{"arm_roll", "rad"}, {"servo_angle", "rad"}}};

  MultibodyPlant(const VehicleParams& vehicle, Integrator integrator);
  static constexpr std::string_view name() { return "multibody"; }

  /// The state whose measured angles and rates (Euler roll and pitch, contact yaw and pitch)
  /// are those of a rigid-plant state x0 (RigidIndex order): rho and s solved by Newton's method
  /// from (M10), their rates from (M11). Throws std::invalid_argument when no such state exists
  /// (|pitch| >= pi/2).
  State initial_state(const RigidState& x0) const;

  /// One step of h (s) under the held command and the disturbance (rad/s^2 on contact yaw,
  /// contact pitch, roll and pitch, applied to Psi, Theta, rho and s: eq. M8).
  State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
    return step(x, u, w, h, multibody_angle_sines<double>(x));
  }
  /// The sines and cosines of the current state's Theta, rho and s, filled by angles() for the
  /// next step (the loop's StepCache, simulation.hpp).
  using StepCache = MultibodyAngleSines<double>;
  /// step() with the sines of x given (the first stage's; later stages compute their own).
  /// flatten: the model's templates are inlined into it (no calls, no structs through memory).
  [[gnu::flatten]] State step(const State& x, const Command& u, const AngularDisturbance& w, double h,
                              const StepCache& at_x) const {
    bool first = true;
    const auto f = [&](const Array& xs) __attribute__((always_inline)) {
      const double wa[4] = {w.contact_yaw, w.contact_pitch, w.roll, w.pitch};
      Array d;
      const auto out = [&d](int i, double v) { d[i] = v; };
      if (first) multibody_derivative(xs, at_x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, wa, coeff_, out);
      else multibody_derivative(xs, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, wa, coeff_, out);
      first = false;
      return d;
    };
    Array a;
    for (int i = 0; i < kMultibodyStateSize; ++i) a[i] = x[i];
    return State(integrate_step(integrator_, a, f, h).data());
  }

  /// Contact yaw and pitch with their rates, the vehicle's ZYX Euler angles with theirs, the
  /// centre of mass p and p' in W.
  Measurement measure(const State& x) const;
  /// (M9): the force on the wall in W, N.
  WallForce wall_force(const State& x, const Command& u) const;
  /// Contact yaw, contact pitch and the Euler roll and pitch.
  MonitoredAngles angles(const State& x) const;
  /// What the loop monitors each step, keeping the sines it computed in `cache` for the next
  /// step ((M10)'s roll without the rates); flatten, as step(). Its pitch is 0, not the Euler
  /// pitch: the loop reads the pitch only for the rule |pitch| > pi/2 (MonitoredAngles), which
  /// cannot fire on this plant, whose Euler pitch atan2(-b1x, sqrt(b1y^2 + b1z^2)) has a
  /// non-negative second argument and so lies in [-pi/2, pi/2]; 0 gives the rule's answer and
  /// saves an atan2 and a square root a step. angles(x) and measure() give the true pitch.
  [[gnu::flatten]] MonitoredAngles angles(const State& x, StepCache& cache) const {
    cache = multibody_angle_sines<double>(x);
    const Vec3<double> b1 = vehicle_vertical_in_body(cache.sT, cache.cT, cache.sR, cache.cR, cache.sS, cache.cS);
    return {x[kPsi], x[kTheta], model_atan2(b1[1], b1[2]), 0.0};  // (M10) roll, as euler_roll_pitch
  }
  static bool finite(const State& x) { return x.allFinite(); }
  void extra_values(const State& x, std::span<double> out) const {
    out[0] = x[kRho];
    out[1] = x[kServo];
  }
  const MultibodyCoefficients<double>& coefficients() const { return coeff_; }

 private:
  using Array = std::array<double, kMultibodyStateSize>;
  MultibodyCoefficients<double> coeff_;
  Integrator integrator_;
};

/// Runs a scenario on the multibody plant (its controller unless one is given).
RunSummary run_multibody(const Scenario& s, SampleSink* sink, Controller* controller = nullptr);

/// Lock-step runs of a scenario on the multibody plant, one per seed (its PlantModule::lockstep).
std::vector<RunSummary> multibody_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds);

/// Registry entry: `plant: multibody`, no keys of its own. A program registers it with
/// register_plant(multibody::multibody_plant_module()).
PlantModule multibody_plant_module();

}  // namespace wallpush::multibody
