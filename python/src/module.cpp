// python/src/module.cpp: the extension wallpush._wallpush (pybind11): scenarios, runs and
// controllers of the C++ core for Python. The pure-Python package (python/wallpush/__init__.py)
// wraps it; every number is SI (s, m, kg, N, N m, rad, rad/s) as in the C++ structs.
//
// It reuses the core for everything it returns: the scenario parser (a dict becomes a yaml-cpp
// node parsed by the same strict parser), summary_json (the summary dict is summary.json's
// object), the registry (register_modules, as the program does) and the loop (a Python
// controller runs through run_on_plant like a built-in one), the lab-log writer (sensors::LabLogSink,
// as `run --lab-log`), the fit (fit::run_fit, as `wallpush fit`) and the sweep engine
// (study::run_sweep on the registered plants, as `wallpush sweep`). The loop, the fit and the
// sweep run with the GIL released; a Python controller takes it back for each update.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "wallpush/modules/modules.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/error.hpp"
#include "wallpush/fit/fit_request.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/study/merge.hpp"
#include "wallpush/study/sweep.hpp"
#include "wallpush/version.hpp"

namespace py = pybind11;
using namespace wallpush;

namespace {

// ---------------------------------------------------------------------------------------------
// InputError: a Python exception (a ValueError) with the C++ InputError's file, line, key and
// problem; its message is InputError::what(), the line the program prints after "wallpush: error: ".

/// The Python class (created once at import, kept for the process's life).
PyObject* input_error_type = nullptr;

/// Raises the Python InputError for `e`.
void raise_input_error(const InputError& e) {
  py::object exc = py::reinterpret_steal<py::object>(PyObject_CallOneArg(input_error_type, py::str(e.what()).ptr()));
  if (!exc) return;  // the call set a Python error already
  exc.attr("file") = e.file();
  exc.attr("line") = e.line();
  exc.attr("key") = e.key();
  exc.attr("problem") = e.problem();
  PyErr_SetObject(input_error_type, exc.ptr());
}

// ---------------------------------------------------------------------------------------------
// Python data <-> YAML nodes and JSON.

/// Python data (dict with str keys, list/tuple, str, bool, int, float, None, NumPy scalars and
/// arrays) as a yaml-cpp node, so a dict scenario goes through the same parser as a file.
/// `where` is the dotted key, for the error naming what cannot be converted.
YAML::Node to_yaml(py::handle o, const std::string& where) {
  if (o.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(o)) return YAML::Node(o.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(o) || (!py::isinstance<py::float_>(o) && py::hasattr(o, "__index__") &&
                                      !py::isinstance<py::str>(o) && !py::isinstance<py::sequence>(o)))
    return YAML::Node(py::str(py::int_(py::reinterpret_borrow<py::object>(o))).cast<std::string>());
  if (py::isinstance<py::float_>(o)) {
    // repr: the shortest text that reads back to the same double (yaml-cpp parses it exactly).
    const double v = o.cast<double>();
    if (std::isnan(v)) return YAML::Node(".nan");
    if (std::isinf(v)) return YAML::Node(v > 0 ? ".inf" : "-.inf");
    return YAML::Node(py::repr(o).cast<std::string>());
  }
  if (py::isinstance<py::str>(o)) {
    YAML::Node n(o.cast<std::string>());
    n.SetTag("!");  // a string stays a string (as a quoted scalar in a file)
    return n;
  }
  if (py::isinstance<py::dict>(o)) {
    YAML::Node n(YAML::NodeType::Map);
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(o)) {
      if (!py::isinstance<py::str>(k))
        throw InputError("", 0, where, "a scenario's keys are strings, not " + py::repr(k).cast<std::string>());
      const std::string key = k.cast<std::string>();
      n[key] = to_yaml(v, where.empty() ? key : where + "." + key);
    }
    return n;
  }
  if (py::hasattr(o, "tolist") && !py::isinstance<py::sequence>(o)) return to_yaml(o.attr("tolist")(), where);
  if (py::isinstance<py::sequence>(o)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (py::handle v : py::reinterpret_borrow<py::sequence>(o)) n.push_back(to_yaml(v, where));
    return n;
  }
  throw InputError("", 0, where,
                   "cannot be given as " + py::str(py::type::of(o).attr("__name__")).cast<std::string>() +
                       " (use a dict, list, str, bool, int, float or None)");
}

