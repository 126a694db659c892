// wallpush/spring3d/spring3d_plant.hpp: `plant: spring3d`, the tip on the wall plane in 3-D:
// the exact multibody vehicle on a stiff axial spring-damper arm, a point-mass tip
// that sticks, slides at mu_k in any direction of the wall plane, lifts off and comes back.
// The equations (S1)-(S8) are in spring3d_model.hpp; the choices and their measured errors in
// spring3d/README.md.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wallpush/plant_outputs.hpp"
#include "wallpush/integrator.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/schedule.hpp"
#include "wallpush/sliding/slip_tally.hpp"
#include "wallpush/spring3d/spring3d_model.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {
struct Scenario;
}

namespace wallpush::spring3d {

/// The plant's options (`plant: spring3d`: the scenario keys spring, friction and wall_slide, as
/// sim2d's, and spring3d's own planar);
/// plain data with defaults, SI units.
struct Spring3dConfig {
  double stiffness = 1.0e5;  ///< axial arm stiffness k, N/m (eq. 34): 0.15 mm at 15 N
  double damping = 60.0;     ///< axial damping c, N s/m
  Schedule friction_static{kDefaultStaticFriction}, friction_kinetic{kDefaultKineticFriction};  ///< mu_s(t), mu_k(t) <= mu_s(t)
  double stick_velocity = 1e-3;  ///< in-plane tip speed below which a sliding tip sticks again, m/s
  /// `planar: {enabled}` (default false): sim2d's plane, (S9)-(S11) of spring3d_model.hpp:
  /// contact pitch and the tip's height held, the wall's friction lateral only (the tip on a
  /// rail that carries its vertical load), the contact-pitch disturbance dropped.
  bool planar = false;
};

/// Sub-steps per plant step that resolve the arm's axial mode with the integrator: the mode's
/// rate |lambda| = omega (zeta < 1) or omega (zeta + sqrt(zeta^2 - 1)), omega^2 = k / m_eff,
/// zeta = c / (2 sqrt(k m_eff)), kept at |lambda| h_sub <= 1 for RK4 and at
/// omega h_sub <= zeta (half of Euler's stability limit 2 zeta) for Euler. m_eff is the vehicle's
/// mass m while the tip sticks and the reduced mass m m_e / (m + m_e) while it moves.
/// Returns 0 when no count up to kMaxSubsteps does (Euler without damping).
int spring3d_substeps(double stiffness, double damping, double effective_mass, double h, Integrator integrator);
/// The most sub-steps a plant step may take (the parser refuses what needs more).
inline constexpr int kMaxSubsteps = 1000;

/// One state of the spring3d plant.
struct Spring3dState {
  using Vector = Eigen::Matrix<double, kSpring3dStateSize, 1>;
  Vector q = Vector::Zero();            ///< Spring3dIndex order: rad, rad/s, m, m/s
  double t = 0;                         ///< s (the friction schedules' time)
  ContactMode mode = ContactMode::stuck;
  double dir_y = 1, dir_z = 0;          ///< sliding direction in the wall plane (unit), while sliding
  /// The wall's force on the tip at the end of the last step (under its command), W, N; the
  /// force on the wall is its negative.
  double contact_x = 0, contact_y = 0, contact_z = 0;
};

/// The spring3d plant (satisfies wallpush::Plant).
class Spring3dPlant {
 public:
  using State = Spring3dState;
  /// The extra time-series columns: the tip's position (x along the wall normal, y lateral, z up),
  /// its sliding speed and velocity in the wall plane, the stick and contact flags, the arm's
  /// extension, the force ratio |F_t| / F_n, the friction coefficients in force, the arm's roll
  /// and the servo angle.
  static constexpr std::array<OutputSpec, 14> kExtraColumns{{{"ee_x", "m"},
                                                             {"ee_y", "m", OutputRole::tip_lateral},
                                                             {"ee_z", "m"},
                                                             {"ee_slip_velocity", "m/s", OutputRole::tip_slip_velocity},
                                                             {"ee_slip_velocity_y", "m/s", OutputRole::tip_slip_velocity},
                                                             {"ee_slip_velocity_z", "m/s", OutputRole::tip_slip_velocity},
                                                             {"stick", "1", OutputRole::stick},
                                                             {"contact", "1"},
                                                             {"spring_extension", "m"},
                                                             {"force_ratio", "1"},
                                                             {"mu_static", "1"},
                                                             {"mu_kinetic", "1"},
                                                             {"arm_roll", "rad"},
                                                             {"servo_angle", "rad"}}};

