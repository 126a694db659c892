// python/src/py_controller.cpp: Command's fast __init__ and an update's result as a Command
// (py_controller.hpp).
#include "py_controller.hpp"

namespace wallpush::python {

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

}  // namespace wallpush::python