/// A YAML node as plain Python data: maps to dicts, sequences to lists, and a scalar to bool,
/// int, float or None when YAML would read it so (a quoted scalar stays a str).
py::object from_yaml(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : n) d[py::str(kv.first.Scalar())] = from_yaml(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& v : n) l.append(from_yaml(v));
      return l;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = n.Scalar();
      if (n.Tag() == "!") return py::str(s);
      if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
      if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
      if (s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
      long long i;
      if (YAML::convert<long long>::decode(n, i)) return py::int_(i);
      double x;
      if (YAML::convert<double>::decode(n, x)) return py::float_(x);
      return py::str(s);
    }
    default:
      return py::none();
  }
}

/// A JSON value (summary.json's object) as Python data.
py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = from_json(v);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(from_json(v));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

// ---------------------------------------------------------------------------------------------
// Scenarios.

/// A scenario's YAML tree with the `sets` overrides ("key=value", as `--set`) applied, and where
/// it came from: a path (file, its folder for relative vehicle files) or a dict (file "", the
/// current folder).
struct ScenarioSource {
  YAML::Node root;
  YamlOrigin origin;
  std::string base_dir;
};

/// Reads `scenario` (a path: str or os.PathLike; or a dict) and applies `sets`, as the program's
/// load_scenario does for a file.
ScenarioSource read_source(py::handle scenario, const std::vector<std::string>& sets) {
  ScenarioSource src;
  if (py::isinstance<py::dict>(scenario)) {
    src.root = to_yaml(scenario, "");
    apply_overrides(src.root, sets, &src.origin);
  } else {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>();
    src.root = load_scenario_tree(path, sets, &src.origin);
    src.base_dir = std::filesystem::path(path).parent_path().string();
  }
  return src;
}

/// Parses a source with the strict parser (which also resolves the gains).
Scenario parse_source(const ScenarioSource& src) { return parse_scenario(src.root, src.origin, src.base_dir); }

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

// ---------------------------------------------------------------------------------------------
// Controllers written in Python.

/// Fields of the plain structs (Measurement, Setpoints, Command) as CPython getset descriptors
/// rather than def_readwrite properties, because a property read is a pybind11 call, several
/// times the cost of a descriptor's, and a contact law in Python reads 14 fields an update.
template <class T>
struct Field {
  const char* name;
  const char* doc;  ///< what it is, with its unit
  double T::*member;
};

/// The C++ object of `self`, a T's Python object (the descriptor has checked its type; a T's
/// instance has pybind11's simple layout, one value pointer, so no type lookup is needed).
/// TypeError for one whose __init__ has not run.
template <class T>
T* object_of(PyObject* self) {
  auto* inst = reinterpret_cast<py::detail::instance*>(self);
  void* v = inst->simple_layout ? inst->simple_value_holder[0] : inst->get_value_and_holder().value_ptr();
  if (!v) PyErr_SetString(PyExc_TypeError, "this wallpush object is not initialised (its __init__ has not run)");
  return static_cast<T*>(v);
}

/// A field's getter: the double as a Python float.
template <class T>
PyObject* get_field(PyObject* self, void* field) {
  T* o = object_of<T>(self);
  return o ? PyFloat_FromDouble(o->*(static_cast<const Field<T>*>(field)->member)) : nullptr;
}

/// A field's setter: any real number (TypeError otherwise); deleting one is an AttributeError.
template <class T>
int set_field(PyObject* self, PyObject* value, void* field) {
  const auto* f = static_cast<const Field<T>*>(field);
  if (!value) {
    PyErr_Format(PyExc_AttributeError, "%s cannot be deleted", f->name);
    return -1;
  }
  const double v = PyFloat_AsDouble(value);  // a float, an int or anything with __float__ / __index__
  if (v == -1.0 && PyErr_Occurred()) return -1;
  T* o = object_of<T>(self);
  if (!o) return -1;
  o->*(f->member) = v;
  return 0;
}

/// Adds `fields` (static storage: the descriptors point into it) to the class `cls` as
/// read-write attributes.
template <class T, std::size_t N>
void add_fields(py::class_<T>& cls, const std::array<Field<T>, N>& fields) {
  auto* type = reinterpret_cast<PyTypeObject*>(cls.ptr());
  for (const Field<T>& f : fields) {
    // The descriptor keeps a pointer to its PyGetSetDef: one for the process's life, like the class.
    auto* def = new PyGetSetDef{f.name, &get_field<T>, &set_field<T>, f.doc, const_cast<Field<T>*>(&f)};
    py::object d = py::reinterpret_steal<py::object>(PyDescr_NewGetSet(type, def));
    if (!d) throw py::error_already_set();
    cls.attr(f.name) = d;
  }
}

