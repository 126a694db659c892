// wallpush/sim2d/spring_plant.cpp: the spring plant's Box2D world and its step (formulas in
// the header). Doubles everywhere; floats only in the b2 calls of this file.
#include "wallpush/sim2d/spring_plant.hpp"

#include "wallpush/sliding/slip_plant.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "wallpush/run.hpp"

namespace wallpush::sim2d {

namespace {

/// Relative margin under mu N at which the friction impulse counts as saturated. Box2D clamps
/// |lambda_t| <= mu lambda_n with lambda_n of the previous Gauss-Seidel pass (float): a few
/// 1e-7 from float rounding plus the last pass's normal correction; 1e-3 is far above both
/// and far below the 3 % that separate mu_s and mu_k in the tests.
constexpr double kSaturationMargin = 1e-3;

/// Half sizes of the wall box, m: thick and long enough never to be left while sliding.
constexpr float kWallHalfThickness = 0.5f, kWallHalfLength = 50.0f;

/// The contact rests b2_linearSlop inside the skin: the circle's centre sits at
/// R + b2_polygonRadius - b2_linearSlop from the wall box's core face. The core face is placed
/// so that this rest position is x = 0 (W's origin), a position offset, not a force.
double wall_core_face() { return kEndEffectorRadius + b2_polygonRadius - b2_linearSlop; }

b2Vec2 vec(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

/// eq. 29, horizontal part: Rz(psi) [S_theta C_phi T, -S_phi T] in W, N.
std::pair<double, double> horizontal_thrust(const SpringState& x, double thrust) {
  const double phi = x.rigid[kRoll], theta = x.rigid[kPitch];
  const double fx_b = std::sin(theta) * std::cos(phi) * thrust, fy_b = -std::sin(phi) * thrust;
  const double c = std::cos(x.yaw), s = std::sin(x.yaw);
  return {c * fx_b - s * fy_b, s * fx_b + c * fy_b};
}

/// Sets mu from the stick/slip state before each solve and sums the contact impulses of a
/// step (PostSolve runs again in the TOI pass; continuous physics is off, the sum is kept
/// anyway).
class FrictionListener : public b2ContactListener {
 public:
  float friction = 0.8f;
  const b2Body* ee = nullptr;
  double fx = 0, fy = 0, normal_impulse = 0, tangent_impulse = 0;  ///< on the end-effector, N s
  bool touching = false;

  void clear() {
    fx = fy = normal_impulse = tangent_impulse = 0;
    touching = false;
  }
  void PreSolve(b2Contact* c, const b2Manifold*) override { c->SetFriction(friction); }
  void PostSolve(b2Contact* c, const b2ContactImpulse* imp) override {
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    const double sign = c->GetFixtureB()->GetBody() == ee ? 1.0 : -1.0;  // impulse acts on B
    const double nx = wm.normal.x, ny = wm.normal.y, tx = ny, ty = -nx;  // b2Cross(n, 1)
    double ln = 0, lt = 0;
    for (int i = 0; i < imp->count; ++i) {
      ln += imp->normalImpulses[i];
      lt += imp->tangentImpulses[i];
    }
    fx += sign * (ln * nx + lt * tx);
    fy += sign * (ln * ny + lt * ty);
    normal_impulse += ln;
    tangent_impulse += lt;
    touching = touching || imp->count > 0;
  }
};

}  // namespace

/// The plant's Box2D world: the static wall, the vehicle (no fixture: it never touches the
/// wall), the tip and the arm joining them; revision: the step count of the state it holds.
struct Box2dWorld {
  b2World world{b2Vec2(0.0f, 0.0f)};  // horizontal plane: no gravity
  b2Body* wall = nullptr;
  b2Body* vehicle = nullptr;
  b2Body* ee = nullptr;
  bool bending = false;
  FrictionListener listener;
  std::atomic<std::uint64_t> revision{0};

  /// The world of plant p at state x (bodies created in the order wall, vehicle, tip, arm).
  Box2dWorld(const SpringPlant& p, const SpringState& x) {
    world.SetAllowSleeping(false);      // sleeping zeroes velocities and drops forces
    world.SetContinuousPhysics(false);  // no TOI pass: speeds are far below a radius per step
    world.SetWarmStarting(true);        // stick holds by warm-started friction impulses
    world.SetSubStepping(false);
    world.SetContactListener(&listener);
    add_wall();
    add_vehicle(p, x);
    add_tip(p, x);
    add_arm(p);
    listener.ee = ee;
  }

