// python/src/py_controller.hpp: controllers written in Python: the trampoline of
// wallpush.Controller (PyController), the fields of Measurement, Setpoints and Command as fast
// CPython descriptors, Command's fast __init__ and an update's result read as a Command.
#pragma once

#include <pybind11/pybind11.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "wallpush/controller.hpp"

namespace wallpush::python {

namespace py = pybind11;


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
/// with keywords and a Python controller makes one an update.
PyObject* command_init(PyObject* self, PyObject* args, PyObject* kwargs);

/// An update's result as a Command: a wallpush.Command, or a tuple of four numbers (thrust N,
/// torque_roll, torque_pitch, torque_yaw N m: the cheaper one to make in Python). Else TypeError.
Command command_of(const py::object& c);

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

}  // namespace wallpush::python