/// Command.__init__(thrust=0, torque_roll=0, torque_pitch=0, torque_yaw=0) as a CPython method
/// rather than pybind11's py::init, because py::init's dispatch about doubles the cost of a call
/// with keywords and a Python controller makes one an update. It constructs the value and its
/// holder as pybind11's constructor dispatcher does (the value, then the type's init_instance);
/// a second __init__ on the same object sets its fields again.
PyObject* command_init(PyObject* self, PyObject* args, PyObject* kwargs) {
  static const char* keywords[] = {"thrust", "torque_roll", "torque_pitch", "torque_yaw", nullptr};
  Command c;
  if (!PyArg_ParseTupleAndKeywords(args, kwargs, "|dddd:Command", const_cast<char**>(keywords), &c.thrust,
                                   &c.torque_roll, &c.torque_pitch, &c.torque_yaw))
    return nullptr;
  auto* inst = reinterpret_cast<py::detail::instance*>(self);
  py::detail::value_and_holder v_h = inst->get_value_and_holder(py::detail::get_type_info(typeid(Command)));
  if (v_h.holder_constructed()) {
    *v_h.value_ptr<Command>() = c;
  } else {
    v_h.value_ptr() = new Command(c);
    v_h.type->init_instance(inst, nullptr);
  }
  Py_RETURN_NONE;
}

/// An update's result as a Command: a wallpush.Command, or a tuple of four numbers (thrust N,
/// torque_roll, torque_pitch, torque_yaw N m: the cheaper one to make in Python). Else TypeError.
Command command_of(const py::object& c) {
  const auto wrong = [&](const std::string& what) {
    PyErr_SetString(PyExc_TypeError, ("update must return a wallpush.Command or a tuple (thrust N, torque_roll N m, "
                                      "torque_pitch N m, torque_yaw N m), not " + what)
                                         .c_str());
    return py::error_already_set();
  };
  if (PyTuple_CheckExact(c.ptr())) {
    if (PyTuple_GET_SIZE(c.ptr()) != 4) throw wrong("a tuple of " + std::to_string(PyTuple_GET_SIZE(c.ptr())));
    Command r;
    double* out[] = {&r.thrust, &r.torque_roll, &r.torque_pitch, &r.torque_yaw};
    for (int i = 0; i < 4; ++i) {
      *out[i] = PyFloat_AsDouble(PyTuple_GET_ITEM(c.ptr(), i));
      if (*out[i] == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw wrong("a tuple holding " + py::repr(PyTuple_GET_ITEM(c.ptr(), i)).cast<std::string>());
      }
    }
    return r;
  }
  if (!py::isinstance<Command>(c)) throw wrong(py::str(py::type::of(c).attr("__name__")).cast<std::string>());
  return c.cast<const Command&>();
}

/// `cache` refilled with `value` when nothing but the cache holds it (no update kept it, no call
/// is using it), else a new object put in the cache; returned with a reference for the call.
/// So a run makes one Measurement and one Setpoints, not two objects an update, and an update
/// that keeps `y` keeps its values (the next call gets a new object).
template <class T>
py::object refilled(py::object& cache, const T& value) {
  if (cache && Py_REFCNT(cache.ptr()) == 1) {
    *object_of<T>(cache.ptr()) = value;
  } else {
    cache = py::cast(value, py::return_value_policy::copy);
  }
  return cache;
}

/// The trampoline of wallpush.Controller: a Python subclass gives `period` (s; an attribute, a
/// property or a method) and `update(t, y, sp) -> Command`, optionally `reset()`. Each call takes
/// the GIL. A Python exception inside update is kept (to be re-raised with its traceback once
/// the run returns) and reported to the loop as a C++ exception, which ends the run with the
/// summary's `failure` entry.
///
/// The loop's calls are made cheap (bench/python_run.py): the bound `update` is looked up at the
/// run's first update and kept until the run returns, `y` and `sp` are refilled objects
/// (refilled), the call is a vectorcall without an argument tuple and the result may be a tuple.
class PyController : public Controller {
 public:
  using Controller::Controller;

  /// The period set from Python through the base class's `period` property (NaN: unset).
  double period_value = std::nan("");
  /// The first Python exception an update raised (kept with its traceback).
  std::shared_ptr<py::error_already_set> pending;

  std::string name() const override {
    py::gil_scoped_acquire gil;
    return py::str(py::type::of(self()).attr("__name__")).cast<std::string>();
  }
  double period() const override {
    py::gil_scoped_acquire gil;
    py::object p = self().attr("period");
    if (PyCallable_Check(p.ptr())) p = p();
    if (p.is_none()) throw py::type_error("a wallpush.Controller needs its period (s): set self.period or define it");
    return p.cast<double>();
  }
  void reset() override {
    py::gil_scoped_acquire gil;
    pending.reset();
    if (py::function f = py::get_override(static_cast<const Controller*>(this), "reset")) f();
  }
  /// The loop's call: the cached path.
  Command update(double t, const Measurement& y, const Setpoints& sp) override { return call_update(t, y, sp, true); }

