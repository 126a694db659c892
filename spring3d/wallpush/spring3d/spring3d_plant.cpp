// wallpush/spring3d/spring3d_plant.cpp: the spring3d plant's steps, contact-mode events,
// measurement, statistics and registry entry (the equations: spring3d_model.hpp).
#include "wallpush/spring3d/spring3d_plant.hpp"

#include "wallpush/sliding/slip_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::spring3d {

using namespace multibody;

int spring3d_substeps(double stiffness, double damping, double effective_mass, double h, Integrator integrator) {
  const double omega = std::sqrt(stiffness / effective_mass);
  const double zeta = damping / (2.0 * std::sqrt(stiffness * effective_mass));
  const double rate = zeta < 1 ? omega : omega * (zeta + std::sqrt(zeta * zeta - 1));
  // RK4: |lambda| h_sub <= 1; Euler: omega h_sub <= zeta (underdamped) or |lambda| h_sub <= 1.
  const double per_substep = integrator == Integrator::rk4 ? 1.0 / rate : (zeta < 1 ? zeta / omega : 1.0 / rate);
  if (!(per_substep > 0)) return 0;
  const double n = std::ceil(h / per_substep - 1e-9);
  if (!(n <= kMaxSubsteps)) return 0;
  return std::max(1, static_cast<int>(n));
}

namespace {

double reduced_mass(const VehicleParams& v) { return v.mass * v.end_effector_mass / (v.mass + v.end_effector_mass); }

}  // namespace

Spring3dPlant::Spring3dPlant(const VehicleParams& vehicle, const Spring3dConfig& config, Integrator integrator, double h)
    : vehicle_(vehicle),
      cfg_(config),
      coeff_{multibody_coefficients(vehicle), vehicle.end_effector_mass, config.stiffness, config.damping,
             config.planar},
      integrator_(integrator),
      n_stuck_(spring3d_substeps(config.stiffness, config.damping, vehicle.mass, h, integrator)),
      n_free_(spring3d_substeps(config.stiffness, config.damping, reduced_mass(vehicle), h, integrator)) {
  if (!(vehicle.end_effector_mass > 0)) throw std::invalid_argument("spring3d: the end-effector mass must be positive");
  if (n_stuck_ == 0 || n_free_ == 0)
    throw std::invalid_argument("spring3d: no sub-step count up to " + std::to_string(kMaxSubsteps) +
                                " resolves the arm's axial mode with this integrator");
}

Spring3dAccelerations<double> Spring3dPlant::accelerations(const State& x, ContactMode mode, const Command& u) const {
  return spring3d_accelerations<double>(x.q, mode, cfg_.friction_kinetic(x.t), x.dir_y, x.dir_z, u.thrust, u.torque_roll,
                                        u.torque_pitch, u.torque_yaw, coeff_);
}

Spring3dState Spring3dPlant::initial_state(const RigidState& x0, double push) const {
  State x;
  const MultibodyState xb = MultibodyPlant(vehicle_, integrator_).initial_state(x0);
  for (int i = 0; i < kMultibodyStateSize; ++i) x.q[i] = xb[i];
  x.q[kArmLength] = coeff_.body.contact_distance - push / coeff_.stiffness;
  x.contact_x = -push;
  if (cfg_.planar) x.q[kTheta] = x.q[kThetaRate] = 0;  // (S9): held at 0, sim2d's horizontal plane
  return x;
}

void Spring3dPlant::set_tip_velocity(State& y, const Spring3dAccelerations<double>& a, const Vec3<double>& v) const {
  const Vec3<double> dv{v[0] - y.q[kTipXRate], v[1] - y.q[kTipYRate], v[2] - y.q[kTipZRate]};
  const Vec3<double> dvb = mul_transposed(a.R, dv);
  const double m = coeff_.body.mass;
  const double g0 = -m * dot(a.J0, dvb), g1 = -m * dot(a.J1, dvb);
  y.q[kPsiRate] += a.h0[0] * g0 + a.h1[0] * g1;
  y.q[kThetaRate] += a.h0[1] * g0 + a.h1[1] * g1;
  y.q[kRhoRate] += a.h0[2] * g0 + a.h1[2] * g1;
  y.q[kServoRate] += a.h0[3] * g0 + a.h1[3] * g1;
  y.q[kArmLengthRate] += dot(a.u_b, dvb);
  y.q[kTipXRate] = v[0];
  y.q[kTipYRate] = v[1];
  y.q[kTipZRate] = v[2];
}