 private:
  /// The static wall: the half plane x > 0.
  void add_wall() {
    b2BodyDef wd;
    wall = world.CreateBody(&wd);
    b2PolygonShape box;
    box.SetAsBox(kWallHalfThickness, kWallHalfLength, vec(wall_core_face() + kWallHalfThickness, 0.0), 0.0f);
    b2FixtureDef wf;
    wf.shape = &box;
    wf.friction = 1.0f;  // overwritten per contact in PreSolve
    wf.restitution = 0.0f;
    wall->CreateFixture(&wf);
  }

  /// The vehicle at x's centre of mass, yaw and velocities, with its mass and yaw inertia.
  void add_vehicle(const SpringPlant& p, const SpringState& x) {
    b2BodyDef vd;
    vd.type = b2_dynamicBody;
    vd.allowSleep = false;
    vd.position = vec(x.com_x, x.com_y);
    vd.angle = static_cast<float>(x.yaw);
    vd.linearVelocity = vec(x.com_vx, x.com_vy);
    vd.angularVelocity = static_cast<float>(x.yaw_rate);
    vehicle = world.CreateBody(&vd);
    b2MassData vm;
    vm.mass = static_cast<float>(p.vehicle_mass_);
    vm.center.SetZero();
    vm.I = static_cast<float>(p.yaw_inertia_);
    vehicle->SetMassData(&vm);
  }

  /// The tip: a circle of kEndEffectorRadius at x's tip position with the end-effector's mass.
  void add_tip(const SpringPlant& p, const SpringState& x) {
    b2BodyDef ed;
    ed.type = b2_dynamicBody;
    ed.allowSleep = false;
    ed.fixedRotation = true;  // slides, never rolls along the wall
    ed.bullet = false;
    ed.position = vec(x.ee_x, x.ee_y);
    ed.angle = static_cast<float>(x.yaw);
    ed.linearVelocity = vec(x.ee_vx, x.ee_vy);
    ee = world.CreateBody(&ed);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(kEndEffectorRadius);
    b2FixtureDef ef;
    ef.shape = &circle;
    ef.density = 0.0f;
    ef.friction = 1.0f;
    ef.restitution = 0.0f;
    ee->CreateFixture(&ef);
    b2MassData em;
    em.mass = static_cast<float>(p.ee_mass_);
    em.center.SetZero();
    em.I = 0.0f;
    ee->SetMassData(&em);
  }

