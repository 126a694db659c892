// wallpush/run.cpp: controller factory, rigid run and the rigid plant's registry entry, summary JSON and standard plots.
#include "wallpush/run.hpp"

#include <stdexcept>

#include "wallpush/design.hpp"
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
  m.extra_columns = RigidPlant::kExtraColumns.size();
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
  for (const auto& [k, v] : r.plant_metrics) j[k] = v;
  j["design"] = {{"theta_bar", d.theta_bar}, {"thrust", d.thrust}, {"K", matrix_json(d.K)}, {"N", matrix_json(d.N)},
                 {"model", d.model_source}};
  j["units"] = "SI: s, rad, rad/s, N, N m; *_fraction in [0, 1]";
  j["warnings"] = s.warnings;
  return j;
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
