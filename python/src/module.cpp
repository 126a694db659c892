// python/src/module.cpp: the extension wallpush._wallpush (pybind11): its classes (Measurement,
// Setpoints, Command, Controller, ContactController), the InputError exception and the
// functions behind the package (commands_py.hpp). The pure-Python package
// (python/wallpush/__init__.py) wraps it; every number is SI (s, m, kg, N, N m, rad, rad/s) as
// in the C++ structs.
//
// It reuses the library for everything it returns: the scenario parser (a dict becomes a
// yaml-cpp node parsed by the same strict parser), the registry (register_modules, as the
// program does), the loop (a Python controller runs through run_on_plant like a built-in one)
// and the program's commands as library calls (commands/: run, design, fit, sweep, merge, log
// inspect). The loop, the fit and the sweep run with the GIL released; a Python controller
// takes it back for each update.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "commands_py.hpp"
#include "convert.hpp"
#include "py_controller.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/modules/modules.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/simulation.hpp"
#include "wallpush/version.hpp"

namespace py = pybind11;
using namespace wallpush;
using namespace wallpush::python;

namespace {
/// A 2-D NumPy array of an Eigen matrix.
template <class M>
py::array_t<double> matrix_array(const M& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto v = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < m.rows(); ++i)
    for (py::ssize_t j = 0; j < m.cols(); ++j) v(i, j) = m(i, j);
  return a;
}
}  // namespace

namespace {

// InputError (wallpush.InputError, a ValueError) and its translation from the C++ InputError.
void bind_errors(py::module_& m) {
  input_error_type = PyErr_NewExceptionWithDoc(
      "wallpush.InputError",
      "Bad input (a scenario key, type or value): the message is the line `wallpush` prints after "
      "'wallpush: error: '; attributes file (path, '' for a dict), line (1-based, 0 unknown), key (dotted), problem.",
      PyExc_ValueError, nullptr);
  m.attr("InputError") = py::handle(input_error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    }
  });
}

// The plain values a controller exchanges with the loop: Measurement, Setpoints, Command.
void bind_values(py::module_& m) {
  static const std::array<Field<Measurement>, 16> measurement_fields{{
      {"contact_yaw", "Psi, rad", &Measurement::contact_yaw},
      {"contact_yaw_rate", "Psi', rad/s", &Measurement::contact_yaw_rate},
      {"contact_pitch", "Theta, rad", &Measurement::contact_pitch},
      {"contact_pitch_rate", "Theta', rad/s", &Measurement::contact_pitch_rate},
      {"roll", "phi, rad", &Measurement::roll},
      {"roll_rate", "phi', rad/s", &Measurement::roll_rate},
      {"pitch", "theta, rad", &Measurement::pitch},
      {"pitch_rate", "theta', rad/s", &Measurement::pitch_rate},
      {"yaw", "psi, body yaw from the wall normal, rad", &Measurement::yaw},
      {"yaw_rate", "psi', rad/s", &Measurement::yaw_rate},
      {"x", "centre of mass x (wall frame), m", &Measurement::x},
      {"y", "centre of mass y (wall frame), m", &Measurement::y},
      {"z", "centre of mass z (wall frame), m", &Measurement::z},
      {"vx", "centre-of-mass velocity x (wall frame), m/s", &Measurement::vx},
      {"vy", "centre-of-mass velocity y (wall frame), m/s", &Measurement::vy},
      {"vz", "centre-of-mass velocity z (wall frame), m/s", &Measurement::vz},
  }};
  py::class_<Measurement> measurement(m, "Measurement",
                                      "What a controller measures (C++ Measurement): angles in rad, rates in rad/s, "
                                      "the centre of mass x, y, z in m and vx, vy, vz in m/s (wall frame). The `y` "
                                      "an update gets is refilled for the next update unless the update keeps it.");
  measurement.def(py::init<>());
  add_fields(measurement, measurement_fields);

  static const std::array<Field<Setpoints>, 4> setpoint_fields{{
      {"force", "F_sp, wall normal force, N", &Setpoints::force},
      {"contact_yaw", "Psi_sp, rad", &Setpoints::contact_yaw},
      {"altitude", "z_sp, centre-of-mass height above the contact point, m", &Setpoints::altitude},
      {"lateral", "y_sp, centre-of-mass position along the wall, m", &Setpoints::lateral},
  }};
  py::class_<Setpoints> setpoints(m, "Setpoints",
                                  "Setpoints at one instant (C++ Setpoints): force (N), contact_yaw (rad), "
                                  "altitude (m above the contact point), lateral (m along the wall).");
  setpoints.def(py::init<>());
  add_fields(setpoints, setpoint_fields);

  static const std::array<Field<Command>, 4> command_fields{{
      {"thrust", "collective thrust, N", &Command::thrust},
      {"torque_roll", "tau_phi about body x, N m", &Command::torque_roll},
      {"torque_pitch", "tau_theta about body y, N m", &Command::torque_pitch},
      {"torque_yaw", "tau_psi about body z, N m", &Command::torque_yaw},
  }};
  py::class_<Command> command(m, "Command", "A controller's command: collective thrust (N) and body torques (N m).");
  static PyMethodDef command_init_def{
      "__init__", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&command_init)), METH_VARARGS | METH_KEYWORDS,
      "__init__($self, /, thrust=0.0, torque_roll=0.0, torque_pitch=0.0, torque_yaw=0.0)\n--\n\n"
      "thrust in N, the torques in N m."};
  command.attr("__init__") = py::reinterpret_steal<py::object>(
      PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(command.ptr()), &command_init_def));
  command.def("__repr__", [](const Command& c) {
        return "Command(thrust=" + py::repr(py::float_(c.thrust)).cast<std::string>() +
               ", torque_roll=" + py::repr(py::float_(c.torque_roll)).cast<std::string>() +
               ", torque_pitch=" + py::repr(py::float_(c.torque_pitch)).cast<std::string>() +
               ", torque_yaw=" + py::repr(py::float_(c.torque_yaw)).cast<std::string>() + ")";
      });
  add_fields(command, command_fields);
}

