// wallpush/rigid_plant.hpp: the rigid fixed-contact-point plant (report section 4) as a pure
// step, integrated by explicit Euler (the report's) or classical RK4 at a fixed step.
//
// State vector (index enum below), the order of timeseries.csv:
//   [Psi, Psi', Theta, Theta', phi, phi', theta, theta']   rad, rad/s
// The derivative is rigid_accelerations() of rigid_model.hpp plus the disturbance:
//   x' = [Psi', Psi''+w_Psi, Theta', Theta''+w_Theta, phi', phi''+w_phi, theta', theta''+w_theta]
// integrated by integrate_step (integrator.hpp: Euler or RK4, input and disturbance held over
// the step): the same templates as the lock-step kernel's, so both give the same bits.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string_view>

#include "wallpush/integrator.hpp"
#include "wallpush/plant_outputs.hpp"
#include "wallpush/rigid_model.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// The rigid plant's state: [Psi, Psi', Theta, Theta', phi, phi', theta, theta'], rad and rad/s.
using RigidState = Eigen::Matrix<double, kRigidStateSize, 1>;

/// The report's rigid model as a plant: step(x, u, w, h) -> x+, with no hidden state.
class RigidPlant {
 public:
  using State = RigidState;
  /// Names of the plant-specific time-series columns (none for the rigid plant).
  static constexpr std::array<OutputSpec, 0> kExtraColumns{};

  RigidPlant(const VehicleParams& vehicle, Integrator integrator);

  /// Plant name in scenarios and outputs.
  static constexpr std::string_view name() { return "rigid"; }

  /// Time derivative of the state under input u and disturbance w.
  State derivative(const State& x, const Command& u, const AngularDisturbance& w) const {
    return State(derivative_of(to_array(x), u, w).data());
  }

  /// One step of length h (s) with u and w held constant. Euler (the report's) is applied on the
  /// state itself, entry by entry (integrator.hpp's euler_entry), and inlined into the loop so
  /// that the state stays in registers (no copy through memory, whose narrow stores and wide
  /// loads stall store forwarding); RK4 goes through integrate_step.
  [[gnu::always_inline]] State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
    if (integrator_ != Integrator::euler) return step_rk4(x, u, w, h);
    const double wa[4] = {w.contact_yaw, w.contact_pitch, w.roll, w.pitch};
    State out;
    rigid_derivative(x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, wa, coeff_,
                     [&](int i, double v) { out[i] = euler_entry(x[i], h, v); });
    return out;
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
  using Array = std::array<double, kRigidStateSize>;
  /// One RK4 step (integrate_step), out of the loop's line.
  [[gnu::noinline]] State step_rk4(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
    const auto f = [&](const Array& xs) __attribute__((always_inline)) { return derivative_of(xs, u, w); };
    return State(integrate_step(Integrator::rk4, to_array(x), f, h).data());
  }
  static Array to_array(const State& x) {
    Array a;
    for (int i = 0; i < kRigidStateSize; ++i) a[i] = x[i];
    return a;
  }
  [[gnu::always_inline]] Array derivative_of(const Array& x, const Command& u, const AngularDisturbance& w) const {
    const double wa[4] = {w.contact_yaw, w.contact_pitch, w.roll, w.pitch};
    Array d;
    rigid_derivative(x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, wa, coeff_,
                     [&d](int i, double v) { d[i] = v; });
    return d;
  }
  RigidCoefficients<double> coeff_;
  Integrator integrator_;
};

}  // namespace wallpush
