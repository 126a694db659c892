// wallpush/run.cpp: controller factory, rigid run and the rigid plant's registry entry, summary JSON and standard plots.
#include "wallpush/run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wallpush/design.hpp"
#include "wallpush/error.hpp"
#include "wallpush/lockstep.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_plant.hpp"

namespace wallpush {

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  const ControllerModule& m = controller_of(s);
  if (m.uses_contact_gains && !s.controller.gains_resolved)
    throw std::logic_error("make_controller: the scenario's contact gains are not resolved (call resolve_gains)");
  return m.make(s);
}

RunSummary run_rigid(const Scenario& s, SampleSink* sink, Controller* controller) {
  const RigidPlant plant(s.vehicle, s.integrator);
  return run_scenario(s, plant, s.initial, sink, controller);
}

PlantModule rigid_plant_module() {
  PlantModule m;
  m.name = "rigid";
  m.description = "the report's rigid model (eqs. 1-18): arm rigidly attached at the contact point";
  m.run = run_rigid;
  m.columns = RigidPlant::kExtraColumns;
  m.contact_yaw_linearisation = contact_yaw_model;  // eq. 17: `lqr.model: report`
  m.lockstep = rigid_lockstep;
  return m;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < M.cols(); ++k) row.push_back(M(i, k));
    j.push_back(row);
  }
  return j;
}

nlohmann::json summary_json(const Scenario& s, const RunSummary& r, const ContactYawDesign& d,
                            const std::string& plant_name) {
  using nlohmann::json;
  const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json j;
  j["scenario"] = s.name;
  j["plant"] = plant_name;
  j["controller"] = s.controller.type;
  j["stable"] = r.stable;
  j["diverged_at"] = opt(r.diverged_at);
  j["divergence_reason"] = r.stable ? json(nullptr) : json(r.divergence_reason);
  j["failure"] = r.failure ? json{{"quantity", r.failure->quantity}, {"time", r.failure->time}, {"source", r.failure->source}}
                           : json(nullptr);
  j["interrupted"] = r.interrupted;
  j["max_abs_contact_yaw"] = r.max_abs_contact_yaw;
  j["max_abs_roll"] = r.max_abs_roll;
  j["max_abs_contact_pitch"] = r.max_abs_contact_pitch;
  j["settling_time_contact_yaw"] = opt(r.settling_time_contact_yaw);
  j["contact_force"] = {{"mean", r.force_mean}, {"min", r.force_min}, {"max", r.force_max}};
  j["saturation_fraction"] = r.saturation_fraction;
  j["first_saturation_at"] = opt(r.first_saturation_at);
  j["steps"] = r.steps;
  j["simulated_time_s"] = r.simulated_time;
  j["wall_time_s"] = r.wall_time_s;
  j["steps_per_second"] = r.wall_time_s > 0 ? static_cast<double>(r.steps) / r.wall_time_s : 0.0;
  j["seed"] = s.seed;
  for (const PlantMetric& m : r.plant_metrics) j[std::string(m.spec.name)] = m.value;
  j["design"] = {{"theta_bar", d.theta_bar}, {"thrust", d.thrust}, {"K", matrix_json(d.K)}, {"N", matrix_json(d.N)},
                 {"model", d.model_source}};
  j["units"] = "SI: s, rad, rad/s, N, N m; *_fraction in [0, 1]";
  j["warnings"] = s.warnings;
  return j;
}