  /// The arm: a wheel joint rigid in yaw with an axial soft spring of rest length r, or (with a
  /// bending stiffness) a distance spring between the centre of mass and the tip, the bending
  /// torque applied per step.
  void add_arm(const SpringPlant& p) {
    const Spring2dConfig& cfg = p.cfg_;
    bending = cfg.bending_stiffness > 0;
    if (!bending) {
      b2WheelJointDef jd;  // the joint translation is zero at the rest length
      jd.bodyA = vehicle;
      jd.bodyB = ee;
      jd.localAnchorA = vec(p.r_, 0.0);
      jd.localAnchorB.SetZero();
      jd.localAxisA.Set(1.0f, 0.0f);
      jd.stiffness = static_cast<float>(cfg.stiffness);
      jd.damping = static_cast<float>(cfg.damping);
      jd.collideConnected = false;
      world.CreateJoint(&jd);
    } else {
      b2DistanceJointDef jd;
      jd.bodyA = vehicle;
      jd.bodyB = ee;
      jd.localAnchorA.SetZero();
      jd.localAnchorB.SetZero();
      jd.length = static_cast<float>(p.r_);
      jd.minLength = 0.0f;
      jd.maxLength = static_cast<float>(4 * p.r_);
      jd.stiffness = static_cast<float>(cfg.stiffness);
      jd.damping = static_cast<float>(cfg.damping);
      world.CreateJoint(&jd);
    }
  }
};

SpringPlant::SpringPlant(const VehicleParams& vehicle, const Spring2dConfig& config, Integrator integrator)
    : vehicle_(vehicle), cfg_(config), rigid_(vehicle, integrator) {
  const Inertias I = inertias(vehicle);
  vehicle_mass_ = vehicle.mass;
  ee_mass_ = vehicle.end_effector_mass;
  yaw_inertia_ = I.yaw;
  r_ = vehicle.contact_distance;
}

SpringState SpringPlant::initial_state(const RigidState& x0) const {
  State x;
  x.rigid = x0;
  const double psi = x0[kContactYaw], w = x0[kContactYawRate];
  const double c = std::cos(psi), s = std::sin(psi);
  x.com_x = -r_ * c;
  x.com_y = -r_ * s;
  x.yaw = psi;
  x.yaw_rate = w;
  x.com_vx = r_ * s * w;  // p = -r (c, s):  p' = r w (s, -c)
  x.com_vy = -r_ * c * w;
  return x;
}

std::shared_ptr<Box2dWorld> SpringPlant::build_world(const State& x) const {
  return std::make_shared<Box2dWorld>(*this, x);
}

std::shared_ptr<Box2dWorld> SpringPlant::world_for(const State& x, std::uint64_t& revision) const {
  // Continue x's world if x is its latest state (claimed atomically), else build one from x.
  std::shared_ptr<Box2dWorld> world = x.world;
  std::uint64_t expected = x.revision;
  const bool continued = world && world->revision.compare_exchange_strong(expected, x.revision + 1);
  if (!continued) {
    world = build_world(x);
    world->revision = 1;
  }
  revision = continued ? x.revision + 1 : 1;
  return world;
}

void SpringPlant::apply_forces(Box2dWorld& W, const State& x, const Command& u, const AngularDisturbance& w) const {
  const double phi = x.rigid[kRoll], theta = x.rigid[kPitch];
  const double s_phi = std::sin(phi), c_phi = std::cos(phi), s_th = std::sin(theta), c_th = std::cos(theta);
  auto [fx, fy] = horizontal_thrust(x, u.thrust);
  // eq. 3, third row, on the vehicle's yaw
  double tau_z = -s_th * u.torque_roll + c_th * s_phi * u.torque_pitch + c_th * c_phi * u.torque_yaw;
  // Gust of the contact-yaw disturbance: the force and torque that turn the vehicle about the
  // contact point at w without loading it (header formula block).
  const double Psi = x.rigid[kContactYaw];
  const double f_gust = -vehicle_mass_ * r_ * w.contact_yaw;
  fx += -std::sin(Psi) * f_gust;
  fy += std::cos(Psi) * f_gust;
  tau_z += yaw_inertia_ * w.contact_yaw;
  if (W.bending) {
    // Torsional spring on the arm angle beta = Psi - psi (header formula block).
    const double dx = x.ee_x - x.com_x, dy = x.ee_y - x.com_y, l = std::hypot(dx, dy);
    const double beta = std::remainder(Psi - x.yaw, 2 * std::numbers::pi);
    const double torque = cfg_.bending_stiffness * beta, f = torque / l;
    tau_z += torque;
    const double px = -dy / l, py = dx / l;  // e_perp of d
    fx += f * px;
    fy += f * py;
    W.ee->ApplyForceToCenter(vec(-f * px, -f * py), true);
  }
  W.vehicle->ApplyForceToCenter(vec(fx, fy), true);
  W.vehicle->ApplyTorque(static_cast<float>(tau_z), true);
}

namespace {

/// The horizontal pose, velocities and contact forces of the world after its step of h s.
void read_world(const Box2dWorld& W, double h, SpringState& y) {
  const b2Vec2 pc = W.vehicle->GetPosition(), vc = W.vehicle->GetLinearVelocity();
  const b2Vec2 pe = W.ee->GetPosition(), ve = W.ee->GetLinearVelocity();
  y.com_x = pc.x;
  y.com_y = pc.y;
  y.yaw = W.vehicle->GetAngle();
  y.com_vx = vc.x;
  y.com_vy = vc.y;
  y.yaw_rate = W.vehicle->GetAngularVelocity();
  y.ee_x = pe.x;
  y.ee_y = pe.y;
  y.ee_vx = ve.x;
  y.ee_vy = ve.y;
  y.touching = W.listener.touching;
  y.force_normal = -W.listener.fx / h;  // force on the wall = -(force of the wall on the tip)
  y.force_lateral = -W.listener.fy / h;
}

/// Stick or slip for the next step: a stuck tip slips when the friction impulse reached
/// (1 - margin) mu_s of the normal one and the tip moves; otherwise stuck below stick_velocity.
bool next_stick(const FrictionListener& l, const SpringState& x, const SpringState& y, double mu_s,
                double stick_velocity) {
  const double n_imp = l.normal_impulse, t_imp = std::abs(l.tangent_impulse);
  const double v = std::abs(y.ee_vy);
  if (y.touching && x.stick) {
    const bool saturated = t_imp >= (1.0 - kSaturationMargin) * mu_s * n_imp;
    return !(saturated && v >= stick_velocity);
  }
  return v < stick_velocity;
}

}  // namespace

SpringState SpringPlant::step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
  std::uint64_t revision = 0;
  std::shared_ptr<Box2dWorld> world = world_for(x, revision);
  Box2dWorld& W = *world;
  apply_forces(W, x, u, w);
  const double mu_s = cfg_.friction_static(x.t), mu_k = cfg_.friction_kinetic(x.t);
  W.listener.friction = static_cast<float>(x.stick ? mu_s : mu_k);
  W.listener.clear();
  W.world.Step(static_cast<float>(h), cfg_.velocity_iterations, cfg_.position_iterations);

