// wallpush/scenario.cpp: strict parsing and validation of scenarios and vehicles.
#include "wallpush/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace wallpush {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
namespace fs = std::filesystem;

std::string num(double v) { return format_number(v); }

}  // namespace

Schedule read_schedule(const MapReader& r, const std::string& key, double fallback, double lo, double hi) {
  if (!r.has(key)) {
    r.node(key);
    return Schedule(fallback);
  }
  const YAML::Node n = r.node(key);
  const auto check = [&](const YAML::Node& e, double v) {
    if (v < lo || v > hi) r.fail_at(e, key, "value " + num(v) + " is out of range [" + num(lo) + ", " + num(hi) + "]");
  };
  if (n.IsScalar()) {
    const double v = scalar_number(r, n, key);
    check(n, v);
    return Schedule(v);
  }
  if (!n.IsSequence() || n.size() == 0)
    r.fail_at(n, key, "must be a number or a non-empty list of [time_s, value] points");
  std::vector<std::pair<double, double>> pts;
  for (const auto& e : n) {
    if (!e.IsSequence() || e.size() != 2) r.fail_at(e, key, "each point must be [time_s, value]");
    const double t = scalar_number(r, e[0], key), v = scalar_number(r, e[1], key);
    if (t < 0) r.fail_at(e, key, "point times must be >= 0 s");
    if (!pts.empty() && t < pts.back().first) r.fail_at(e, key, "point times must not decrease");
    check(e, v);
    pts.emplace_back(t, v);
  }
  return Schedule(std::move(pts));
}


namespace {

/// A square matrix given as a list of n numbers (its diagonal) or n lists of n numbers.
template <int Rows, int Cols>
Eigen::Matrix<double, Rows, Cols> read_matrix(const MapReader& r, const std::string& key, bool diagonal_ok) {
  const YAML::Node n = r.node(key);
  Eigen::Matrix<double, Rows, Cols> M = Eigen::Matrix<double, Rows, Cols>::Zero();
  const std::string shape = std::to_string(Rows) + " x " + std::to_string(Cols);
  if (!n.IsSequence()) r.fail_at(n, key, "must be a " + shape + " matrix (a list of rows)");
  if (diagonal_ok && Rows == Cols && n.size() == Rows && n[0].IsScalar()) {
    for (int i = 0; i < Rows; ++i) M(i, i) = scalar_number(r, n[i], key);
    return M;
  }
  if (static_cast<int>(n.size()) != Rows)
    r.fail_at(n, key, "must be a " + shape + " matrix" + (diagonal_ok ? " or its diagonal" : ""));
  for (int i = 0; i < Rows; ++i) {
    if (!n[i].IsSequence() || static_cast<int>(n[i].size()) != Cols)
      r.fail_at(n[i], key, "row " + std::to_string(i + 1) + " must have " + std::to_string(Cols) + " numbers");
    for (int j = 0; j < Cols; ++j) M(i, j) = scalar_number(r, n[i][j], key);
  }
  return M;
}

VehicleParams parse_vehicle_map(const MapReader& r) {
  VehicleParams v;
  v.name = r.string("name", "custom");
  r.string("description", "");
  v.mass = r.positive("mass", v.mass);
  v.arm_mass = r.positive("arm_mass", v.arm_mass);
  v.arm_length = r.positive("arm_length", v.arm_length);
  v.contact_distance = r.positive("contact_distance", v.contact_distance);
  v.max_motor_thrust = r.positive("max_motor_thrust", v.max_motor_thrust);
  v.yaw_moment_coefficient = r.positive("yaw_moment_coefficient", v.yaw_moment_coefficient);
  v.end_effector_mass = r.positive("end_effector_mass", v.end_effector_mass);
  if (r.has("inertia")) {
    const MapReader i = r.map("inertia");
    const auto get = [&](const char* k) -> std::optional<double> {
      if (!i.has(k)) {
        i.node(k);
        return std::nullopt;
      }
      return i.positive(k, 0);
    };
    v.inertia.roll = get("roll");
    v.inertia.pitch = get("pitch");
    v.inertia.yaw = get("yaw");
    v.inertia.contact_yaw = get("contact_yaw");
    v.inertia.contact_pitch = get("contact_pitch");
    i.finish();
  } else {
    r.node("inertia");
  }
  if (r.has("friction")) {
    const MapReader f = r.map("friction");
    FrictionCoefficients c;
    c.static_coefficient = f.number("static", c.static_coefficient, 0, kInf);
    c.kinetic_coefficient = f.number("kinetic", c.kinetic_coefficient, 0, kInf);
    f.finish();
    v.friction = c;
  } else {
    r.node("friction");
  }
  r.finish();
  if (const std::string p = vehicle_problem(v); !p.empty()) {
    const auto colon = p.find(':');
    std::string key = p.substr(0, colon);
    const std::string top = key.substr(0, key.find('.'));
    r.fail(top, p.substr(colon + 2));
  }
  return v;
}

}  // namespace