  /// update looked up and called as pybind11 does (a call from Python: Controller.update).
  Command update_from_python(double t, const Measurement& y, const Setpoints& sp) { return call_update(t, y, sp, false); }

  /// Drops the caches of a run (the GIL held): the bound method refers to the controller, so
  /// keeping it would keep the controller alive for ever.
  void release_call_cache() {
    update_fn = py::object();
    y_cache = py::object();
    sp_cache = py::object();
  }

 private:
  py::object update_fn;  ///< the bound update of the run in progress (none: look it up)
  py::object y_cache;    ///< the Measurement handed to update, refilled
  py::object sp_cache;   ///< the Setpoints handed to update, refilled

  Command call_update(double t, const Measurement& y, const Setpoints& sp, bool cached) {
    py::gil_scoped_acquire gil;
    try {  // every Python call (a pending Ctrl-C is raised by any of them, not only by update's code)
      py::object f = cached ? update_fn : py::object();
      if (!f) {
        f = py::get_override(static_cast<const Controller*>(this), "update");
        if (!f) {
          PyErr_SetString(PyExc_TypeError, "a wallpush.Controller subclass must define update(self, t, y, sp)");
          throw py::error_already_set();
        }
        if (cached) update_fn = f;
      }
      // Held for the call (a run of the same controller in another thread may replace the caches).
      const py::float_ time(t);
      const py::object y_obj = cached ? refilled(y_cache, y) : py::cast(y, py::return_value_policy::copy);
      const py::object sp_obj = cached ? refilled(sp_cache, sp) : py::cast(sp, py::return_value_policy::copy);
      PyObject* args[] = {nullptr, time.ptr(), y_obj.ptr(), sp_obj.ptr()};
      const auto c = py::reinterpret_steal<py::object>(
          PyObject_Vectorcall(f.ptr(), args + 1, 3 | PY_VECTORCALL_ARGUMENTS_OFFSET, nullptr));
      if (!c) throw py::error_already_set();
      return command_of(c);
    } catch (py::error_already_set& e) {
      const std::string what = py::str(e.type().attr("__name__")).cast<std::string>() + ": " +
                               py::str(e.value()).cast<std::string>();
      if (!pending) pending = std::make_shared<py::error_already_set>(std::move(e));
      throw std::runtime_error(what);
    }
  }

  /// The Python object of this controller (the GIL held).
  py::object self() const {
    return py::reinterpret_borrow<py::object>(
        py::detail::get_object_handle(static_cast<const Controller*>(this), py::detail::get_type_info(typeid(Controller))));
  }
};

// ---------------------------------------------------------------------------------------------
// Runs.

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

/// SIGINT during runs: while at least one run is in the C++ loop, SIGINT sets the core's
/// interrupt request (the loop polls it, as the program's handler makes it do) and is passed on
/// to the handler it replaced (Python's, which raises KeyboardInterrupt in the main thread).
class SigintGuard {
 public:
  SigintGuard() {
    std::lock_guard lock(mutex());
    if (active()++ == 0) {
      struct sigaction sa {};
      sa.sa_handler = &SigintGuard::on_sigint;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, &previous());
      if (previous().sa_handler == SIG_IGN) sigaction(SIGINT, &previous(), nullptr);  // ignored: stays so
    }
  }
  ~SigintGuard() {
    std::lock_guard lock(mutex());
    if (--active() == 0) {
      if (previous().sa_handler != SIG_IGN) sigaction(SIGINT, &previous(), nullptr);
      interrupt_requested() = false;  // every run has seen it
      interrupt_signal() = 0;
    }
  }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& active() {
    static int n = 0;
    return n;
  }
  static struct sigaction& previous() {
    static struct sigaction p {};
    return p;
  }
  static void on_sigint(int sig) {
    interrupt_requested() = true;
    interrupt_signal() = sig;
    const struct sigaction& p = previous();
    if (!(p.sa_flags & SA_SIGINFO) && p.sa_handler != SIG_DFL && p.sa_handler != SIG_IGN) p.sa_handler(sig);
  }
};

/// Raises KeyboardInterrupt for a call the interrupt request stopped: Python's own (its SIGINT
/// handler, run now, in the main thread), else (another thread, no Python handler) a new one.
[[noreturn]] void raise_keyboard_interrupt() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

