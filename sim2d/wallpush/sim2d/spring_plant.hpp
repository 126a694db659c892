// wallpush/sim2d/spring_plant.hpp: the spring centre-of-mass/end-effector plant of report
// section 10.2, completed, on Box2D 2.4.1 (see sim2d/README.md for the solver choices).
//
// Axes: the wall frame W of types.hpp in the horizontal plane: Box2D x = W x = wall normal
// INTO the wall (the wall is the half plane x > 0), Box2D y = W y = lateral. Psi is measured
// from +x towards +y. The origin is the end-effector's rest point on the wall.
//
// Bodies: the vehicle (mass m, yaw inertia I_psi about its centre of mass, no fixture) and the
// end-effector (mass m_ee, a circle of radius R, fixed rotation so it slides instead of rolling).
// The vehicle carries the vehicle's whole mass m (the rigid model's I_Psi = I_psi + m r^2 is
// then reproduced exactly when the contact sticks); the end-effector adds m_ee at the tip.
//
//   eq. 29 (horizontal part), at the centre of mass, psi = body yaw:
//     F_UAV = Rz(psi) [S_theta C_phi T, -S_phi T]^T
//   eq. 3, third row, a torque on the vehicle's yaw:
//     tau_z = -S_theta tau_phi + C_theta S_phi tau_theta + C_theta C_phi tau_psi
//   eqs. 30-31:  m a_com = F_UAV - F_spring + F_gust,   m_ee a_ee = F_wall + F_spring
//   eqs. 32-35:  d = p_ee - p_com,  l = |d|,  f_spring = k (l - r) + c l',  F_spring = f_spring d/l
//     (Box2D wheel joint: the arm is a line fixed in the vehicle frame, rigid in yaw relative to
//      the vehicle; its axial soft spring is k, c with rest length r. With bending_stiffness
//      k_b > 0 the line is replaced by a distance spring and a torsional spring k_b on the arm
//      angle beta = atan2(d) - psi: torque +k_b beta on the vehicle, force k_b beta / l on the
//      end-effector perpendicular to d.)
//   eq. 36:      Psi = atan2(d_y, d_x)        (the report's arctan(d[1]/d[2]) in these axes)
//   eqs. 37-38:  F_wall = [-N, F_f]: N >= 0 from the contact; the friction on the end-effector
//                F_f opposes its sliding velocity v_y:  F_f = -mu_k N sign(v_y) while sliding,
//                |F_f| <= mu_s N while stuck. (The report's m = -1 for Psi >= 0: a compressed
//                arm at Psi > 0 pushes the end-effector to +y, friction acts towards -y.)
//                The force ON the wall (WallForce, timeseries force_normal/_lateral) is -F_wall.
//   Stick/slip: stuck -> sliding when the friction impulse is saturated at mu_s N h and
//                |v_y| >= stick_velocity; sliding -> stuck when |v_y| < stick_velocity. The flag
//                set after step i selects mu_s or mu_k for step i+1 (PreSolve SetFriction).
//   Gust (the contact-yaw disturbance w_Psi, as in the rigid plant an external load on the
//                vehicle that the wall does not feel directly): the force and torque that turn
//                the vehicle about the contact point at w_Psi with no reaction there,
//                F_gust = -m r w_Psi e_y' at the centre of mass, tau_gust = I_psi w_Psi,
//                e_y' = (-S_Psi, C_Psi); (m r^2 + I_psi) w_Psi = I_Psi w_Psi as in eq. 8.
//   Roll, pitch and contact pitch evolve as in the rigid plant (rigid_model.hpp eqs. 15, 18 and
//   the pitch equation), with the same integrator; the wall's vertical force is the rigid one.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "wallpush/plant_outputs.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/sliding/slip_tally.hpp"
#include "wallpush/types.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush::sim2d {

struct Box2dWorld;  // the Box2D world of a run (spring_plant.cpp)