DesignInputs design_inputs(double force_lo, double force_hi, const std::vector<double>& q,
                           const std::vector<double>& r, const std::string& model) {
  DesignInputs in;
  if (!(force_lo > 0 && force_hi >= force_lo))
    throw InputError("", 0, "--force-range", "must be LO HI in N with 0 < LO <= HI");
  in.force_lo = force_lo;
  in.force_hi = force_hi;
  if (q.size() != 4) throw InputError("", 0, "--Q", "must be the 4 diagonal weights of [Psi, Psi', phi, phi']");
  if (r.size() != 2) throw InputError("", 0, "--R", "must be the 2 diagonal weights of [tau_phi, tau_psi]");
  for (double x : q)
    if (!(x >= 0)) throw InputError("", 0, "--Q", "diagonal weights must be >= 0");
  for (double x : r)
    if (!(x > 0)) throw InputError("", 0, "--R", "diagonal weights must be > 0");
  in.Q = Eigen::Vector4d(q[0], q[1], q[2], q[3]).asDiagonal();
  in.R = Eigen::Vector2d(r[0], r[1]).asDiagonal();
  const auto models = design_model_names();
  if (std::find(models.begin(), models.end(), model) == models.end()) {
    std::string list;
    for (const auto& m : models) list += (list.empty() ? "" : ", ") + m;
    throw InputError("", 0, "--model", "must be one of " + list + ", not '" + model + "'");
  }
  in.model = model;
  return in;
}

nlohmann::json design_json(const ContactYawDesign& d, const std::string& vehicle) {
  nlohmann::json j;
  j["theta_bar"] = d.theta_bar;
  j["thrust"] = d.thrust;
  j["A"] = matrix_json(d.A);
  j["B"] = matrix_json(d.B);
  j["Q"] = matrix_json(d.Q);
  j["R"] = matrix_json(d.R);
  j["K"] = matrix_json(d.K);
  j["N"] = matrix_json(d.N);
  j["closed_loop_poles"] = nlohmann::json::array();
  for (int i = 0; i < d.closed_loop_poles.size(); ++i)
    j["closed_loop_poles"].push_back({d.closed_loop_poles[i].real(), d.closed_loop_poles[i].imag()});
  j["riccati_residual"] = d.riccati_residual;
  j["model"] = d.model_source;
  j["vehicle"] = vehicle;
  j["units"] = "theta_bar rad, thrust N; x = [Psi rad, Psi' rad/s, phi rad, phi' rad/s], u = [tau_phi, tau_psi] N m";
  return j;
}

TimeSeriesSize time_series_size(const Scenario& s) {
  if (s.output.rate <= 0) return {};
  return {std::floor(s.duration * s.output.rate + 1e-9) + 1,
          static_cast<double>(common_columns().size() + plant_of(s).columns.size())};
}

std::vector<PlotSpec> standard_plots(const Scenario& s) {
  const auto plot = [&](std::string file, std::string title, std::string ylabel,
                        std::vector<std::pair<std::string, std::string>> series) {
    PlotSpec p;
    p.file = std::move(file);
    p.title = s.name + ": " + std::move(title);
    p.ylabel = std::move(ylabel);
    p.series = std::move(series);
    return p;
  };
  return {plot("angles.png", "contact yaw, roll and contact pitch (figs. 10, 11)", "angle (rad)",
               {{"contact_yaw", "contact yaw {/Symbol Y}"},
                {"setpoint_contact_yaw", "contact yaw setpoint"},
                {"roll", "roll {/Symbol f}"},
                {"contact_pitch", "contact pitch {/Symbol Q}"}}),
          plot("pitch.png", "pitch (figs. 11, 17)", "angle (rad)", {{"pitch", "pitch {/Symbol q}"}}),
          plot("contact_pitch.png", "contact pitch (fig. 12)", "angle (rad)",
               {{"contact_pitch", "contact pitch {/Symbol Q}"}}),
          plot("force.png", "force on the wall (fig. 18)", "force (N)",
               {{"force_normal", "normal (x, into the wall)"},
                {"force_lateral", "lateral (y)"},
                {"force_vertical", "vertical (z)"},
                {"setpoint_force", "force setpoint"}}),
          plot("commands.png", "delivered torques", "torque (N m)",
               {{"torque_roll", "{/Symbol t}_{/Symbol f}"},
                {"torque_pitch", "{/Symbol t}_{/Symbol q}"},
                {"torque_yaw", "{/Symbol t}_{/Symbol y}"}})};
}

}  // namespace wallpush