/// The time series' rows of a run (0 without one); refuses, before the run, one whose columns
/// would take more than the memory budget (half the usable memory, limits.hpp) at 8 B a number.
std::size_t checked_rows(const Scenario& s) {
  if (s.output.rate <= 0) return 0;
  const double rows = std::floor(s.duration * s.output.rate + 1e-9) + 1;
  const auto cols = static_cast<double>(common_columns().size() + plant_of(s).columns.size());
  const double need = rows * cols * sizeof(double);
  if (const std::uint64_t budget = default_memory_budget(); need > static_cast<double>(budget))
    throw InputError(s.file, 0, "output.rate",
                     "the time series would take about " + bytes_text(need) + " of memory (" + count_text(rows) +
                         " rows at output.rate " + format_number(s.output.rate) + " Hz over duration " +
                         format_number(s.duration) + " s, " + count_text(cols) + " columns of 8 B), more than " +
                         bytes_text(static_cast<double>(budget)) + " (half of this machine's " +
                         bytes_text(static_cast<double>(usable_memory_bytes())) + " of memory): lower output_rate (0 keeps no time series) or shorten the run");
  return static_cast<std::size_t>(rows);
}

/// summary.json's object of a run (summary_json); a run with a caller's controller names it
/// under "controller" (its name(): the class name of a Python one) instead of the scenario's type.
nlohmann::json run_summary_json(const Scenario& s, const RunSummary& r, const ContactYawDesign& d,
                                const Controller* controller) {
  nlohmann::json j = summary_json(s, r, d, s.plant);
  if (controller) j["controller"] = controller->name();
  return j;
}

/// run: the scenario (path or dict, with `sets`) on the plant it names, with the scenario's
/// controller or `controller`, writing the lab log `lab_log` ({} none, {FILE} or {FILE,
/// SENSORS.yaml}, as `--lab-log`); returns (summary dict, column names, columns as NumPy arrays).
py::tuple run_py(py::handle scenario, const std::vector<std::string>& sets, Controller* controller,
                 const std::vector<std::string>& lab_log) {
  Scenario s = parse_source(read_source(scenario, sets));
  const ContactYawDesign& design = *s.controller.resolved_design;  // as `wallpush run`: the design summary.json reports
  ColumnSink sink;
  sink.expected_rows = checked_rows(s);
  RunSummary r;
  auto* py_controller = dynamic_cast<PyController*>(controller);
  // Inactive without lab_log; its files stay under temporary names until commit() (removed when
  // the run ends by an exception or an interrupt).
  sensors::LabLogSink lab(lab_log, s.seed, s.output.rate > 0 ? &sink : nullptr);
  {
    // Declared first, so that it runs last, with the GIL back: the controller's per-run caches go.
    const std::unique_ptr<PyController, void (*)(PyController*)> release_caches(
        py_controller, [](PyController* c) { c->release_call_cache(); });
    SigintGuard guard;
    py::gil_scoped_release release;
    r = run_on_plant(s, lab.wrap(), controller);
  }
  if (py_controller && py_controller->pending) {
    auto e = std::move(py_controller->pending);
    if (r.failure) {  // the update's exception, with its traceback and the run's summary
      const py::object summary = from_json(run_summary_json(s, r, design, controller));
      try {
        e->value().attr("wallpush_summary") = summary;
        e->value().attr("add_note")("wallpush: the run ended at t = " + format_number(r.failure->time) +
                                    " s: " + r.failure->quantity + " (" + r.failure->source + ")");
      } catch (py::error_already_set&) {  // an exception type that takes no attributes: as it is
      }
      throw *e;
    }
  }
  if (r.interrupted) raise_keyboard_interrupt();
  lab.commit();
  py::object summary = from_json(run_summary_json(s, r, design, controller));
  py::list names;
  py::list columns;
  for (std::size_t i = 0; i < sink.names.size(); ++i) {
    names.append(sink.names[i]);
    const auto& c = sink.data[i];
    py::array_t<double> a(static_cast<py::ssize_t>(c.size()));
    std::copy(c.begin(), c.end(), a.mutable_data());
    columns.append(a);
  }
  return py::make_tuple(summary, names, columns);
}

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

/// design_defaults: the design's default inputs (DesignInputs): force_range (N), the diagonals of
/// Q and R, the model; what `wallpush design` takes without options.
py::dict design_defaults_py() {
  const DesignInputs d;
  py::dict o;
  o["force_range"] = py::make_tuple(d.force_lo, d.force_hi);
  o["Q"] = std::vector<double>{d.Q(0, 0), d.Q(1, 1), d.Q(2, 2), d.Q(3, 3)};
  o["R"] = std::vector<double>{d.R(0, 0), d.R(1, 1)};
  o["model"] = d.model;
  return o;
}