void Spring3dPlant::set_consistent_direction(State& y, const Command& u, double start) const {
  // Newton on g(phi) = a_t x d(phi), the part of the tip's in-plane acceleration across
  // d = (cos phi, sin phi), from the direction opposite the friction the tip would need.
  const auto across = [&](double phi, double* along) {
    y.dir_y = std::cos(phi);
    y.dir_z = std::sin(phi);
    const auto a = accelerations(y, ContactMode::sliding, u);
    *along = a.a_e[1] * y.dir_y + a.a_e[2] * y.dir_z;
    return a.a_e[2] * y.dir_y - a.a_e[1] * y.dir_z;
  };
  double phi = start, along = 0;
  for (int it = 0; it < 20; ++it) {
    const double g = across(phi, &along), e = 1e-7;
    double unused;
    const double slope = (across(phi + e, &unused) - g) / e;
    if (std::abs(g) <= 1e-12 * std::max(std::abs(along), 1.0) || !(std::abs(slope) > 0)) break;
    phi -= std::clamp(g / slope, -0.5, 0.5);
  }
  (void)across(phi, &along);
  if (!(along > 0)) {  // no consistent direction found: start against the needed friction
    y.dir_y = std::cos(start);
    y.dir_z = std::sin(start);
  }
}

Spring3dAccelerations<double> Spring3dPlant::transition(State& y, const Command& u) const {
  const ContactMode before = y.mode;
  Spring3dAccelerations<double> a;
  switch (y.mode) {
    case ContactMode::stuck: {
      a = accelerations(y, y.mode, u);
      // (S7), or (S10) on the rail: the cone, or sim2d's lateral law (the rail carries F_c,z).
      const double N = -a.contact[0], Ft = cfg_.planar ? std::abs(a.contact[1]) : std::hypot(a.contact[1], a.contact[2]);
      if (!(N > 0)) y.mode = ContactMode::lifted;
      else if (Ft > cfg_.friction_static(y.t) * N) {
        y.mode = ContactMode::sliding;
        if (cfg_.planar) {  // along the rail, against the friction the tip needed
          y.dir_y = a.contact[1] > 0 ? -1.0 : 1.0;
          y.dir_z = 0;
        } else set_consistent_direction(y, u, std::atan2(-a.contact[2], -a.contact[1]));
      }
      break;
    }
    case ContactMode::sliding: {
      const double vy = y.q[kTipYRate], vz = y.q[kTipZRate], speed = std::hypot(vy, vz);
      const bool reversed = !(vy * y.dir_y + vz * y.dir_z > 0);
      if (!reversed) {  // the direction follows the velocity
        y.dir_y = vy / speed;
        y.dir_z = vz / speed;
      }
      a = accelerations(y, y.mode, u);
      if (!(-a.contact[0] > 0)) y.mode = ContactMode::lifted;
      else if (reversed || (speed < cfg_.stick_velocity && vy * a.a_e[1] + vz * a.a_e[2] <= 0)) {
        set_tip_velocity(y, a, {0, 0, 0});  // it stops (reversed, or slow and slowing down)
        y.mode = ContactMode::stuck;
      }
      break;
    }
    case ContactMode::lifted: {
      a = accelerations(y, y.mode, u);
      if (y.q[kTipX] >= 0) {  // back on the wall: a plastic impact
        y.q[kTipX] = 0;
        const double vy = y.q[kTipYRate], vz = y.q[kTipZRate], speed = std::hypot(vy, vz);
        if (speed < cfg_.stick_velocity) {
          set_tip_velocity(y, a, {0, 0, 0});
          y.mode = ContactMode::stuck;
        } else {
          set_tip_velocity(y, a, {0, vy, vz});
          y.mode = ContactMode::sliding;
          y.dir_y = vy / speed;
          y.dir_z = vz / speed;
        }
      }
      break;
    }
  }
  if (y.mode != before) a = accelerations(y, y.mode, u);  // the new mode (and velocities, after an impulse)
  y.contact_x = a.contact[0];
  y.contact_y = a.contact[1];
  y.contact_z = a.contact[2];
  return a;
}