/// Largest axial arm stiffness (N/m) the spring plant integrates at step h (s) with a vehicle
/// of mass m (kg): the smaller of
///   4 m / h^2     the arm's mode against the wall (omega^2 = k / m) resolved by the step,
///                 omega h <= 2 (5.6e6 N/m for 1.4 kg at 1 ms); beyond it Box2D's implicit soft
///                 spring no longer integrates the mode (numerical damping omega h / 2 > 1)
///   1 N / 2^-23 m one float step of Box2D's positions near 1 m (1.19e-7 m) must stay below the
///                 deflection of 1 N (8.4e6 N/m); beyond it l - r and the force are float noise.
/// Measured (1.4 kg, 33 g, 1 ms, 7 N): the normal force within 1e-5 relative up to 2e6 N/m,
/// 0.5 % off at 1e7, 2 % at 1e8. See sim2d/README.md.
inline double spring2d_max_stiffness(double vehicle_mass, double h) {
  const double resolved = 4.0 * vehicle_mass / (h * h), float_resolution = 1.0 / 0x1p-23;
  return resolved < float_resolution ? resolved : float_resolution;
}

/// The spring plant's options (`plant: spring2d`: the scenario keys spring, friction, box2d,
/// wall_slide, read by spring_plant_module's parser); plain data with defaults, SI units.
struct Spring2dConfig {
  double stiffness = 1.0e5;       ///< axial arm stiffness k, N/m (eq. 34): 0.15 mm at 15 N
  double damping = 60.0;          ///< axial damping, N s/m
  double bending_stiffness = 0;   ///< optional yaw stiffness of the arm about the wrist, N m/rad (0 = rigid in yaw)
  Schedule friction_static{kDefaultStaticFriction}, friction_kinetic{kDefaultKineticFriction};  ///< mu_s(t), mu_k(t) <= mu_s(t)
  double stick_velocity = 1e-3;   ///< sliding speed below which the contact sticks again, m/s
  int velocity_iterations = 30;   ///< Box2D solver iterations (see sim2d/README)
  int position_iterations = 10;
};


/// Radius of the end-effector's circle, m (its size does not enter the model: it is rigid in
/// rotation and its centre is the contact point's position).
inline constexpr double kEndEffectorRadius = 0.01;

/// One state of the spring plant: plain doubles (copied out of Box2D after every step) plus a
/// handle to the Box2D world that produced it, which the next step continues.
struct SpringState {
  /// [Psi, Psi', Theta, Theta', phi, phi', theta, theta']: Psi and Psi' from the geometry
  /// (eq. 36), the rest integrated as in the rigid plant. rad, rad/s.
  RigidState rigid = RigidState::Zero();
  double t = 0;                                ///< s
  std::int64_t steps = 0;                      ///< steps taken since the initial state
  double com_x = 0, com_y = 0, yaw = 0;        ///< vehicle centre of mass (m) and body yaw psi (rad)
  double com_vx = 0, com_vy = 0, yaw_rate = 0; ///< m/s, rad/s
  double ee_x = 0, ee_y = 0;                   ///< end-effector (contact point), m
  double ee_vx = 0, ee_vy = 0;                 ///< m/s; ee_vy is the slip velocity along the wall
  bool stick = true;                           ///< contact state that selects mu for the next step
  bool touching = true;                        ///< Box2D reported the contact in the last step
  /// Force on the wall from the last step's contact impulses / h, N (W frame).
  double force_normal = 0, force_lateral = 0;
  /// The world that produced this state and the revision at which it did. A step continues the
  /// world when this state is its latest; any other state gets a fresh world built from its
  /// values (cold warm start), so stepping a state is deterministic and never disturbs another.
  std::shared_ptr<Box2dWorld> world;
  std::uint64_t revision = 0;
};

