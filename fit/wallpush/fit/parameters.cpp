// wallpush/fit/parameters.cpp: parameter names, defaults and settings.
#include "wallpush/fit/parameters.hpp"

#include <algorithm>
#include <limits>

#include "wallpush/error.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::fit {

namespace {
constexpr std::array<std::string_view, kParamCount> kNames{
    "inertia_roll", "inertia_pitch", "inertia_contact_yaw", "inertia_contact_pitch", "mu_static", "mu_kinetic",
    "thrust_scale", "torque_roll_scale", "torque_pitch_scale", "torque_yaw_scale", "inertia_yaw"};
constexpr std::array<std::string_view, kParamCount> kUnits{"kg m^2", "kg m^2",   "kg m^2",   "kg m^2",   "1",     "1",
                                                           "N/unit", "N m/unit", "N m/unit", "N m/unit", "kg m^2"};

bool is_scale(int p) { return p >= kThrustScale && p <= kTorqueYawScale; }

/// "a, b, c": the names of a model's parameters, for messages.
std::string name_list(FitModel m) {
  std::string s;
  for (int p : model_parameters(m)) s += (s.empty() ? "" : ", ") + std::string(param_name(p));
  return s;
}

/// InputError (key `option`) when parameter i is not one of the model's.
void require_model_parameter(FitModel m, int i, const char* option) {
  if (!model_has_parameter(m, i))
    throw InputError("", 0, option,
                     "'" + std::string(param_name(i)) + "' is not a parameter of --model " + std::string(fit_model_name(m)) +
                         " (its parameters: " + name_list(m) + ")");
}

constexpr const char* kMultibodyScales =
    "--model multibody holds the command scales fixed (give a known scale with --fix or {fixed: v})";
}  // namespace

std::string_view param_name(int p) { return kNames[static_cast<std::size_t>(p)]; }
std::string_view param_unit(int p) { return kUnits[static_cast<std::size_t>(p)]; }

std::string_view fit_model_name(FitModel m) { return m == FitModel::report ? "report" : "multibody"; }

FitModel fit_model_from_name(const std::string& name) {
  for (FitModel m : {FitModel::report, FitModel::multibody})
    if (fit_model_name(m) == name) return m;
  throw InputError("", 0, "--model", "must be one of report, multibody, not '" + name + "'");
}

const std::vector<int>& model_parameters(FitModel m) {
  static const std::vector<int> report{kInertiaRoll, kInertiaPitch,    kInertiaContactYaw, kInertiaContactPitch,
                                       kMuStatic,    kMuKinetic,       kThrustScale,       kTorqueRollScale,
                                       kTorquePitchScale, kTorqueYawScale};
  static const std::vector<int> multibody{kInertiaRoll,     kInertiaPitch,     kInertiaYaw,    kMuStatic,      kMuKinetic,
                                          kThrustScale,     kTorqueRollScale,  kTorquePitchScale, kTorqueYawScale};
  return m == FitModel::report ? report : multibody;
}

bool model_has_parameter(FitModel m, int p) {
  const auto& ps = model_parameters(m);
  return std::find(ps.begin(), ps.end(), p) != ps.end();
}

int param_from_name(std::string_view name) {
  for (int i = 0; i < kParamCount; ++i)
    if (kNames[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

FitParameters default_parameters(const VehicleParams& v, FitModel model) {
  FitParameters f;
  f.model = model;
  const Inertias I = inertias(v);
  f[kInertiaRoll].initial = I.roll;
  f[kInertiaPitch].initial = I.pitch;
  f[kInertiaContactYaw].initial = I.contact_yaw;
  f[kInertiaContactPitch].initial = I.contact_pitch;
  f[kInertiaYaw].initial = I.yaw;
  f[kMuStatic].initial = kDefaultStaticFriction;
  f[kMuKinetic].initial = kDefaultKineticFriction;
  for (int s = kThrustScale; s <= kTorqueYawScale; ++s) f[s] = {1.0, true};
  for (int p = 0; p < kParamCount; ++p)
    if (!model_has_parameter(model, p)) f[p].fixed = true;  // not the model's: never fitted
  return f;
}

void apply_parameter_file(const std::string& path, FitParameters* p) {
  const YAML::Node root = load_yaml_file(path);
  const YamlOrigin origin{path, {}};
  const MapReader r(root, origin, "");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i : model_parameters(p->model)) {
    const std::string key(param_name(i));
    if (!r.has(key)) {
      r.node(key);
      continue;
    }
    const MapReader m = r.map(key);
    if (m.has("fixed") && m.has("initial")) m.fail("fixed", "give either `initial` (free) or `fixed`, not both");
    if (m.has("fixed")) (*p)[i] = {m.number("fixed", 0, -kInf, kInf), true};
    else m.node("fixed");
    if (m.has("initial")) (*p)[i] = {m.number("initial", 0, -kInf, kInf), false};
    else m.node("initial");
    m.finish();
    if (!((*p)[i].initial > 0)) m.fail((*p)[i].fixed ? "fixed" : "initial", "must be > 0");
    if (p->model == FitModel::multibody && is_scale(i) && !(*p)[i].fixed) m.fail("initial", kMultibodyScales);
  }
  r.finish();
}

void apply_parameter_options(const std::vector<std::string>& fix, const std::vector<std::string>& free,
                             FitParameters* p) {
  for (const auto& f : fix) {
    const auto eq = f.find('=');
    const int i = param_from_name(f.substr(0, eq));
    if (eq == std::string::npos || i < 0)
      throw InputError("", 0, "--fix", "expected name=value with a parameter name, got '" + f + "'");
    require_model_parameter(p->model, i, "--fix");
    double v = 0;
    try {
      v = std::stod(f.substr(eq + 1));
    } catch (const std::exception&) {
      throw InputError("", 0, "--fix", "'" + f.substr(eq + 1) + "' is not a number");
    }
    if (!(v > 0)) throw InputError("", 0, "--fix", "values must be > 0");
    (*p)[i] = {v, true};
  }
  for (const auto& f : free) {
    const int i = param_from_name(f);
    if (i < 0) throw InputError("", 0, "--free", "unknown parameter '" + f + "'");
    require_model_parameter(p->model, i, "--free");
    if (p->model == FitModel::multibody && is_scale(i)) throw InputError("", 0, "--free", kMultibodyScales);
    (*p)[i].fixed = false;
  }
}

}  // namespace wallpush::fit
