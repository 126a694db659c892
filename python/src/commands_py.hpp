// python/src/commands_py.hpp: the functions of wallpush._wallpush behind the package's run,
// design, fit, sweep, merge, inspect, load_scenario and built-in controllers. Each command is
// the program's library call (commands/) with the keywords read through its option schema
// (options_py.hpp); the package's Python layer (python/wallpush/__init__.py) documents them.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "convert.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/controller.hpp"

namespace wallpush::python {

/// load_scenario: the validated scenario tree, after the overrides, as plain data.
py::dict load_scenario_py(py::handle scenario, const std::vector<std::string>& sets);

/// run: the scenario (path or dict, with `sets`) on the plant it names, with the scenario's
/// controller or `controller`, and `wallpush run`'s options (lab_log, out, plots, max_output);
/// returns (summary dict, column names, columns as NumPy arrays).
py::tuple run_py(py::handle scenario, const std::vector<std::string>& sets, Controller* controller, py::dict options);

/// The scenario's contact controller (its vehicle model, designed gains and rate): `vehicle` (a
/// built-in name, a file or a map) and `rate` (Hz), when given, replace the scenario's.
std::unique_ptr<ContactController> contact_controller_of(py::handle scenario, const std::vector<std::string>& sets,
                                                         py::handle vehicle, py::handle rate);

/// The scenario's built-in controller of any registered `controller.type`: a ContactController
/// for the contact types, else the Controller interface; the arguments as contact_controller_of.
py::object builtin_controller_of(py::handle scenario, const std::vector<std::string>& sets, py::handle vehicle,
                                 py::handle rate);

/// design: `wallpush design --json` for `vehicle` (None: the report's; an existing file; else a
/// built-in name or a dict, read as a scenario's `vehicle:`) and the design's options.
py::object design_py(py::object vehicle, py::dict options);

/// fit: `wallpush fit` with its options (log, map, vehicle, model, ...); returns fit.json's object.
py::object fit_py(py::dict options);

/// sweep: `wallpush sweep` of `spec` (a YAML path, or a dict with the same keys) with its options
/// (out, jobs, shard, resume, lockstep, plots, max_memory); `temporary`: `out` is the package's
/// own temporary folder (a shard or a resume there would be lost: refused). Returns the report.
py::dict sweep_py(py::handle spec, py::dict options, bool temporary);

/// merge: `wallpush merge` with its options (parts, out, plots, max_memory); returns the report.
py::dict merge_py(py::dict options);

/// inspect: `wallpush log inspect --json` with its options (file, map, format).
py::object inspect_py(py::dict options);

}  // namespace wallpush::python
