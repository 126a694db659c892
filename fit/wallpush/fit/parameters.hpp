// wallpush/fit/parameters.hpp: the identified parameters, each free or fixed, with its
// starting value, and the model they belong to. Mass and contact distance come from the vehicle
// file (never fitted).
//
// Models (`wallpush fit --model`): `report`, the report's rigid model (eqs. 8, 15, 18, pitch):
// inertia_roll, inertia_pitch, inertia_contact_yaw, inertia_contact_pitch and the four command
// scales; `multibody`, the exact model (multibody_model.hpp): the body's principal inertias
// inertia_roll, inertia_pitch, inertia_yaw, the scales held fixed. Both: mu_static, mu_kinetic.
//
// Parameter YAML (`--params FILE`), every key optional:
//   inertia_roll: {initial: 0.03}        # free, starting value
//   inertia_contact_pitch: {fixed: 0.378} # held at this value
//   thrust_scale: {initial: 30}           # N per logged unit (normalised commands)
// Command line: --fix name=value, --free name.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "wallpush/vehicle.hpp"

namespace wallpush::fit {

/// The parameters, in this order everywhere.
enum Param : int {
  kInertiaRoll = 0,       ///< I_phi, kg m^2
  kInertiaPitch,          ///< I_theta, kg m^2
  kInertiaContactYaw,     ///< I_Psi, kg m^2
  kInertiaContactPitch,   ///< I_Theta, kg m^2
  kMuStatic,              ///< mu_s (dimensionless)
  kMuKinetic,             ///< mu_k (dimensionless)
  kThrustScale,           ///< N per logged thrust unit
  kTorqueRollScale,       ///< N m per logged unit
  kTorquePitchScale,      ///< N m per logged unit
  kTorqueYawScale,        ///< N m per logged unit
  kInertiaYaw,            ///< I_psi, the body's yaw principal inertia, kg m^2 (multibody model)
  kParamCount
};

/// The model a fit identifies.
enum class FitModel {
  report,     ///< the report's rigid model (rigid_model.hpp)
  multibody,  ///< the exact multibody model (multibody_model.hpp)
};
/// "report" or "multibody".
std::string_view fit_model_name(FitModel m);
/// The model called `name`; InputError (key --model) listing the valid names otherwise.
FitModel fit_model_from_name(const std::string& name);
/// The parameters of a model, in fit.json's order (the report's: every one but inertia_yaw).
const std::vector<int>& model_parameters(FitModel m);
/// True when parameter p belongs to model m.
bool model_has_parameter(FitModel m, int p);

/// Name as in fit.json and the parameter YAML.
std::string_view param_name(int p);
/// The parameter called `name`, or -1.
int param_from_name(std::string_view name);
/// Unit for messages and plots.
std::string_view param_unit(int p);

/// One parameter's setting.
struct ParamSetting {
  double initial = 1.0;  ///< starting (or fixed) value, SI
  bool fixed = false;
};

/// All settings.
struct FitParameters {
  FitModel model = FitModel::report;  ///< which model the parameters are those of
  std::array<ParamSetting, kParamCount> p;
  ParamSetting& operator[](int i) { return p[static_cast<std::size_t>(i)]; }
  const ParamSetting& operator[](int i) const { return p[static_cast<std::size_t>(i)]; }
};

/// Defaults: inertias free from section 3's formulas for the vehicle (or its overrides),
/// friction free, scales fixed at 1 (the log in N and N m).
FitParameters default_parameters(const VehicleParams& v, FitModel model = FitModel::report);
/// Applies a parameter YAML (strict: only the model's parameters are keys).
void apply_parameter_file(const std::string& path, FitParameters* p);
/// Applies --fix name=value and --free name (InputError naming the option on a bad entry, on a
/// parameter of another model, or on --free of a scale with the multibody model).
void apply_parameter_options(const std::vector<std::string>& fix, const std::vector<std::string>& free,
                             FitParameters* p);

}  // namespace wallpush::fit
