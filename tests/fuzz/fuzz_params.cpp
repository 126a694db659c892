// tests/fuzz/fuzz_params.cpp: libFuzzer target for the fit's parameter YAML (`wallpush fit
// --params FILE`; fit/wallpush/fit/parameters.hpp apply_parameter_file) over the defaults of the
// shipped report vehicle, for both models. An accepted file leaves every parameter of the model
// with a positive finite value, the multibody model's command scales fixed, and the parameters
// of the other model as they were.
#include <cmath>
#include <string>

#include "fuzz_yaml.hpp"
#include "wallpush/fit/parameters.hpp"

namespace {

using namespace wallpush;

/// The shipped report vehicle, read once.
const VehicleParams& report_vehicle() {
  static const VehicleParams v = load_vehicle_file(std::string(WALLPUSH_SCENARIOS) + "/vehicles/report-quadrotor.yaml");
  return v;
}

/// apply_parameter_file for `model` and the promises of an accepted file.
void check(const std::string& path, fit::FitModel model) {
  const fit::FitParameters before = fit::default_parameters(report_vehicle(), model);
  fit::FitParameters p = before;
  if (!fuzz::accepts([&] { fit::apply_parameter_file(path, &p); })) return;
  if (p.model != model) fuzz::broken("the parameter file changed the model");
  for (int i = 0; i < fit::kParamCount; ++i) {
    if (!fit::model_has_parameter(model, i)) {
      if (p[i].initial != before[i].initial || !p[i].fixed) fuzz::broken("a parameter of another model changed");
      continue;
    }
    if (!(std::isfinite(p[i].initial) && p[i].initial > 0)) fuzz::broken("a parameter's value not positive and finite");
    if (model == fit::FitModel::multibody && i >= fit::kThrustScale && i <= fit::kTorqueYawScale && !p[i].fixed)
      fuzz::broken("a free command scale with the multibody model");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_file("params.yaml", data, size);
  check(path, fit::FitModel::report);
  check(path, fit::FitModel::multibody);
  return 0;
}
