// wallpush/fit/parameters.cpp: parameter names, defaults and settings.
#include "wallpush/fit/parameters.hpp"

#include <limits>

#include "wallpush/error.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::fit {

namespace {
constexpr std::array<std::string_view, kParamCount> kNames{
    "inertia_roll", "inertia_pitch", "inertia_contact_yaw", "inertia_contact_pitch", "mu_static", "mu_kinetic",
    "thrust_scale", "torque_roll_scale", "torque_pitch_scale", "torque_yaw_scale"};
constexpr std::array<std::string_view, kParamCount> kUnits{"kg m^2", "kg m^2", "kg m^2", "kg m^2", "1",
                                                           "1",      "N/unit", "N m/unit", "N m/unit", "N m/unit"};
}  // namespace

std::string_view param_name(int p) { return kNames[static_cast<std::size_t>(p)]; }
std::string_view param_unit(int p) { return kUnits[static_cast<std::size_t>(p)]; }

int param_from_name(std::string_view name) {
  for (int i = 0; i < kParamCount; ++i)
    if (kNames[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

FitParameters default_parameters(const VehicleParams& v) {
  FitParameters f;
  const Inertias I = inertias(v);
  f[kInertiaRoll].initial = I.roll;
  f[kInertiaPitch].initial = I.pitch;
  f[kInertiaContactYaw].initial = I.contact_yaw;
  f[kInertiaContactPitch].initial = I.contact_pitch;
  f[kMuStatic].initial = kDefaultStaticFriction;
  f[kMuKinetic].initial = kDefaultKineticFriction;
  for (int s = kThrustScale; s <= kTorqueYawScale; ++s) f[s] = {1.0, true};
  return f;
}

void apply_parameter_file(const std::string& path, FitParameters* p) {
  const YAML::Node root = load_yaml_file(path);
  const YamlOrigin origin{path, {}};
  const MapReader r(root, origin, "");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kParamCount; ++i) {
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
    (*p)[i].fixed = false;
  }
}

}  // namespace wallpush::fit
