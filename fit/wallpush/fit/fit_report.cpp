// wallpush/fit/fit_report.cpp: fit.json, plots and the identified vehicle file.
#include "wallpush/fit/fit_report.hpp"

#include "wallpush/error.hpp"  // format_number

#include <cmath>
#include <limits>
#include <sstream>

#include "wallpush/fit/multibody_fit.hpp"
#include "wallpush/fit/gmm.hpp"
#include "wallpush/output.hpp"

namespace wallpush::fit {

namespace fs = std::filesystem;

Identification identify(const logs::Log& log, const VehicleParams& vehicle, const FitParameters& params,
                        const InertiaFitOptions& io, const FrictionFitOptions& fo) {
  Identification id;
  id.inertia = params.model == FitModel::report ? fit_inertias(log, vehicle, params, io)
                                                : fit_multibody_inertias(log, vehicle, params, io);
  id.friction = fit_friction(log, params, fo);
  id.params = id.inertia.params;
  id.params[kMuStatic] = id.friction.mu_static;
  id.params[kMuKinetic] = id.friction.mu_kinetic;
  for (int p = 0; p < kParamCount; ++p)
    if (!model_has_parameter(params.model, p)) {
      ParamEstimate& e = id.params[static_cast<std::size_t>(p)];
      e = ParamEstimate{};
      e.value = e.lo = e.hi = params[p].initial;
      e.fixed = true;
      e.note = "not a parameter of the " + std::string(fit_model_name(params.model)) + " model";
    }
  id.warnings = log.warnings;
  for (const auto* w : {&id.inertia.warnings, &id.friction.warnings}) id.warnings.insert(id.warnings.end(), w->begin(), w->end());
  for (int p : model_parameters(params.model))
    if (!id.params[static_cast<std::size_t>(p)].identifiable && !id.params[static_cast<std::size_t>(p)].fixed)
      id.warnings.push_back(std::string(param_name(p)) + ": " + id.params[static_cast<std::size_t>(p)].note);
  const SpecificationTest& t = id.inertia.specification;
  if (t.rejected)
    id.warnings.push_back("the " + std::string(fit_model_name(params.model)) +
                          " model does not fit this log: the overidentification test rejects it (J = " +
                          format_number(t.statistic, 4) + ", " + std::to_string(t.df) + " degrees of freedom, p = " +
                          format_number(t.p_value, 2) + " < " + format_number(t.alpha, 2) +
                          "); its inertias are biased" +
                          (params.model == FitModel::report ? " (try --model multibody)" : ""));
  return id;
}

namespace {
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json fit_json(const Identification& id, const logs::Log& log) {
  nlohmann::json j;
  for (int p : model_parameters(id.inertia.model)) {
    const ParamEstimate& e = id.params[static_cast<std::size_t>(p)];
    j["parameters"][std::string(param_name(p))] = {
        {"value", number(e.value)},         {"std", number(e.fixed ? 0.0 : e.std)},
        {"ci95", {number(e.lo), number(e.hi)}}, {"identifiable", e.identifiable || e.fixed},
        {"dof", number(e.dof)},  // the std's effective degrees of freedom (gmm.hpp T2), 0: ci95 is -+ 1.96 std
        {"fixed", e.fixed},                 {"lower_bound", e.lower_bound},
        {"unit", std::string(param_unit(p))}, {"note", e.note}};
  }
  for (const auto& [k, v] : id.inertia.residual_rms) j["residual_rms"][k] = v;  // rad/s^2 (angles), N (force)
  if (id.friction.sliding_samples > 0) j["residual_rms"]["friction_lateral"] = id.friction.residual_rms;  // N
  j["samples"] = log.size();
  j["samples_used"] = id.inertia.samples;
  j["segments"] = log.segments.size();
  j["slip_events"] = id.friction.slip_events;
  j["sliding_samples"] = id.friction.sliding_samples;
  // (friction_fit.hpp F4) per event: s, |F_t| / F_n, rad in the wall plane (0 = +y, pi/2 = up).
  j["break_away_events"] = nlohmann::json::array();
  for (const auto& e : id.friction.events)
    j["break_away_events"].push_back({{"t", e.t}, {"ratio", e.ratio}, {"first_slip_direction", e.direction}});
  j["friction_plane"] = id.friction.planar ? "lateral (planar log)" : "wall plane (y, z)";
  j["converged"] = id.inertia.converged;
  j["solver"] = id.inertia.solver_message;
  j["rank"] = id.inertia.diagnostics.rank;
  j["free_parameters"] = id.inertia.diagnostics.free_parameters;
  j["singular_values"] = id.inertia.diagnostics.singular_values;
  j["flat_directions"] = id.inertia.diagnostics.flat_directions;
  j["correlated_pairs"] = id.inertia.diagnostics.correlated_pairs;
  j["model"] = std::string(fit_model_name(id.inertia.model));
  j["discretisation"] = discretisation_name(id.inertia.discretisation);  // inertia_fit.hpp D1, D2
  const SpecificationTest& t = id.inertia.specification;
  j["specification_test"] = {{"test", "Hansen J (overidentifying restrictions)"},
                             {"computed", t.computed},
                             {"instruments", t.instruments},
                             {"moments", t.moments},
                             {"parameters", t.parameters},
                             {"df", t.df},
                             {"blocks", t.blocks},
                             {"statistic", number(t.statistic)},
                             {"p_value", number(t.p_value)},
                             {"alpha", t.alpha},
                             {"rejected", t.rejected}};
  j["model_rejected"] = t.rejected;
  j["ignored_columns"] = log.ignored;
  j["warnings"] = id.warnings;
  j["source"] = log.source;
  return j;
}

void write_fit_outputs(const fs::path& dir, Identification& id, const logs::Log& log, const VehicleParams& vehicle,
                       const InertiaFitOptions& io, bool plots) {
  std::array<double, kParamCount> values{};
  for (int p = 0; p < kParamCount; ++p) values[static_cast<std::size_t>(p)] = id.params[static_cast<std::size_t>(p)].value;
  const AccelerationTrace tr = id.inertia.model == FitModel::report
                                    ? acceleration_trace(log, vehicle, values, io, 20000)
                                    : multibody_acceleration_trace(log, vehicle, values, io, 20000);
  {
    CsvSink csv(dir / "accelerations.csv");
    csv.columns(tr.names);
    for (const auto& r : tr.rows) csv.row(r);
    csv.close();
  }
  const std::vector<std::string> fcols{"slip_velocity", "ratio_measured", "ratio_fitted"};
  if (!id.friction.curve.empty()) {
    CsvSink csv(dir / "friction.csv");
    csv.columns(fcols);
    for (const auto& r : id.friction.curve) csv.row(r);
    csv.close();
  }
  if (plots) {
    std::vector<PlotSpec> ps;
    for (std::size_t a = 0; a < tr.axes.size(); ++a) {
      PlotSpec p;
      p.file = "acc_" + tr.axes[a] + ".png";
      p.title = "Measured and predicted " + tr.axes[a] + " acceleration (" + tr.equations[a] + ")";
      p.ylabel = "angular acceleration (rad/s^2)";
      p.series = {{tr.axes[a] + "_acc_measured", "measured (smoothed)"}, {tr.axes[a] + "_acc_predicted", "model, fitted inertia"}};
      ps.push_back(p);
    }
    std::string why = draw_plots(dir, "accelerations.csv", tr.names, ps);
    if (why.empty() && !id.friction.curve.empty()) {
      PlotSpec p;
      p.file = "friction.png";
      p.title = "Force ratio against slip velocity, with the fitted kinetic friction";
      p.xlabel = "slip velocity (m/s)";
      p.xcolumn = "slip_velocity";
      p.ylabel = "F_lat / F_n (1)";
      p.style = "points pointsize 0.3";
      p.series = {{"ratio_measured", "measured"}, {"ratio_fitted", "mu_k tanh(v / v_s)"}};
      why = draw_plots(dir, "friction.csv", fcols, {p});
    }
    if (!why.empty()) id.warnings.push_back(why);
  }
  write_json(dir / "fit.json", fit_json(id, log));
}

std::string vehicle_yaml(const VehicleParams& v, const Identification& id) {
  std::ostringstream o;
  o.precision(8);
  const Inertias I = inertias(v);
  const auto value = [&](int p, double fallback, bool* identified) {
    const ParamEstimate& e = id.params[static_cast<std::size_t>(p)];
    *identified = e.estimated && e.identifiable && std::isfinite(e.value);
    return *identified ? e.value : fallback;
  };
  bool ok = false;
  o << "# Vehicle written by `wallpush fit` from " << "the identified parameters (fit.json).\n";
  o << "name: " << v.name << "-identified\n";
  o << "mass: " << v.mass << "                 # kg (from the vehicle file, not fitted)\n";
  o << "arm_mass: " << v.arm_mass << "             # kg\n";
  o << "arm_length: " << v.arm_length << "           # m\n";
  o << "contact_distance: " << v.contact_distance << "     # m (not fitted)\n";
  o << "max_motor_thrust: " << v.max_motor_thrust << "     # N\n";
  o << "yaw_moment_coefficient: " << v.yaw_moment_coefficient << "   # m\n";
  o << "end_effector_mass: " << v.end_effector_mass << "    # kg\n";
  o << "inertia:                  # kg m^2\n";
  const bool exact = id.inertia.model == FitModel::multibody;
  using Row = std::pair<const char*, std::pair<int, double>>;
  const std::vector<Row> rows =
      exact ? std::vector<Row>{{"roll", {kInertiaRoll, I.roll}}, {"pitch", {kInertiaPitch, I.pitch}}, {"yaw", {kInertiaYaw, I.yaw}}}
            : std::vector<Row>{{"roll", {kInertiaRoll, I.roll}},
                               {"pitch", {kInertiaPitch, I.pitch}},
                               {"contact_yaw", {kInertiaContactYaw, I.contact_yaw}},
                               {"contact_pitch", {kInertiaContactPitch, I.contact_pitch}}};
  for (const auto& [key, pi] : rows) {
    const double x = value(pi.first, pi.second, &ok);
    o << "  " << key << ": " << x << (ok ? "   # identified" : "   # not identified: vehicle's value") << "\n";
  }
  if (exact)
    o << "  # contact_yaw, contact_pitch: not written; the simulator derives them (yaw + m r^2, pitch + m r^2)\n";
  else
    o << "  yaw: " << I.yaw << "   # not fitted\n";
  bool ks = false, kk = false;
  const double ms = value(kMuStatic, 0, &ks), mk = value(kMuKinetic, 0, &kk);
  if (ks && kk && mk <= ms) o << "friction:\n  static: " << ms << "   # mu_s (identified)\n  kinetic: " << mk << "   # mu_k (identified)\n";
  else o << "# friction: not written (mu_static and mu_kinetic were not both identified)\n";
  return o.str();
}

}  // namespace wallpush::fit