Spring3dState Spring3dPlant::step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
  using Array = std::array<double, kSpring3dStateSize>;
  State y = x;
  // (S9): the held contact pitch takes no disturbance.
  const double wq[4] = {w.contact_yaw, cfg_.planar ? 0.0 : w.contact_pitch, w.roll, w.pitch};
  double left = h, hs = h / substeps(y.mode);
  // The accelerations at the sub-step's start when the last event check computed them there
  // (a moving tip's), for the integrator's first stage.
  bool have_first = false;
  Spring3dAccelerations<double> first;
  while (true) {
    const double hi = left < 1.5 * hs ? left : hs;
    const ContactMode mode = y.mode;
    bool at_start = true;
    const auto f = [&](const Array& xs) {
      const auto a = at_start && have_first
                         ? first
                         : spring3d_accelerations<double>(xs, mode, cfg_.friction_kinetic(y.t), y.dir_y, y.dir_z, u.thrust,
                                                          u.torque_roll, u.torque_pitch, u.torque_yaw, coeff_, false);
      at_start = false;
      Array d{};
      for (int i = 0; i < 4; ++i) {
        d[2 * i] = xs[2 * i + 1];
        d[2 * i + 1] = a.qdd[i] + wq[i];
      }
      d[kArmLength] = xs[kArmLengthRate];
      d[kArmLengthRate] = a.ldd;
      if (mode == ContactMode::lifted) {
        d[kTipX] = xs[kTipXRate];
        d[kTipXRate] = a.a_e[0];
      }
      if (mode != ContactMode::stuck) {
        d[kTipY] = xs[kTipYRate];
        d[kTipYRate] = a.a_e[1];
        d[kTipZ] = xs[kTipZRate];
        d[kTipZRate] = a.a_e[2];
      }
      return d;
    };
    Array q;
    for (int i = 0; i < kSpring3dStateSize; ++i) q[i] = y.q[i];
    q = integrate_step(integrator_, q, f, hi);
    for (int i = 0; i < kSpring3dStateSize; ++i) y.q[i] = q[i];
    left -= hi;
    y.t = x.t + (h - left);
    // A stuck tip's cone is checked once a step (onset resolved to h); a moving tip's events
    // after every sub-step (a reversal or a landing within the sub-step).
    have_first = false;
    if (mode != ContactMode::stuck || !(left > 0)) {
      first = transition(y, u);
      have_first = true;
    }
    if (!(left > 0)) break;
    if (y.mode != mode) hs = std::min(hs, h / substeps(y.mode));
  }
  y.t = x.t + h;
  return y;
}

Measurement Spring3dPlant::measure(const State& x) const {
  // (S1): the centre of mass p_e - l u and its velocity p_e' + w2 x p - l' u.
  const double ld = x.q[kArmLengthRate], sT = std::sin(x.q[kTheta]), cT = std::cos(x.q[kTheta]);
  const double sP = std::sin(x.q[kPsi]), cP = std::cos(x.q[kPsi]);
  Measurement y = multibody_measurement(x.q, x.q[kArmLength]);
  y.x += x.q[kTipX];
  y.y += x.q[kTipY];
  y.z += x.q[kTipZ];
  y.vx += x.q[kTipXRate] - ld * cT * cP;
  y.vy += x.q[kTipYRate] - ld * cT * sP;
  y.vz += x.q[kTipZRate] + ld * sT;
  return y;
}

WallForce Spring3dPlant::wall_force(const State& x, const Command& u) const {
  const auto a = accelerations(x, x.mode, u);
  return {-a.contact[0], -a.contact[1], -a.contact[2]};
}

MonitoredAngles Spring3dPlant::angles(const State& x) const {
  double roll, pitch;
  euler_roll_pitch<double>(x.q, roll, pitch);
  return {x.q[kPsi], x.q[kTheta], roll, pitch};
}

void Spring3dPlant::extra_values(const State& x, std::span<double> out) const {
  const double vy = x.q[kTipYRate], vz = x.q[kTipZRate], N = -x.contact_x;
  out[0] = x.q[kTipX];
  out[1] = x.q[kTipY];
  out[2] = x.q[kTipZ];
  out[3] = std::hypot(vy, vz);
  out[4] = vy;
  out[5] = vz;
  out[6] = x.mode == ContactMode::stuck ? 1.0 : 0.0;
  out[7] = x.mode == ContactMode::lifted ? 0.0 : 1.0;
  out[8] = x.q[kArmLength] - coeff_.body.contact_distance;
  // The cone's use; on the rail (S10) the friction's only (the rail carries F_c,z).
  out[9] = N > 0 ? (cfg_.planar ? std::abs(x.contact_y) : std::hypot(x.contact_y, x.contact_z)) / N : 0.0;
  out[10] = cfg_.friction_static(x.t);
  out[11] = cfg_.friction_kinetic(x.t);
  out[12] = x.q[kRho];
  out[13] = x.q[kServo];
}

// The exact model's stuck tip does not move: the distance is taken at every step after the
// first slip (a lifted tip's travel included).
void Spring3dPlant::Metrics::observe(const Spring3dPlant&, const State& x, double t, double h) {
  const bool started = slip.observe(x.mode != ContactMode::sliding, x.q[kTipY], x.q[kTipZ], h,
                                    sliding::SlipDistanceRule::since_first_slip);
  if (started && std::isnan(first_slip_at)) {
    first_slip_at = t;
    first_slip_direction = std::atan2(x.dir_z, x.dir_y);
  }
  if (x.mode == ContactMode::lifted) {
    if (!lifted) lift_off_events += 1;
    lifted = true;
    time_lifted += h;
  } else lifted = false;
}

