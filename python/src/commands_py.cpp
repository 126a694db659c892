// python/src/commands_py.cpp: the program's commands for Python (commands_py.hpp): each one
// the library call the program makes (commands/), its keywords read through the command's option
// schema, run with the GIL released and Ctrl-C as KeyboardInterrupt.
#include "commands_py.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <tuple>

#include "interrupt_py.hpp"
#include "options_py.hpp"
#include "py_controller.hpp"
#include "wallpush/commands/design_command.hpp"
#include "wallpush/commands/fit_command.hpp"
#include "wallpush/commands/inspect_command.hpp"
#include "wallpush/commands/run_command.hpp"
#include "wallpush/commands/sweep_command.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/run.hpp"

namespace wallpush::python {

// ---------------------------------------------------------------------------------------------
// Scenarios and runs.

/// load_scenario: the validated scenario tree, after the overrides, as plain data; a file's gets
/// its `name` (the file stem unless given), so that running the dict gives the file's summary.
py::dict load_scenario_py(py::handle scenario, const std::vector<std::string>& sets) {
  ScenarioSource src = read_source(scenario, sets);
  const Scenario s = parse_source(src);  // the same validation as a run's
  if (const YAML::Node& root = src.root; !root["name"]) {
    YAML::Node name(s.name);
    name.SetTag("!");
    src.root["name"] = name;
  }
  return from_yaml(src.root);
}

namespace {

/// A SampleSink keeping every column in memory (the numbers timeseries.csv would hold).
struct ColumnSink : SampleSink {
  std::size_t expected_rows = 0;  ///< reserved per column
  std::vector<std::string> names;
  std::vector<std::vector<double>> data;
  void columns(const std::vector<std::string>& n) override {
    names = n;
    data.assign(n.size(), {});
    for (auto& c : data) c.reserve(expected_rows);
  }
  void row(std::span<const double> v) override {
    for (std::size_t i = 0; i < v.size(); ++i) data[i].push_back(v[i]);
  }
};

/// Re-raises a Python controller's exception that ended the run, with its traceback, the run's
/// summary as `wallpush_summary` and a note saying when the run ended.
[[noreturn]] void raise_controller_failure(std::shared_ptr<py::error_already_set> e, const RunSummary& r,
                                           const nlohmann::json& summary) {
  try {
    e->value().attr("wallpush_summary") = from_json(summary);
    e->value().attr("add_note")("wallpush: the run ended at t = " + format_number(r.failure->time) + " s: " +
                                r.failure->quantity + " (" + r.failure->source + ")");
  } catch (py::error_already_set&) {  // an exception type that takes no attributes: as it is
  }
  throw *e;
}

}  // namespace

py::tuple run_py(py::handle scenario, const std::vector<std::string>& sets, Controller* controller, py::dict options) {
  commands::RunRequest req;
  apply_options(req, commands::run_options(), options, "wallpush.run");
  const Scenario s = parse_source(read_source(scenario, sets));
  ColumnSink sink;
  sink.expected_rows = commands::rows_in_memory(s);
  auto* py_controller = dynamic_cast<PyController*>(controller);
  commands::RunHooks hooks;
  hooks.controller = controller;
  hooks.sink = &sink;
  hooks.write_folder = !req.out.empty();
  // A Python exception inside the controller's update ends the run: nothing is published, the
  // exception is raised with the run's summary.
  struct ControllerFailed {};
  std::shared_ptr<py::error_already_set> failure;
  RunSummary failed;
  nlohmann::json failed_json;
  hooks.before_publish = [&](const commands::RunOutcome& o) {
    if (!py_controller || !py_controller->pending || !o.summary.failure) return;
    failure = std::move(py_controller->pending);
    failed = o.summary;
    failed_json = o.json;
    throw ControllerFailed{};
  };
  commands::RunOutcome out;
  try {
    // Declared first, so that it runs last, with the GIL back: the controller's per-run caches go.
    const std::unique_ptr<PyController, void (*)(PyController*)> release_caches(
        py_controller, [](PyController* c) { c->release_call_cache(); });
    SigintGuard guard;
    py::gil_scoped_release release;
    out = commands::run_command(s, req, hooks);
  } catch (const ControllerFailed&) {
    raise_controller_failure(failure, failed, failed_json);
  } catch (const Interrupted&) {
    raise_keyboard_interrupt();
  }
  py::list names;
  py::list columns;
  for (std::size_t i = 0; i < sink.names.size(); ++i) {
    names.append(sink.names[i]);
    const auto& c = sink.data[i];
    py::array_t<double> a(static_cast<py::ssize_t>(c.size()));
    std::copy(c.begin(), c.end(), a.mutable_data());
    columns.append(a);
  }
  return py::make_tuple(from_json(out.json), names, columns);
}

namespace {

/// A scenario (path or dict) with its `--set` overrides, `vehicle` (a built-in name, a file or a
/// map) and `rate` (Hz), when given, replacing its `vehicle` and `controller.rate`, and the
/// built-in controller of its `controller.type` (make_controller).
struct ScenarioController {
  Scenario scenario;
  std::unique_ptr<Controller> controller;
};
ScenarioController scenario_controller(py::handle scenario, const std::vector<std::string>& sets, py::handle vehicle,
                                       py::handle rate) {
  ScenarioSource src = read_source(scenario, sets);
  if (!vehicle.is_none()) src.root["vehicle"] = to_yaml(vehicle, "vehicle");
  if (!rate.is_none()) src.root["controller"]["rate"] = to_yaml(rate, "controller.rate");
  ScenarioController sc{parse_source(src), nullptr};
  sc.controller = make_controller(sc.scenario);
  return sc;
}

/// `c` as the ContactController it is (contact, contact-rate), taking it over; null, leaving `c`
/// as it was, for another type.
std::unique_ptr<ContactController> take_contact_controller(std::unique_ptr<Controller>& c) {
  auto* cc = dynamic_cast<ContactController*>(c.get());
  if (!cc) return nullptr;
  (void)c.release();
  return std::unique_ptr<ContactController>(cc);
}

}  // namespace

/// The scenario's contact controller (its vehicle model, designed gains and rate), for Python;
/// the arguments as for scenario_controller.
std::unique_ptr<ContactController> contact_controller_of(py::handle scenario, const std::vector<std::string>& sets,
                                                         py::handle vehicle, py::handle rate) {
  ScenarioController sc = scenario_controller(scenario, sets, vehicle, rate);
  if (auto cc = take_contact_controller(sc.controller)) return cc;
  throw InputError(sc.scenario.file, 0, "controller.type",
                   "is " + sc.scenario.controller.type + ": a ContactController needs type contact or contact-rate");
}

/// The scenario's built-in controller of any registered `controller.type` (baseline, contact,
/// contact-rate, ...), for Python: a ContactController for the contact types, else the
/// Controller interface; the arguments as for scenario_controller.
py::object builtin_controller_of(py::handle scenario, const std::vector<std::string>& sets, py::handle vehicle,
                                 py::handle rate) {
  ScenarioController sc = scenario_controller(scenario, sets, vehicle, rate);
  // pybind11 finds the most derived class only among the bound ones: hand a contact type over as
  // the ContactController it is (contact-rate is a subclass that is not bound).
  if (auto cc = take_contact_controller(sc.controller)) return py::cast(std::move(cc));
  return py::cast(std::move(sc.controller));
}

// ---------------------------------------------------------------------------------------------
// Design, fit, sweeps, inspection: the program's library calls.

py::object design_py(py::object vehicle, py::dict options) {
  commands::DesignRequest req;
  apply_options(req, commands::design_options(), options, "wallpush.design");
  VehicleParams v;
  const VehicleParams* given = nullptr;
  if (!vehicle.is_none()) {
    const bool path_like = py::isinstance<py::str>(vehicle) || py::hasattr(vehicle, "__fspath__");
    if (path_like && std::filesystem::is_regular_file(path_text(vehicle))) {
      req.vehicle = path_text(vehicle);
    } else {
      py::dict scenario;
      scenario["vehicle"] = vehicle;
      v = parse_source(read_source(scenario, {})).vehicle;
      given = &v;
    }
  }
  return from_json(commands::design_command(req, given).json);
}

py::object fit_py(py::dict options) {
  fit::FitRequest req;
  apply_options(req, commands::fit_options(), options, "wallpush.fit");
  // SIGINT ends the Ceres solves and the jackknife (fit/solver_interrupt.hpp); nothing written:
  // `out` and `write_vehicle` appear whole or not at all.
  return from_json(interruptible([&] { return commands::fit_command(req); }).json);
}

namespace {
/// What a sweep or merge did, for Python: the report's counts, its warnings and whether the
/// results were written (an unsharded sweep or a merge) or only a shard's part.
py::dict report_dict(const study::SweepReport& r) {
  py::dict d;
  d["runs"] = r.runs;
  d["runs_run"] = r.runs_run;
  d["steps"] = r.steps;
  d["jobs"] = r.jobs;
  d["finalised"] = r.finalised;
  d["warnings"] = r.warnings;
  return d;
}
}  // namespace

py::dict sweep_py(py::handle spec, py::dict options, bool temporary) {
  commands::SweepRequest req;
  apply_options(req, commands::sweep_options(), options, "wallpush.sweep");
  if (temporary && !req.shard.empty())
    throw InputError("", 0, "--shard", "needs out= (the folder where the shard's blocks and part.json stay for merge)");
  if (temporary && req.resume) throw InputError("", 0, "--resume", "needs out= (the folder of the sweep to resume)");
  study::SweepSpec s;
  if (py::isinstance<py::dict>(spec)) {
    s = study::parse_sweep(to_yaml(spec, ""), "", "");
    study::validate_axes(s);
  } else {
    s = study::load_sweep(path_text(spec));
  }
  return report_dict(interruptible([&] { return commands::sweep_command(req, s); }));
}

py::dict merge_py(py::dict options) {
  commands::MergeRequest req;
  apply_options(req, commands::merge_options(), options, "wallpush.merge");
  return report_dict(interruptible([&] { return commands::merge_command(req); }));
}

py::object inspect_py(py::dict options) {
  commands::InspectRequest req;
  apply_options(req, commands::inspect_options(), options, "wallpush.inspect");
  const logs::LogDescription d = [&] {
    py::gil_scoped_release release;
    return commands::inspect_command(req);
  }();
  return from_json(logs::inspect_json(d));
}

}  // namespace wallpush::python