// The C++ object behind `self`, or a TypeError when the Python subclass's __init__ uses it
// (e.g. sets `self.period`) before calling the base class's __init__, which creates it.
template <class T>
T& initialised(py::handle self, const char* what) {
  if (!py::isinstance<T>(self)) throw py::type_error(std::string(what) + ": self is not a wallpush controller");
  auto* inst = reinterpret_cast<py::detail::instance*>(self.ptr());
  const py::detail::value_and_holder vh = inst->get_value_and_holder(nullptr, false);
  if (!vh || !vh.holder_constructed())
    throw py::type_error(std::string(what) +
                         ": the wallpush object is not initialised yet: call super().__init__() first in your "
                         "__init__ (before setting self.period or calling its methods)");
  return *self.cast<T*>();
}

// Controller: the base a Python controller derives from.
void bind_controller_base(py::module_& m) {
  py::class_<Controller, PyController>(
      m, "Controller",
      "Base of a controller written in Python: set `period` (s, a whole multiple of the scenario's time_step) "
      "and define update(self, t, y, sp) -> Command (t in s, y a Measurement, sp the Setpoints); optionally "
      "reset(self). Passed as run(..., controller=c) it runs through the same loop, mixer and saturation as a "
      "built-in one.")
      .def(py::init<>())
      .def_property(
          "period",
          [](py::handle self) -> py::object {
            const Controller& c = initialised<Controller>(self, "period");
            if (const auto* p = dynamic_cast<const PyController*>(&c))
              return std::isnan(p->period_value) ? py::object(py::none()) : py::object(py::float_(p->period_value));
            return py::float_(c.period());
          },
          [](py::handle self, double v) {
            auto* p = dynamic_cast<PyController*>(&initialised<Controller>(self, "period"));
            if (!p) throw py::attribute_error("a built-in controller's period is set by its scenario");
            if (!(std::isfinite(v) && v > 0)) throw py::value_error("period must be a positive number of seconds");
            p->period_value = v;
          },
          "Update period, s.")
      .def_property_readonly(
          "name", [](py::handle self) { return initialised<Controller>(self, "name").name(); },
          "Short name (the class name for a Python controller).")
      .def(
          "reset", [](py::handle self) { initialised<Controller>(self, "reset").reset(); },
          "Restores the initial internal state (the loop calls it before a run).")
      .def(
          "update",
          [](py::handle self, double t, const Measurement& y, const Setpoints& sp) {
            Controller& c = initialised<Controller>(self, "update");
            if (auto* p = dynamic_cast<PyController*>(&c)) return p->update_from_python(t, y, sp);
            return c.update(t, y, sp);
          },
          py::arg("t"), py::arg("y"), py::arg("sp"),
           "The command for the next period: t (s), y (Measurement), sp (Setpoints).");

}

