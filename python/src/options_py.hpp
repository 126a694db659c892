// python/src/options_py.hpp: a command's keyword arguments read through its option schema
// (wallpush/commands/options.hpp): each keyword is the program's long option with `_` for `-`
// (a negated flag also by its program name: plots=False or no_plots=True), None keeps the
// default, and an unknown keyword or a value of the wrong type is an InputError naming the
// option as the program spells it. The ranges are checked by the command's library call.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <type_traits>
#include <vector>

#include "convert.hpp"
#include "wallpush/commands/options.hpp"

namespace wallpush::python {

namespace detail {

/// The Python repr of `v`, for messages.
inline std::string repr_of(py::handle v) { return py::repr(v).cast<std::string>(); }

/// `v` as a text (str or os.PathLike); `option` names it in the error.
inline std::string text_of(const std::string& option, py::handle v) {
  if (!py::isinstance<py::str>(v) && !py::hasattr(v, "__fspath__"))
    throw InputError("", 0, option, "must be a string or a path, not " + repr_of(v));
  return path_text(v);
}

/// `v` as a list of texts: a str, a list of str, or a dict {name: value} as "name=value" (--fix).
inline std::vector<std::string> texts_of(const std::string& option, py::handle v) {
  const auto bad = [&] { return InputError("", 0, option, "must be a string or a list of strings, not " + repr_of(v)); };
  if (py::isinstance<py::str>(v) || py::hasattr(v, "__fspath__")) return {path_text(v)};
  std::vector<std::string> l;
  if (py::isinstance<py::dict>(v)) {
    for (auto item : py::reinterpret_borrow<py::dict>(v)) {
      const py::handle x = item.second;
      const std::string value = py::isinstance<py::float_>(x) ? repr_of(x) : py::str(x).cast<std::string>();
      l.push_back(py::str(item.first).cast<std::string>() + "=" + value);
    }
    return l;
  }
  if (!py::isinstance<py::sequence>(v)) throw bad();
  for (py::handle x : py::reinterpret_borrow<py::sequence>(v)) {
    if (!py::isinstance<py::str>(x) && !py::hasattr(x, "__fspath__")) throw bad();
    l.push_back(path_text(x));
  }
  return l;
}

/// `v` as a number (an int, a float or a NumPy scalar; not a bool or a str).
inline double number_of(const std::string& option, py::handle v) {
  if (py::isinstance<py::bool_>(v) || py::isinstance<py::str>(v) ||
      !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) || py::hasattr(v, "__float__")))
    throw InputError("", 0, option, "must be a number, not " + repr_of(v));
  return PyFloat_AsDouble(v.ptr());
}

/// `v` as a sequence of numbers.
inline std::vector<double> numbers_of(const std::string& option, py::handle v) {
  if (py::isinstance<py::str>(v) || !py::isinstance<py::sequence>(v))
    throw InputError("", 0, option, "must be a sequence of numbers, not " + repr_of(v));
  std::vector<double> x;
  for (py::handle e : py::reinterpret_borrow<py::sequence>(v)) x.push_back(number_of(option, e));
  return x;
}

/// `v` as a whole number (an int, not a bool); `unsigned_only`: >= 0.
inline long long whole_of(const std::string& option, py::handle v, bool unsigned_only) {
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v) || (unsigned_only && v.cast<long long>() < 0))
    throw InputError("", 0, option,
                     std::string("must be a whole number") + (unsigned_only ? " >= 0" : "") + ", not " + repr_of(v));
  return v.cast<long long>();
}

}  // namespace detail

/// Fills `r` from the keywords `kwargs` through `schema`; `function` names the Python function
/// for an unknown keyword's message ("wallpush.fit").
template <class R>
void apply_options(R& r, const commands::Schema<R>& schema, const py::dict& kwargs, const std::string& function) {
  for (auto item : kwargs) {
    const std::string key = py::str(item.first).cast<std::string>();
    const py::handle v = item.second;
    const commands::Option<R>* found = nullptr;
    bool inverted = false;
    for (const auto& o : schema) {
      const std::string name = commands::python_name(o);
      if (key == name) found = &o;
      else if (o.negated && key == "no_" + name) found = &o, inverted = true;
      if (found) break;
    }
    if (!found) {
      std::string option = "--" + key;
      for (char& c : option)
        if (c == '_') c = '-';
      throw InputError("", 0, option, "is not an option of " + function + " (its options: " + commands::python_names(schema) + ")");
    }
    if (v.is_none()) continue;
    const commands::Option<R>& o = *found;
    std::visit(
        [&](auto field) {
          auto& x = r.*field;
          using V = std::decay_t<decltype(x)>;
          const std::string option = commands::cli_name(o);
          if constexpr (std::is_same_v<V, std::string>) x = detail::text_of(option, v);
          else if constexpr (std::is_same_v<V, std::vector<std::string>>) x = detail::texts_of(option, v);
          else if constexpr (std::is_same_v<V, bool>) x = (PyObject_IsTrue(v.ptr()) == 1) != inverted;
          else if constexpr (std::is_same_v<V, double>) x = detail::number_of(option, v);
          else if constexpr (std::is_same_v<V, std::vector<double>>) x = detail::numbers_of(option, v);
          else if constexpr (std::is_same_v<V, std::uint64_t>) x = static_cast<std::uint64_t>(detail::whole_of(option, v, true));
          else x = static_cast<V>(detail::whole_of(option, v, false));
        },
        o.field);
  }
}

}  // namespace wallpush::python