VehicleParams load_vehicle_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  YamlOrigin origin{path, {}};
  return parse_vehicle_map(MapReader(root, origin, ""));
}

VehicleParams read_vehicle(const YAML::Node& n, const MapReader& parent, const std::string& key,
                           const std::string& base_dir) {
  if (!n.IsDefined() || n.IsNull()) return VehicleParams{};
  if (n.IsMap()) return parse_vehicle_map(MapReader(n, parent.origin(), parent.full_key(key)));
  if (!n.IsScalar()) parent.fail_at(n, key, "must be a vehicle name, a file path or a map of vehicle keys");
  const std::string s = n.Scalar();
  if (auto b = builtin_vehicle(s)) return *b;
  fs::path p(s);
  // The error_code overloads: a name the file system refuses (too long, no permission) is a
  // file that does not exist, not a std::filesystem::filesystem_error.
  std::error_code ec;
  if (p.is_relative() && !base_dir.empty()) {
    // Relative to the scenario's folder, then its vehicles/ subfolder.
    if (fs::exists(fs::path(base_dir) / p, ec)) p = fs::path(base_dir) / p;
    else if (fs::exists(fs::path(base_dir) / "vehicles" / p, ec)) p = fs::path(base_dir) / "vehicles" / p;
  }
  if (!fs::exists(p, ec)) parent.fail_at(n, key, "'" + s + "' is neither a built-in vehicle (report) nor an existing file");
  return load_vehicle_file(p.string());
}

const std::vector<std::string>& state_names() {
  static const std::vector<std::string> n{"contact_yaw", "contact_yaw_rate", "contact_pitch", "contact_pitch_rate",
                                          "roll",        "roll_rate",        "pitch",         "pitch_rate"};
  return n;
}