void Spring3dPlant::Metrics::write(std::vector<PlantMetric>& out) const {
  const auto s = slip.values();
  const double values[] = {s[0], s[1], s[2], lift_off_events, time_lifted, first_slip_at, first_slip_direction};
  for (std::size_t i = 0; i < kOutputs.size(); ++i) out.push_back({kOutputs[i], values[i]});
}

Spring3dConfig spring3d_config(const Scenario& s) { return sliding::plant_config<Spring3dConfig>(s, "plant spring3d"); }

RunSummary run_spring3d(const Scenario& s, SampleSink* sink, Controller* controller) {
  const Spring3dConfig cfg = spring3d_config(s);
  const Spring3dPlant plant(s.vehicle, cfg, s.integrator, s.time_step);
  return run_scenario(s, plant, plant.initial_state(s.initial, s.setpoints.force(0)), sink, controller);
}

namespace {

/// The keys spring, friction and planar of a scenario (docs/reference/scenario.md).
Spring3dConfig parse_spring3d(const MapReader& r, Scenario& s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Spring3dConfig c = sliding::defaults_with_vehicle_friction<Spring3dConfig>(s.vehicle);
  if (r.has("spring")) {
    const MapReader m = r.map("spring");
    c.stiffness = m.positive("stiffness", c.stiffness);
    c.damping = m.number("damping", c.damping, 0, kInf);
    m.finish();
  } else r.node("spring");
  sliding::read_wall_friction(r, c.friction_static, c.friction_kinetic, c.stick_velocity);
  if (r.has("planar")) {  // (S9)-(S11), spring3d_model.hpp
    const MapReader m = r.map("planar");
    c.planar = m.boolean("enabled", c.planar);
    if (c.planar && s.initial[wallpush::kContactPitch] != 0)
      m.fail("enabled", "holds contact pitch at 0 (sim2d's horizontal plane): initial.contact_pitch must be 0, not " +
                            format_number(s.initial[wallpush::kContactPitch]) + " rad");
    m.finish();
  } else r.node("planar");
  if (!(s.vehicle.end_effector_mass > 0))
    r.fail("vehicle", "end_effector_mass must be positive on plant: spring3d (the tip is a point mass)");
  for (const double mass : {s.vehicle.mass, reduced_mass(s.vehicle)})
    if (spring3d_substeps(c.stiffness, c.damping, mass, s.time_step, s.integrator) == 0)
      r.fail(r.has("spring") ? "spring" : "integrator",
             "no sub-step count up to " + std::to_string(kMaxSubsteps) + " resolves the arm's axial mode (k = " +
                 format_number(c.stiffness) + " N/m, c = " + format_number(c.damping) + " N s/m, effective mass " +
                 format_number(mass) + " kg) with integrator " + std::string(integrator_name(s.integrator)) +
                 " at time_step " + format_number(s.time_step) +
                 " s: Euler needs damping (use integrator: rk4, or give spring.damping)");
  return c;
}

/// The tip's path on the wall, and the force ratio against the cone, both shaded where it slips.
std::vector<PlotSpec> spring3d_plots(const Scenario& s) {
  std::vector<PlotSpec> p;
  PlotSpec path{"ee_path.png", s.name + ": the tip's path on the wall (y lateral, z up)", "tip height z_e (m)",
                {{"ee_z", "tip"}}};
  path.xcolumn = "ee_y";
  path.xlabel = "tip lateral position y_e (m)";
  p.push_back(path);
  for (PlotSpec& q : sliding::slip_plots(s, {"tip position on the wall (shaded: slipping)",
                                              {{"ee_y", "tip y (lateral)"}, {"ee_z", "tip z (up)"},
                                               {"ee_x", "tip x (wall normal; < 0 lifted)"}},
                                              "friction use |tangential|/normal against mu_s and mu_k (shaded: slipping)",
                                              "|F_t| / F_n", "slipping or lifted"}))
    p.push_back(std::move(q));
  return p;
}

}  // namespace

PlantModule spring3d_plant_module() {
  PlantModule m;
  m.name = "spring3d";
  m.description =
      "the exact vehicle on a spring arm, the tip on the wall plane: sticks, slides at mu_k in any direction, lifts off";
  m.keys = {"spring", "friction", "planar"};
  m.parse = [](const MapReader& r, Scenario& s) -> std::any { return parse_spring3d(r, s); };
  m.run = run_spring3d;
  m.columns = Spring3dPlant::kExtraColumns;
  m.metrics = Spring3dPlant::Metrics::kOutputs;
  m.plots = spring3d_plots;
  m.slip = SlipFreedom::wall_plane;
  m.static_friction = [](const Scenario& s) { return spring3d_config(s).friction_static; };
  return m;
}

}  // namespace wallpush::spring3d
