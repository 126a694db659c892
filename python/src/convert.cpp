// python/src/convert.cpp: conversions between Python and the C++ library (convert.hpp).
#include "convert.hpp"

#include <cmath>
#include <filesystem>

namespace wallpush::python {

// ---------------------------------------------------------------------------------------------
// InputError: a Python exception (a ValueError) with the C++ InputError's file, line, key and
// problem; its message is InputError::what(), the line the program prints after "wallpush: error: ".

PyObject* input_error_type = nullptr;  // created once at import, kept for the process's life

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

std::string path_text(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>(); }

}  // namespace wallpush::python