namespace {

void parse_controller(const MapReader& c, Scenario& s, const std::string& base_dir) {
  auto& cc = s.controller;
  cc.type = c.choice("type", cc.type, controller_names());
  const ControllerModule& own = controller_of(s);
  if (own.needs_slip && plant_of(s).slip == SlipFreedom::none) {
    const std::string fit = plant_names_where([](const PlantModule& p) { return p.slip != SlipFreedom::none; });
    c.fail("type", own.name + " needs a plant whose tip slips on the wall (" + (fit.empty() ? "none is registered" : fit) +
                       "), not plant " + s.plant);
  }
  cc.rate = c.positive("rate", cc.rate);
  // Another controller's keys: say whose they are.
  for (const auto& m : registered_controllers())
    for (const auto& k : m.keys)
      if (m.name != own.name && c.has(k) && std::find(own.keys.begin(), own.keys.end(), k) == own.keys.end())
        c.fail(k, "applies only to type: " + m.name);
  if (!own.uses_contact_gains)
    for (const char* k : {"lqr", "K", "N", "gains"})
      if (c.has(k)) c.fail(k, "type: " + own.name + " does not use the contact-yaw gains");
  if (c.has("lqr")) {
    const MapReader l = c.map("lqr");
    cc.design.model = l.choice("model", cc.design.model, design_model_names());
    if (l.has("Q")) {
      cc.design.Q = read_matrix<4, 4>(l, "Q", true);
      if (!cc.design.Q.isApprox(cc.design.Q.transpose())) l.fail("Q", "must be symmetric");
    } else l.node("Q");
    if (l.has("R")) {
      cc.design.R = read_matrix<2, 2>(l, "R", true);
      if (!cc.design.R.isApprox(cc.design.R.transpose())) l.fail("R", "must be symmetric");
    } else l.node("R");
    if (l.has("A")) cc.design.A = read_matrix<4, 4>(l, "A", false); else l.node("A");
    if (l.has("B")) cc.design.B = read_matrix<4, 2>(l, "B", false); else l.node("B");
    if (l.has("force_range")) {
      const auto fr = l.numbers("force_range");
      if (fr.size() != 2 || !(fr[0] > 0) || !(fr[1] >= fr[0]))
        l.fail("force_range", "must be [low, high] in N with 0 < low <= high");
      cc.design.force_lo = fr[0];
      cc.design.force_hi = fr[1];
    } else l.node("force_range");
    l.finish();
  } else c.node("lqr");
  if (c.has("K")) cc.K = read_matrix<2, 4>(c, "K", false); else c.node("K");
  if (c.has("N")) cc.N = read_matrix<2, 2>(c, "N", true); else c.node("N");
  if (cc.N && !cc.K) c.fail("N", "needs K as well (N alone would not match the designed K)");
  if (c.has("gains")) {
    const MapReader g = c.map("gains");
    auto& G = cc.gains;
    G.pitch_kp = g.number("pitch_kp", G.pitch_kp, 0, kInf);
    G.pitch_kd = g.positive("pitch_kd", G.pitch_kd);
    G.altitude_kp = g.number("altitude_kp", G.altitude_kp, 0, kInf);
    G.altitude_kd = g.number("altitude_kd", G.altitude_kd, 0, kInf);
    g.finish();
  } else c.node("gains");
  cc.model = s.vehicle;
  if (c.has("model")) {
    cc.model = read_vehicle(c.node("model"), c, "model", base_dir);
    cc.model_mismatch = true;
  } else c.node("model");
  check_whole_period(c, "rate", 1.0 / cc.rate, s.time_step, "the controller");
  if (own.parse) cc.options = own.parse(&c, s);
  c.finish();
}

}  // namespace

void check_whole_period(const MapReader& r, const std::string& key, double period, double h, const std::string& what) {
  const double n = period / h;
  if (std::abs(n - std::round(n)) > 1e-6 * n || std::round(n) < 1)
    r.fail(key, what + " period " + num(period) + " s is not a whole multiple of time_step " + num(h) + " s");
}