// The built-in controllers: ContactController (with its gains) and builtin_controller.
void bind_builtin_controllers(py::module_& m) {
  py::class_<ContactController, Controller>(
      m, "ContactController",
      "The report's contact controller (torque form, fig. 9) of a scenario: its vehicle model, designed LQR "
      "gains and rate. A Python Controller may hold one and call its update.")
      .def(py::init([](py::object scenario, const std::vector<std::string>& sets, py::object vehicle, py::object rate) {
             return contact_controller_of(scenario.is_none() ? py::dict() : scenario, sets, vehicle, rate);
           }),
           py::arg("scenario") = py::none(), py::arg("sets") = std::vector<std::string>{},
           py::arg("vehicle") = py::none(), py::arg("rate") = py::none(),
           "From a scenario (path or dict; None: the defaults) and `--set` style overrides; vehicle (a built-in "
           "name, a vehicle file or a dict) and rate (Hz) replace the scenario's.")
      .def_property_readonly(
          "gains",
          [](py::handle self) {
            const ContactGains& g = initialised<ContactController>(self, "gains").gains();
            py::dict d;
            d["K"] = matrix_array(g.K);
            d["N"] = matrix_array(g.N);
            d["pitch_kp"] = g.pitch_kp;
            d["pitch_kd"] = g.pitch_kd;
            d["altitude_kp"] = g.altitude_kp;
            d["altitude_kd"] = g.altitude_kd;
            return d;
          },
          "K (2x4: N m/rad, N m s/rad), N (2x2, N m/rad), pitch_kp (N m/rad), pitch_kd (N m s/rad), "
          "altitude_kp (N/m), altitude_kd (N s/m).")
      .def_property_readonly(
          "model_weight",
          [](py::handle self) { return initialised<ContactController>(self, "model_weight").model().mass * kGravity; },
          "m g of the controller's vehicle model, N.")
      .def(
          "pitch_setpoint",
          [](py::handle self, double force) {
            return pitch_for_force(initialised<ContactController>(self, "pitch_setpoint").model(), force);
          },
          py::arg("force"), "Eq. 11: the pitch setpoint (rad) for a wall force (N).");

  m.def(
      "builtin_controller",
      [](py::object scenario, const std::vector<std::string>& sets, py::object vehicle, py::object rate) {
        return builtin_controller_of(scenario.is_none() ? py::dict() : scenario, sets, vehicle, rate);
      },
      py::arg("scenario") = py::none(), py::arg("sets") = std::vector<std::string>{}, py::arg("vehicle") = py::none(),
      py::arg("rate") = py::none(),
      "The scenario's built-in controller of its controller.type (baseline, contact, contact-rate: any registered "
      "one), from a scenario (path or dict; None: the defaults) and `--set` style overrides; vehicle and rate "
      "replace the scenario's. A ContactController for the contact types, else a Controller whose update a "
      "Python controller may call.");
}

// The commands (run, fit, sweep, merge, design, inspect), load_scenario and the registry's names.
void bind_commands(py::module_& m) {
  m.def("load_scenario", &load_scenario_py, py::arg("scenario"), py::arg("sets") = std::vector<std::string>{},
        "The validated scenario (path or dict) with the `--set` overrides applied, as plain data.");
  m.def("run", &run_py, py::arg("scenario"), py::arg("sets"), py::arg("controller"), py::arg("options"),
        "`wallpush run` (its options by name); returns (summary, column names, columns). Use wallpush.run.");
  m.def("fit", &fit_py, py::arg("options"), "`wallpush fit` (its options by name): returns fit.json's object. Use wallpush.fit.");
  m.def("sweep", &sweep_py, py::arg("spec"), py::arg("options"), py::arg("temporary"),
        "`wallpush sweep` (its options by name); returns the report (runs, warnings, ...). Use wallpush.sweep.");
  m.def("merge", &merge_py, py::arg("options"), "`wallpush merge` (its options by name); returns the report. Use wallpush.merge.");
  m.def("design", &design_py, py::arg("vehicle"), py::arg("options"),
        "The contact-yaw LQR design as `wallpush design --json` gives it (plain data). Use wallpush.design.");
  m.def("inspect", &inspect_py, py::arg("options"),
        "`wallpush log inspect --json` (its options by name): the description as plain data. Use wallpush.inspect.");
  m.def("common_columns", &common_columns, "The time-series columns every plant writes, in order.");
  m.def("plant_names", &plant_names, "The registered plants.");
  m.def("controller_names", &controller_names, "The registered controllers.");
}

}  // namespace

PYBIND11_MODULE(_wallpush, m) {
  m.doc() = "wallpush's C++ core (pybind11); use the package `wallpush`. Units: SI and radians.";
  modules::register_modules();  // every plant and controller the program knows
  m.attr("__version__") = WALLPUSH_VERSION;

  bind_errors(m);
  bind_values(m);
  bind_controller_base(m);
  bind_builtin_controllers(m);
  bind_commands(m);
}