/// design: the contact-yaw LQR design of `wallpush design --json` for a vehicle (None: the
/// report's; an existing file: read as --vehicle reads it; else a built-in name or a dict, read
/// as a scenario's `vehicle:`), the force range (N), the diagonals of Q and R and the model.
py::object design_py(py::object vehicle, std::pair<double, double> force_range, const std::vector<double>& q,
                     const std::vector<double>& r, const std::string& model) {
  VehicleParams v;
  std::string file;
  if (!vehicle.is_none()) {
    const bool path_like = py::isinstance<py::str>(vehicle) || py::hasattr(vehicle, "__fspath__");
    if (path_like) file = py::str(py::module_::import("os").attr("fspath")(vehicle)).cast<std::string>();
    if (path_like && std::filesystem::is_regular_file(file)) {
      v = load_vehicle_file(file);
    } else {
      py::dict scenario;
      scenario["vehicle"] = vehicle;
      v = parse_source(read_source(scenario, {})).vehicle;
      file.clear();
    }
  }
  const DesignInputs in = design_inputs(force_range.first, force_range.second, q, r, model);
  const ContactYawDesign d = design_contact_yaw(v, in);
  if (!d.ok()) throw InputError(file, 0, "", "the contact-yaw LQR design failed: " + d.message);
  return from_json(design_json(d, v.name));
}

// ---------------------------------------------------------------------------------------------
// Fits and sweeps: the program's library calls, with the GIL released.

/// A path argument (str or os.PathLike) as text.
std::string path_text(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>(); }

/// fit: `wallpush fit` (fit::run_fit, the program's code) of a canonical log or a mapping YAML
/// (`map`), with the starting vehicle file `vehicle` and the program's fit options by their long
/// names with `-` as `_` (an unknown one is an InputError naming it); returns fit.json's object.
py::object fit_py(py::object log, py::object map, py::object vehicle, py::dict options) {
  fit::FitRequest r;
  if (!log.is_none()) r.log = path_text(log);
  if (!map.is_none()) r.map = path_text(map);
  if (!vehicle.is_none()) r.vehicle = path_text(vehicle);
  bool no_plots = false;
  for (auto [k, v] : options) {
    const std::string name = py::str(k).cast<std::string>();
    std::string option = "--" + name;
    std::replace(option.begin(), option.end(), '_', '-');
    const auto bad = [&](const std::string& what) { return InputError("", 0, option, what); };
    const auto text = [&] {
      if (!py::isinstance<py::str>(v) && !py::hasattr(v, "__fspath__")) throw bad("must be a string or a path");
      return path_text(v);
    };
    const auto texts = [&] {  // a string, a list of strings, or (for --fix) a dict {name: value}
      std::vector<std::string> l;
      if (py::isinstance<py::str>(v)) return std::vector<std::string>{v.cast<std::string>()};
      if (py::isinstance<py::dict>(v)) {
        for (auto [n, x] : py::reinterpret_borrow<py::dict>(v))
          l.push_back(py::str(n).cast<std::string>() + "=" +
                      (py::isinstance<py::float_>(x) ? py::repr(x) : py::str(x)).cast<std::string>());
        return l;
      }
      if (!py::isinstance<py::sequence>(v)) throw bad("must be a string or a list of strings");
      for (py::handle x : py::reinterpret_borrow<py::sequence>(v)) {
        if (!py::isinstance<py::str>(x)) throw bad("must be a string or a list of strings");
        l.push_back(x.cast<std::string>());
      }
      return l;
    };
    const auto number = [&] {
      if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)))
        throw bad("must be a number, not " + py::repr(v).cast<std::string>());
      return v.cast<double>();
    };
    if (name == "model") r.model = text();
    else if (name == "params") r.params = text();
    else if (name == "fix") r.fix = texts();
    else if (name == "free") r.free = texts();
    else if (name == "smoothing") r.smoothing = number();
    else if (name == "slip_threshold") r.slip_threshold = number();
    else if (name == "discretisation") r.discretisation = text();
    else if (name == "write_vehicle") r.write_vehicle = text();
    else if (name == "out") r.out = text();
    else if (name == "no_plots") no_plots = PyObject_IsTrue(v.ptr()) == 1;
    else if (name == "max_memory") {
      if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v) || v.cast<long long>() < 0)
        throw bad("must be a whole number of bytes >= 0, not " + py::repr(v).cast<std::string>());
      r.max_memory = v.cast<std::uint64_t>();
    } else
      throw bad("is not an option of wallpush.fit (its options: model, params, fix, free, smoothing, discretisation, "
                "slip_threshold, max_memory, write_vehicle, out, no_plots)");
  }
  r.plots = !no_plots;
  fit::FitOutcome o;
  try {
    SigintGuard guard;  // SIGINT ends the Ceres solves and the jackknife (fit/solver_interrupt.hpp)
    py::gil_scoped_release release;
    o = fit::run_fit(r);
  } catch (const Interrupted&) {  // nothing written: `out` and `write_vehicle` appear whole or not at all
    raise_keyboard_interrupt();
  }
  return from_json(o.json);
}