namespace {

/// `setpoints:`: force (N), contact_yaw (rad), altitude (m), lateral (m), each a schedule.
void read_setpoints(const MapReader& r, Scenario& s) {
  if (r.has("setpoints")) {
    const MapReader p = r.map("setpoints");
    s.setpoints.force = read_schedule(p, "force", 2.0, 0.0, 1e4);
    s.setpoints.contact_yaw = read_schedule(p, "contact_yaw", 0.0, -1.5, 1.5);
    s.setpoints.altitude = read_schedule(p, "altitude", 0.0, -s.vehicle.contact_distance, s.vehicle.contact_distance);
    s.setpoints.lateral = read_schedule(p, "lateral", 0.0, -1e3, 1e3);
    p.finish();
  } else r.node("setpoints");
}

/// `disturbance:`: one of power_dbw (dBW per sample), sigma (rad/s^2) or density
/// ((rad/s^2)^2/Hz), and the axes it acts on; resolved to a per-sample sigma.
void read_disturbance(const MapReader& r, Scenario& s) {
  const double h = s.time_step;
  if (r.has("disturbance")) {
    const MapReader d = r.map("disturbance");
    int given = 0;
    double sigma = 0;
    for (const char* k : {"power_dbw", "sigma", "density"}) {
      if (!d.has(k)) {
        d.node(k);
        continue;
      }
      ++given;
      s.disturbance.kind = k;
      if (std::string(k) == "power_dbw") {
        s.disturbance.value = d.number(k, 0, -200, 80);
        sigma = sigma_from_dbw(s.disturbance.value);
      } else if (std::string(k) == "sigma") {
        s.disturbance.value = d.number(k, 0, 0, 1e6);
        sigma = s.disturbance.value;
      } else {
        s.disturbance.value = d.number(k, 0, 0, 1e6);
        sigma = sigma_from_density(s.disturbance.value, h);
      }
    }
    if (given > 1) d.fail("sigma", "give one of power_dbw (dBW per sample), sigma (rad/s^2) or density ((rad/s^2)^2/Hz)");
    std::vector<std::string> axes{"contact_yaw", "contact_pitch", "roll", "pitch"};
    if (d.has("axes")) {
      const YAML::Node a = d.node("axes");
      if (!a.IsSequence()) d.fail("axes", "must be a list of axis names");
      axes.clear();
      for (const auto& e : a) {
        const std::string name = e.IsScalar() ? e.Scalar() : "";
        if (name != "contact_yaw" && name != "contact_pitch" && name != "roll" && name != "pitch")
          d.fail_at(e, "axes", "axis must be one of contact_yaw, contact_pitch, roll, pitch");
        axes.push_back(name);
      }
    } else d.node("axes");
    for (const auto& a : axes) {
      if (a == "contact_yaw") s.disturbance.sigma.contact_yaw = sigma;
      if (a == "contact_pitch") s.disturbance.sigma.contact_pitch = sigma;
      if (a == "roll") s.disturbance.sigma.roll = sigma;
      if (a == "pitch") s.disturbance.sigma.pitch = sigma;
    }
    d.finish();
  } else r.node("disturbance");
}

/// `initial:`: the initial state by its timeseries.csv names (rad, rad/s); the pitch, unless
/// given, that holds the force setpoint at t = 0 (eq. 10).
void read_initial(const MapReader& r, Scenario& s) {
  if (r.has("initial")) {
    const MapReader i = r.map("initial");
    const auto& names = state_names();
    for (size_t k = 0; k < names.size(); ++k) s.initial[static_cast<int>(k)] = i.number(names[k], 0.0, -10, 10);
    s.initial_pitch_given = i.has("pitch");
    i.finish();
  } else r.node("initial");
  if (!s.initial_pitch_given) s.initial[kPitch] = pitch_for_force(s.vehicle, s.setpoints.force(0.0));
}

/// `output:`: the time series' rate (Hz, a whole multiple of the step) and whether to plot.
void read_output(const MapReader& r, Scenario& s) {
  const double h = s.time_step;
  if (r.has("output")) {
    const MapReader o = r.map("output");
    s.output.rate = o.number("rate", s.output.rate, 0, 1.0 / h);
    s.output.plots = o.boolean("plots", s.output.plots);
    if (s.output.rate > 0) check_whole_period(o, "rate", 1.0 / s.output.rate, h, "the output");
    o.finish();
  } else r.node("output");
}

}  // namespace

