// wallpush/rigid_plant.hpp: the rigid fixed-contact-point plant (report section 4) as a pure
// step, integrated by explicit Euler (the report's) or classical RK4 at a fixed step.
//
// State vector (index enum below), the order of timeseries.csv:
//   [Psi, Psi', Theta, Theta', phi, phi', theta, theta']   rad, rad/s
// The derivative is rigid_accelerations() of rigid_model.hpp plus the disturbance:
//   x' = [Psi', Psi''+w_Psi, Theta', Theta''+w_Theta, phi', phi''+w_phi, theta', theta''+w_theta]
// Euler:  x+ = x + h f(x)
// RK4:    x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4), input and disturbance held over the step.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string_view>

#include "wallpush/rigid_model.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// Fixed-step integration method.
enum class Integrator { euler, rk4 };

/// Name as used in scenarios ("euler", "rk4").
std::string_view integrator_name(Integrator i);

/// Index of each entry of the rigid state vector.
enum RigidIndex : int {
  kContactYaw = 0,
  kContactYawRate,
  kContactPitch,
  kContactPitchRate,
  kRoll,
  kRollRate,
  kPitch,
  kPitchRate,
  kRigidStateSize
};

/// The rigid plant's state: [Psi, Psi', Theta, Theta', phi, phi', theta, theta'], rad and rad/s.
using RigidState = Eigen::Matrix<double, kRigidStateSize, 1>;

/// The report's rigid model as a plant: step(x, u, w, h) -> x+, with no hidden state.
class RigidPlant {
 public:
  using State = RigidState;
  /// Names of the plant-specific time-series columns (none for the rigid plant).
  static constexpr std::array<const char*, 0> kExtraColumns{};

  RigidPlant(const VehicleParams& vehicle, Integrator integrator);

  /// Plant name in scenarios and outputs.
  static constexpr std::string_view name() { return "rigid"; }

  /// Time derivative of the state under input u and disturbance w.
  State derivative(const State& x, const Command& u, const AngularDisturbance& w) const {
    const auto a = rigid_accelerations(x[kRoll], x[kPitch], x[kContactPitch], u.thrust, u.torque_roll,
                                       u.torque_pitch, u.torque_yaw, coeff_);
    State d;
    d << x[kContactYawRate], a.contact_yaw + w.contact_yaw, x[kContactPitchRate],
        a.contact_pitch + w.contact_pitch, x[kRollRate], a.roll + w.roll, x[kPitchRate], a.pitch + w.pitch;
    return d;
  }

  /// One step of length h (s) with u and w held constant.
  State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
    if (integrator_ == Integrator::euler) return x + h * derivative(x, u, w);
    const State k1 = derivative(x, u, w);
    const State k2 = derivative(x + 0.5 * h * k1, u, w);
    const State k3 = derivative(x + 0.5 * h * k2, u, w);
    const State k4 = derivative(x + h * k3, u, w);
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  /// What a controller measures: the angles and rates, body yaw = contact yaw (the arm is fixed
  /// to the frame), and the centre of mass position p = -r u(Psi, Theta) in W.
  Measurement measure(const State& x) const;

  /// Force on the wall in W (N) at state x under input u (rigid_wall_force).
  WallForce wall_force(const State& x, const Command& u) const;

  /// The angles the loop watches, straight from the state vector.
  MonitoredAngles angles(const State& x) const { return {x[kContactYaw], x[kContactPitch], x[kRoll], x[kPitch]}; }

  /// True when every entry is finite.
  static bool finite(const State& x) { return x.allFinite(); }

  /// Plant-specific time-series values (none).
  void extra_values(const State&, std::span<double>) const {}

  /// The model's coefficients (mass, r, g, inertias).
  const RigidCoefficients<double>& coefficients() const { return coeff_; }
  Integrator integrator() const { return integrator_; }

 private:
  RigidCoefficients<double> coeff_;
  Integrator integrator_;
};

}  // namespace wallpush