/// The memory limits of a `max_memory` argument (None: the default budget; else bytes >= 0).
study::SweepLimits memory_limits(py::handle max_memory) {
  if (max_memory.is_none()) return study::sweep_limits(0);
  if (!py::isinstance<py::int_>(max_memory) || py::isinstance<py::bool_>(max_memory) || max_memory.cast<long long>() < 0)
    throw InputError("", 0, "--max-memory", "must be a whole number of bytes >= 0, not " + py::repr(max_memory).cast<std::string>());
  return study::sweep_limits(max_memory.cast<std::uint64_t>());
}

/// The (index, count) of a `shard` argument: None (the whole sweep), "I/N" as `--shard I/N`
/// (study::parse_shard, the program's own), or a pair (I, N); the pair's range is checked by
/// run_sweep, with the program's message.
std::pair<int, int> shard_of(py::handle shard) {
  if (shard.is_none()) return {0, 1};
  const auto bad = [&] {
    return InputError("", 0, "--shard", "must be I/N or (I, N) (shard I of N, 0 <= I < N), not " + py::repr(shard).cast<std::string>());
  };
  if (py::isinstance<py::str>(shard)) return study::parse_shard(shard.cast<std::string>());
  if (py::isinstance<py::tuple>(shard) || py::isinstance<py::list>(shard)) {
    const auto s = py::reinterpret_borrow<py::sequence>(shard);
    if (s.size() == 2 && py::isinstance<py::int_>(s[0]) && py::isinstance<py::int_>(s[1]) &&
        !py::isinstance<py::bool_>(s[0]) && !py::isinstance<py::bool_>(s[1]))
      return {s[0].cast<int>(), s[1].cast<int>()};
  }
  throw bad();
}

/// Runs `work` (a study call) with the GIL released and SIGINT setting the interrupt request;
/// its Interrupted becomes KeyboardInterrupt, with the engine's word on what was kept as a note.
template <class Work>
study::SweepReport interruptible(Work&& work) {
  std::string kept;
  try {
    SigintGuard guard;
    py::gil_scoped_release release;
    return work();
  } catch (const Interrupted& e) {
    kept = e.what();
  }
  try {
    raise_keyboard_interrupt();
  } catch (py::error_already_set& e) {
    try {
      e.value().attr("add_note")("wallpush: interrupted: " + kept);
    } catch (py::error_already_set&) {  // a KeyboardInterrupt subclass without notes: as it is
    }
    throw;
  }
}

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

/// sweep: a sweep (a YAML path, or a dict with the same keys: file "", relative paths from the
/// current folder) run by the program's engine (study::run_sweep on the registered plants) into
/// the folder `out`, with `wallpush sweep`'s options: `jobs` threads (0: all cores), `shard` (None,
/// "I/N" or (I, N)), `resume`, `lockstep` (false: --no-lockstep), `plots` (false: --no-plots) and
/// `max_memory` (None or bytes). `temporary`: `out` is the package's own temporary folder (a shard
/// or a resume there would be lost: refused). SIGINT stops it (KeyboardInterrupt), leaving only
/// finished blocks in `out` (for `resume`).
py::dict sweep_py(py::handle spec, int jobs, const std::string& out, bool temporary, py::handle shard, bool resume,
                  bool lockstep, bool plots, py::handle max_memory) {
  study::SweepOptions opt;
  std::tie(opt.shard, opt.shards) = shard_of(shard);
  if (jobs < 0) throw InputError("", 0, "--jobs", "must be >= 0 (0: all cores), not " + std::to_string(jobs));
  if (temporary && opt.shards > 1)
    throw InputError("", 0, "--shard", "needs out= (the folder where the shard's blocks and part.json stay for merge)");
  if (temporary && resume) throw InputError("", 0, "--resume", "needs out= (the folder of the sweep to resume)");
  opt.limits = memory_limits(max_memory);
  study::SweepSpec s;
  if (py::isinstance<py::dict>(spec)) {
    s = study::parse_sweep(to_yaml(spec, ""), "", "");
    study::validate_axes(s);
  } else {
    s = study::load_sweep(path_text(spec));
  }
  opt.out = out;
  opt.jobs = jobs;
  opt.resume = resume;
  opt.lockstep = lockstep;
  opt.plots = plots;
  return report_dict(interruptible([&] { return study::run_sweep(s, study::registered_plants_run(), opt); }));
}