Scenario parse_scenario(const YAML::Node& root, const YamlOrigin& origin, const std::string& base_dir) {
  const MapReader r(root, origin, "");
  Scenario s;
  s.file = origin.file;
  s.name = r.string("name", origin.file.empty() ? "scenario" : fs::path(origin.file).stem().string());
  s.description = r.string("description", "");
  s.duration = r.positive("duration", s.duration);
  s.time_step = r.number("time_step", s.time_step, 1e-6, 0.1);
  if (s.duration / s.time_step > 1e10) r.fail("duration", "more than 1e10 plant steps: refused");
  s.plant = r.choice("plant", s.plant, plant_names());
  s.integrator = r.choice("integrator", "euler", {"euler", "rk4"}) == "rk4" ? Integrator::rk4 : Integrator::euler;
  s.vehicle = read_vehicle(r.node("vehicle"), r, "vehicle", base_dir);
  s.saturation = r.boolean("saturation", s.saturation);
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  s.divergence_angle = r.number("divergence_angle", s.divergence_angle, 1e-3, 3.2);

  const double h = s.time_step;
  if (r.has("controller")) parse_controller(r.map("controller"), s, base_dir);
  else {
    r.node("controller");
    s.controller.model = s.vehicle;
    check_whole_period(r, "time_step", 1.0 / s.controller.rate, h, "the controller");
    if (const ControllerModule& own = controller_of(s); own.parse) s.controller.options = own.parse(nullptr, s);
  }

  read_setpoints(r, s);
  read_disturbance(r, s);
  read_initial(r, s);
  read_output(r, s);

  // The plant's own keys, read by its module; another plant's keys say whose they are.
  const PlantModule& plant = plant_of(s);
  for (const auto& m : registered_plants())
    for (const auto& k : m.keys)
      if (m.name != plant.name && r.has(k) && std::find(plant.keys.begin(), plant.keys.end(), k) == plant.keys.end()) {
        // Every plant that owns the key (spring2d and spring3d share some).
        r.fail(k, "applies only to plant: " + plant_names_where([&k](const PlantModule& o) {
                    return std::find(o.keys.begin(), o.keys.end(), k) != o.keys.end();
                  }));
      }
  if (plant.parse) s.plant_options = plant.parse(r, s);
  r.finish();

  resolve_gains(s);  // no scenario leaves the parser with unset gains

  // Valid but worth a warning: a force the motors cannot hold (eq. 10).
  const double f_max = s.setpoints.force.max();
  if (pitch_for_force(s.controller.model, f_max) >= max_pitch(s.vehicle))
    s.warnings.push_back("force setpoint " + num(f_max) + " N needs pitch " +
                         num(pitch_for_force(s.controller.model, f_max)) + " rad, beyond eq. 10's limit " +
                         num(max_pitch(s.vehicle)) + " rad: the motors will saturate");
  return s;
}

YAML::Node load_scenario_tree(const std::string& path, const std::vector<std::string>& sets, YamlOrigin* origin) {
  YAML::Node root = load_yaml_file(path);
  *origin = YamlOrigin{path, {}};
  if (!root.IsMap())
    throw InputError(path, yaml_line(root), "",
                     root.IsNull() ? "is empty: a scenario is a map of keys" : "a scenario must be a map of keys");
  apply_overrides(root, sets, origin);
  return root;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets) {
  YamlOrigin origin;
  const YAML::Node root = load_scenario_tree(path, sets, &origin);
  return parse_scenario(root, origin, fs::path(path).parent_path().string());
}

ContactYawDesign resolve_gains(Scenario& s) {
  auto& cc = s.controller;
  ContactYawDesign d = design_contact_yaw(cc.model, cc.design);
  if (cc.K) {
    d.K = *cc.K;
    d.N = cc.N ? *cc.N : Eigen::Matrix2d(Eigen::Vector2d(d.K(0, 0), d.K(1, 0)).asDiagonal());
    d.model_source += "; K given";
    d.status = RiccatiStatus::ok;
    d.message.clear();
  } else if (!d.ok()) {
    throw InputError(s.file, 0, "controller.lqr", "the contact-yaw LQR design failed: " + d.message);
  }
  cc.gains.K = d.K;
  cc.gains.N = d.N;
  cc.gains_resolved = true;
  cc.resolved_design = d;
  if (const ControllerModule* m = find_controller(cc.type); m && m->check_gains) m->check_gains(s);
  return d;
}

}  // namespace wallpush
