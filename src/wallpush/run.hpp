// wallpush/run.hpp: one scenario run, from a validated Scenario to its summary: builds the
// controller, mixer and seeded disturbance, and runs the loop on the plant it is given
// (the program picks the plant: rigid here, spring2d from sim2d/).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "wallpush/controller.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/output.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/simulation.hpp"

namespace wallpush {

/// The scenario's controller (gains must be resolved first, see resolve_gains).
std::unique_ptr<Controller> make_controller(const Scenario& s);

/// Runs the scenario on `plant` from state x0. Optional controller override (a user's own).
/// Polls interrupt_requested(): an interrupted run returns with `interrupted` set.
template <Plant P>
RunSummary run_scenario(const Scenario& s, const P& plant, typename P::State x0, SampleSink* sink,
                        Controller* controller = nullptr) {
  std::unique_ptr<Controller> own;
  if (!controller) {
    own = make_controller(s);
    controller = own.get();
  }
  const Mixer mixer(s.vehicle, s.saturation);
  DisturbanceSource dist(s.disturbance.sigma, s.seed);
  LoopConfig cfg = s.loop();
  cfg.stop = &interrupt_requested();
  return simulate(plant, std::move(x0), *controller, mixer, s.setpoints, dist, cfg, sink);
}

/// Runs on the rigid plant.
RunSummary run_rigid(const Scenario& s, SampleSink* sink, Controller* controller = nullptr);
/// Registry entry (registry.hpp): `plant: rigid`, no keys of its own, runs run_rigid.
PlantModule rigid_plant_module();

/// summary.json of a run (the design used, the metrics, timing).
nlohmann::json summary_json(const Scenario& s, const RunSummary& r, const ContactYawDesign& d,
                            const std::string& plant_name);

/// The size of a run's time series: its rows (0 at output.rate 0, which writes none) and columns
/// (the common ones and the plant's); what the program and Python check against disk and memory.
struct TimeSeriesSize {
  double rows = 0;
  double columns = 0;
};
TimeSeriesSize time_series_size(const Scenario& s);

/// The report-style plots (figs. 10-12, 17, 18) drawn for every run.
std::vector<PlotSpec> standard_plots(const Scenario& s);

/// Matrix as nested JSON arrays (rows).
nlohmann::json matrix_json(const Eigen::MatrixXd& M);

/// The inputs of a contact-yaw design as `wallpush design` takes them (and wallpush.design):
/// the force range LO HI (N, 0 < LO <= HI), the diagonals of Q (4, >= 0) and R (2, > 0) and the
/// model A and B come from (design_model_names()). Throws InputError naming the program's
/// option (--force-range, --Q, --R, --model).
DesignInputs design_inputs(double force_lo, double force_hi, const std::vector<double>& q,
                           const std::vector<double>& r, const std::string& model);
/// `wallpush design --json`'s object of a design `d` for the vehicle named `vehicle`.
nlohmann::json design_json(const ContactYawDesign& d, const std::string& vehicle);

}  // namespace wallpush