/// merge: `wallpush merge` (study::merge_parts) of the shard folders `parts` into `out`; as the
/// program, a part inside `out` (which the merge replaces) is refused before anything is written.
py::dict merge_py(const std::vector<std::string>& parts, const std::string& out, bool plots, py::handle max_memory) {
  const std::vector<std::filesystem::path> folders(parts.begin(), parts.end());
  const study::SweepLimits limits = memory_limits(max_memory);
  return report_dict(interruptible([&] { return study::merge_parts(folders, out, plots, limits); }));
}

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

PYBIND11_MODULE(_wallpush, m) {
  m.doc() = "wallpush's C++ core (pybind11); use the package `wallpush`. Units: SI and radians.";
  modules::register_modules();  // every plant and controller the program knows
  m.attr("__version__") = WALLPUSH_VERSION;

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

  py::class_<Controller, PyController>(
      m, "Controller",
      "Base of a controller written in Python: set `period` (s, a whole multiple of the scenario's time_step) "
      "and define update(self, t, y, sp) -> Command (t in s, y a Measurement, sp the Setpoints); optionally "
      "reset(self). Passed as run(..., controller=c) it runs through the same loop, mixer and saturation as a "
      "built-in one.")
      .def(py::init<>())
      .def_property(
          "period",
          [](const Controller& c) -> py::object {
            if (const auto* p = dynamic_cast<const PyController*>(&c))
              return std::isnan(p->period_value) ? py::object(py::none()) : py::object(py::float_(p->period_value));
            return py::float_(c.period());
          },
          [](Controller& c, double v) {
            auto* p = dynamic_cast<PyController*>(&c);
            if (!p) throw py::attribute_error("a built-in controller's period is set by its scenario");
            if (!(std::isfinite(v) && v > 0)) throw py::value_error("period must be a positive number of seconds");
            p->period_value = v;
          },
          "Update period, s.")
      .def_property_readonly("name", &Controller::name, "Short name (the class name for a Python controller).")
      .def("reset", &Controller::reset, "Restores the initial internal state (the loop calls it before a run).")
      .def(
          "update",
          [](Controller& c, double t, const Measurement& y, const Setpoints& sp) {
            if (auto* p = dynamic_cast<PyController*>(&c)) return p->update_from_python(t, y, sp);
            return c.update(t, y, sp);
          },
          py::arg("t"), py::arg("y"), py::arg("sp"),
           "The command for the next period: t (s), y (Measurement), sp (Setpoints).");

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
          [](const ContactController& c) {
            const ContactGains& g = c.gains();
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
          "model_weight", [](const ContactController& c) { return c.model().mass * kGravity; },
          "m g of the controller's vehicle model, N.")
      .def(
          "pitch_setpoint", [](const ContactController& c, double force) { return pitch_for_force(c.model(), force); },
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

  m.def("load_scenario", &load_scenario_py, py::arg("scenario"), py::arg("sets") = std::vector<std::string>{},
        "The validated scenario (path or dict) with the `--set` overrides applied, as plain data.");
  m.def("run", &run_py, py::arg("scenario"), py::arg("sets") = std::vector<std::string>{},
        py::arg("controller") = nullptr, py::arg("lab_log") = std::vector<std::string>{},
        "Runs a scenario; returns (summary, column names, columns). Use wallpush.run.");
  m.def("fit", &fit_py, py::arg("log"), py::arg("map"), py::arg("vehicle"), py::arg("options"),
        "`wallpush fit`: returns fit.json's object (plain data). Use wallpush.fit.");
  m.def("sweep", &sweep_py, py::arg("spec"), py::arg("jobs"), py::arg("out"), py::arg("temporary"), py::arg("shard"),
        py::arg("resume"), py::arg("lockstep"), py::arg("plots"), py::arg("max_memory"),
        "`wallpush sweep` into the folder `out`; returns the report (runs, warnings, ...). Use wallpush.sweep.");
  m.def("merge", &merge_py, py::arg("parts"), py::arg("out"), py::arg("plots"), py::arg("max_memory"),
        "`wallpush merge` of shard folders into `out`; returns the report. Use wallpush.merge.");
  m.def("design_defaults", &design_defaults_py, "The design's default inputs (force_range N, Q, R diagonals, model).");
  m.def("design", &design_py, py::arg("vehicle"), py::arg("force_range"), py::arg("Q"), py::arg("R"), py::arg("model"),
        "The contact-yaw LQR design as `wallpush design --json` gives it (plain data). Use wallpush.design.");
  m.def("common_columns", &common_columns, "The time-series columns every plant writes, in order.");
  m.def("plant_names", &plant_names, "The registered plants.");
  m.def("controller_names", &controller_names, "The registered controllers.");
}