  State y;
  y.world = world;
  y.revision = revision;
  y.t = x.t + h;
  y.steps = x.steps + 1;
  read_world(W, h, y);
  // Roll, pitch and contact pitch as in the rigid plant; contact yaw from eq. 36.
  AngularDisturbance w_rigid = w;
  w_rigid.contact_yaw = 0;
  y.rigid = rigid_.step(x.rigid, u, w_rigid, h);
  const double dx = y.ee_x - y.com_x, dy = y.ee_y - y.com_y;
  const double dvx = y.ee_vx - y.com_vx, dvy = y.ee_vy - y.com_vy;
  y.rigid[kContactYaw] = std::atan2(dy, dx);                                 // eq. 36
  y.rigid[kContactYawRate] = (dx * dvy - dy * dvx) / (dx * dx + dy * dy);
  y.stick = next_stick(W.listener, x, y, mu_s, cfg_.stick_velocity);
  return y;
}

Measurement SpringPlant::measure(const State& x) const {
  // Angles, rates and height as in the rigid plant (the vertical plane is the rigid model's),
  // the horizontal pose from Box2D.
  Measurement m = rigid_.measure(x.rigid);
  m.yaw = x.yaw;
  m.yaw_rate = x.yaw_rate;
  m.x = x.com_x;
  m.y = x.com_y;
  m.vx = x.com_vx;
  m.vy = x.com_vy;
  return m;
}

WallForce SpringPlant::wall_force(const State& x, const Command& u) const {
  const auto a = rigid_accelerations(x.rigid[kRoll], x.rigid[kPitch], x.rigid[kContactPitch], u.thrust,
                                     u.torque_roll, u.torque_pitch, u.torque_yaw, rigid_.coefficients());
  double f[3];
  rigid_wall_force(x.rigid[kContactYaw], x.rigid[kContactYawRate], a.contact_yaw, x.rigid[kContactPitch],
                   x.rigid[kContactPitchRate], a.contact_pitch, x.rigid[kRoll], x.rigid[kPitch], u.thrust,
                   rigid_.coefficients(), f);
  if (x.steps == 0) {  // no impulses yet: the horizontal thrust, which the wall balances at rest
    const auto [fx, fy] = horizontal_thrust(x, u.thrust);
    return {fx, fy, f[2]};
  }
  return {x.force_normal, x.force_lateral, f[2]};
}

bool SpringPlant::finite(const State& x) { return first_non_finite(x).empty(); }

std::string SpringPlant::first_non_finite(const State& x) {
  for (int i = 0; i < kRigidStateSize; ++i)
    if (!std::isfinite(x.rigid[i])) return state_names()[static_cast<std::size_t>(i)];
  const std::pair<const char*, double> q[] = {
      {"force_normal", x.force_normal}, {"force_lateral", x.force_lateral}, {"ee_x", x.ee_x},
      {"ee_y", x.ee_y}, {"ee_slip_velocity", x.ee_vy}, {"ee_vx", x.ee_vx}, {"x", x.com_x}, {"y", x.com_y},
      {"yaw", x.yaw}, {"vx", x.com_vx}, {"vy", x.com_vy}, {"yaw_rate", x.yaw_rate}};
  for (const auto& [name, v] : q)
    if (!std::isfinite(v)) return name;
  return "";
}

double SpringPlant::spring_extension(const State& x) const {
  return std::hypot(x.ee_x - x.com_x, x.ee_y - x.com_y) - r_;
}

void SpringPlant::extra_values(const State& x, std::span<double> out) const {
  out[0] = x.ee_x;
  out[1] = x.ee_y;
  out[2] = x.ee_vy;
  out[3] = x.stick ? 1.0 : 0.0;
  out[4] = spring_extension(x);
  out[5] = x.force_normal > 0 ? std::abs(x.force_lateral / x.force_normal) : 0.0;
  out[6] = cfg_.friction_static(x.t);
  out[7] = cfg_.friction_kinetic(x.t);
}

// Box2D's stuck tip creeps by float rounding: the distance is taken while it slips.
void SpringPlant::Metrics::observe(const SpringPlant&, const State& x, double, double h) {
  slip.observe(x.stick, x.ee_y, 0.0, h, sliding::SlipDistanceRule::while_slipping);
}

void SpringPlant::Metrics::write(std::vector<PlantMetric>& out) const {
  const auto values = slip.values();
  for (std::size_t i = 0; i < kOutputs.size(); ++i) out.push_back({kOutputs[i], values[i]});
}

RunSummary run_spring2d(const Scenario& s, SampleSink* sink, Controller* controller) {
  const Spring2dConfig cfg = spring_config(s);
  const SpringPlant plant(s.vehicle, cfg, s.integrator);
  return run_scenario(s, plant, plant.initial_state(s.initial), sink, controller);
}

Spring2dConfig spring_config(const Scenario& s) { return sliding::plant_config<Spring2dConfig>(s, "plant spring2d"); }

namespace {

/// The keys spring, friction and box2d of a scenario (docs/reference/scenario.md).
Spring2dConfig parse_spring2d(const MapReader& r, Scenario& s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double h = s.time_step;
  Spring2dConfig sp = sliding::defaults_with_vehicle_friction<Spring2dConfig>(s.vehicle);
  if (r.has("spring")) {
    const MapReader m = r.map("spring");
    sp.stiffness = m.positive("stiffness", sp.stiffness);
    sp.damping = m.number("damping", sp.damping, 0, kInf);
    sp.bending_stiffness = m.number("bending_stiffness", sp.bending_stiffness, 0, kInf);
    const double k_max = spring2d_max_stiffness(s.vehicle.mass, h);
    if (sp.stiffness > k_max)
      m.fail("stiffness", "k = " + format_number(sp.stiffness) + " N/m is above the limit k_max = min(4 m / h^2, 1 N / 2^-23 m) = " +
                              format_number(k_max) + " N/m that a time_step of " + format_number(h) + " s integrates stably (vehicle mass " +
                              format_number(s.vehicle.mass) + " kg)");
    m.finish();
  } else r.node("spring");
  if (sp.stiffness > spring2d_max_stiffness(s.vehicle.mass, h))
    r.fail("time_step", "the default spring stiffness " + format_number(sp.stiffness) + " N/m is above the limit " +
                            format_number(spring2d_max_stiffness(s.vehicle.mass, h)) +
                            " N/m (min(4 m / h^2, 1 N / 2^-23 m)): give a smaller time_step or spring.stiffness");
  if (sp.bending_stiffness > 0 && sp.bending_stiffness < s.setpoints.force.max() * s.vehicle.contact_distance)
    s.warnings.push_back("spring.bending_stiffness " + format_number(sp.bending_stiffness) + " N m/rad is below N L = " +
                         format_number(s.setpoints.force.max() * s.vehicle.contact_distance) +
                         " N m/rad: the compressed arm buckles in yaw at the largest force setpoint");
  sliding::read_wall_friction(r, sp.friction_static, sp.friction_kinetic, sp.stick_velocity);
  if (r.has("box2d")) {
    const MapReader b = r.map("box2d");
    sp.velocity_iterations = static_cast<int>(b.integer("velocity_iterations", sp.velocity_iterations, 1, 500));
    sp.position_iterations = static_cast<int>(b.integer("position_iterations", sp.position_iterations, 1, 500));
    b.finish();
  } else r.node("box2d");
  return sp;
}

/// Slip shading on the end-effector position and the friction use.
std::vector<PlotSpec> spring_plots(const Scenario& s) {
  return sliding::slip_plots(
      s, {"end-effector along the wall (shaded: slipping)",
          {{"ee_y", "end-effector y (along the wall)"}, {"ee_x", "end-effector x (wall normal)"}},
          "friction use |lateral/normal| against mu_s and mu_k (shaded: slipping)",
          "|F_{lateral} / F_{normal}| (Box2D contact)", "slipping"});
}

}  // namespace

PlantModule spring_plant_module() {
  PlantModule m;
  m.name = "spring2d";
  m.description = "centre of mass and end-effector on a spring arm in Box2D, static/kinetic friction (section 10.2)";
  m.keys = {"spring", "friction", "box2d"};
  m.parse = [](const MapReader& r, Scenario& s) -> std::any { return parse_spring2d(r, s); };
  m.run = run_spring2d;
  m.columns = SpringPlant::kExtraColumns;
  m.metrics = SpringPlant::Metrics::kOutputs;
  m.plots = spring_plots;
  m.slip = SlipFreedom::along_wall;
  m.static_friction = [](const Scenario& s) { return spring_config(s).friction_static; };
  return m;
}

}  // namespace wallpush::sim2d