/// The spring plant (satisfies wallpush::Plant).
class SpringPlant {
 public:
  using State = SpringState;
  /// The extra time-series columns: the end-effector's position (x along the wall normal, y along
  /// the wall), its sliding velocity along the wall, the stick flag, the arm's extension, the
  /// force ratio |F_lateral / F_normal| and the friction coefficients in force.
  static constexpr std::array<OutputSpec, 8> kExtraColumns{{{"ee_x", "m"},
                                                            {"ee_y", "m", OutputRole::tip_lateral},
                                                            {"ee_slip_velocity", "m/s", OutputRole::tip_slip_velocity},
                                                            {"stick", "1", OutputRole::stick},
                                                            {"spring_extension", "m"},
                                                            {"force_ratio", "1"},
                                                            {"mu_static", "1"},
                                                            {"mu_kinetic", "1"}}};

  /// The scenario parser checks the stiffness against spring2d_max_stiffness for its step.
  SpringPlant(const VehicleParams& vehicle, const Spring2dConfig& config, Integrator integrator);

  static constexpr std::string_view name() { return "spring2d"; }

  /// The state at rest in contact: end-effector at the origin, the vehicle at the arm's rest
  /// length r along contact yaw x0[Psi], turning about the contact point at x0[Psi'].
  State initial_state(const RigidState& x0) const;

  State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const;
  Measurement measure(const State& x) const;
  /// Box2D's contact force (the state's); before the first step the quasi-static balance
  /// (the horizontal thrust), the vertical component from the rigid model.
  WallForce wall_force(const State& x, const Command& u) const;
  MonitoredAngles angles(const State& x) const {
    return {x.rigid[kContactYaw], x.rigid[kContactPitch], x.rigid[kRoll], x.rigid[kPitch]};
  }
  /// True when every number of the state (angles, positions, velocities, contact forces) is.
  static bool finite(const State& x);
  /// The first non-finite quantity of the state by its time-series name (e.g. "ee_slip_velocity",
  /// "force_normal"), "" when all are finite.
  static std::string first_non_finite(const State& x);
  void extra_values(const State& x, std::span<double> out) const;

  /// Arm length l - r, m (negative when compressed).
  double spring_extension(const State& x) const;

  const Spring2dConfig& config() const { return cfg_; }
  const VehicleParams& vehicle() const { return vehicle_; }

  /// Slip statistics for summary.json.
  struct Metrics {
    /// summary.json's slip metrics (slip_tally.hpp), in write()'s order.
    static constexpr std::array<OutputSpec, 3> kOutputs = sliding::kSlipOutputs;
    void observe(const SpringPlant& p, const State& x, double t, double h);
    void write(std::vector<PlantMetric>& out) const;
    sliding::SlipTally slip;
  };

 private:
  friend struct Box2dWorld;
  std::shared_ptr<Box2dWorld> build_world(const State& x) const;
  /// x's world when x is its latest state (claimed for the step), else one built from x;
  /// revision: the step count the world holds after the step.
  std::shared_ptr<Box2dWorld> world_for(const State& x, std::uint64_t& revision) const;
  /// Thrust, torques, the gust of the contact-yaw disturbance and the arm's bending on W's bodies.
  void apply_forces(Box2dWorld& W, const State& x, const Command& u, const AngularDisturbance& w) const;

  VehicleParams vehicle_;
  Spring2dConfig cfg_;
  RigidPlant rigid_;
  double vehicle_mass_, ee_mass_, yaw_inertia_, r_;
};

/// Runs a scenario on the spring plant (the scenario's initial angles, its controller unless
/// one is given).
RunSummary run_spring2d(const Scenario& s, SampleSink* sink, Controller* controller = nullptr);

/// The spring plant's options in a parsed scenario (its defaults when the scenario was built in
/// code); throws std::logic_error for a scenario of another plant's options.
Spring2dConfig spring_config(const Scenario& s);

/// Registry entry (registry.hpp): `plant: spring2d`, keys spring, friction, box2d, wall_slide.
/// A program registers it with register_plant(sim2d::spring_plant_module()).
PlantModule spring_plant_module();

}  // namespace wallpush::sim2d