  /// Throws std::invalid_argument when the step cannot be resolved (spring3d_substeps is 0).
  Spring3dPlant(const VehicleParams& vehicle, const Spring3dConfig& config, Integrator integrator, double h);
  static constexpr std::string_view name() { return "spring3d"; }

  /// The state whose vehicle is the multibody plant's initial state of x0 (multibody_plant.hpp),
  /// the tip stuck at the origin, the arm compressed by push / k along itself (push, N: the
  /// normal force it starts with, e.g. the force setpoint at t = 0; 0: at its rest length r).
  State initial_state(const RigidState& x0, double push = 0) const;

  /// One step of h (s): sub-steps in the current contact mode, the mode's events between them.
  State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const;
  /// The multibody plant's measurement with the centre of mass at p_e - l u (S1).
  Measurement measure(const State& x) const;
  /// (S8) at x under u, in x's contact mode.
  WallForce wall_force(const State& x, const Command& u) const;
  MonitoredAngles angles(const State& x) const;
  static bool finite(const State& x) { return x.q.allFinite() && std::isfinite(x.contact_x); }
  void extra_values(const State& x, std::span<double> out) const;

  /// (S2)-(S8) at x in `mode` under u (sliding along x's direction with mu_k at x.t).
  Spring3dAccelerations<double> accelerations(const State& x, ContactMode mode, const Command& u) const;

  const Spring3dConfig& config() const { return cfg_; }
  const Spring3dCoefficients<double>& coefficients() const { return coeff_; }
  /// Sub-steps a step takes in each mode (spring3d_substeps).
  int substeps(ContactMode mode) const { return mode == ContactMode::stuck ? n_stuck_ : n_free_; }

  /// Slip and lift-off statistics for summary.json.
  struct Metrics {
    /// summary.json's slip and lift-off metrics, in write()'s order.
    static constexpr std::array<OutputSpec, 7> kOutputs{
        {sliding::kSlipOutputs[0], sliding::kSlipOutputs[1], sliding::kSlipOutputs[2],
         {"lift_off_events", "1"},
         {"time_lifted", "s"},
         {"first_slip_at", "s"},
         {"first_slip_direction", "rad", OutputRole::first_slip_direction}}};
    void observe(const Spring3dPlant& p, const State& x, double t, double h);
    void write(std::vector<PlantMetric>& out) const;
    sliding::SlipTally slip;
    double lift_off_events = 0, time_lifted = 0;
    double first_slip_at = std::numeric_limits<double>::quiet_NaN();         ///< s; null in JSON when it never slips
    double first_slip_direction = std::numeric_limits<double>::quiet_NaN();  ///< rad, 0 = +y, pi/2 = up
    bool lifted = false;
  };

 private:
  /// The mode's events at the end of a sub-step (at y.t), under u. Returns (S2)-(S8) at the
  /// resulting state in its resulting mode and direction, contact force included: the next
  /// sub-step's first stage.
  Spring3dAccelerations<double> transition(State& y, const Command& u) const;
  /// The sliding direction at break-away (the tip at rest): the unit d in the wall plane along
  /// which (S7)'s sliding acceleration points, so that the friction -mu_k N d opposes the
  /// motion it starts (the tip's apparent mass is anisotropic: far lighter across the arm in
  /// the vertical plane, the servo hinge being free). Newton's method on the angle from
  /// `start` (rad), the direction opposite the friction the stuck tip needed.
  void set_consistent_direction(State& y, const Command& u, double start) const;
  /// The tip's velocity set to v (W, m/s) by an impulse at the tip, the vehicle's velocities
  /// changed with it by the linear map of (S5) (a.h0, a.h1, a.J0, a.J1, a.R, a.u_b at y).
  void set_tip_velocity(State& y, const Spring3dAccelerations<double>& a, const Vec3<double>& v) const;

  VehicleParams vehicle_;
  Spring3dConfig cfg_;
  Spring3dCoefficients<double> coeff_;
  Integrator integrator_;
  int n_stuck_, n_free_;
};

/// Runs a scenario on the spring3d plant (its controller unless one is given).
RunSummary run_spring3d(const Scenario& s, SampleSink* sink, Controller* controller = nullptr);

/// The plant's options in a parsed scenario (its defaults when the scenario was built in code).
Spring3dConfig spring3d_config(const Scenario& s);

/// Registry entry: `plant: spring3d`, keys spring, friction, wall_slide and planar. A program registers it with
/// register_plant(spring3d::spring3d_plant_module()).
PlantModule spring3d_plant_module();

}  // namespace wallpush::spring3d
