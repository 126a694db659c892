// python/src/convert.hpp: what the extension converts between Python and the C++ library: the
// Python InputError raised for a C++ InputError, Python data as YAML nodes (a dict scenario goes
// through the same strict parser as a file), YAML and JSON as Python data, paths, and a
// scenario's source (a path or a dict, with its `--set` overrides).
#pragma once

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wallpush/error.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::python {

namespace py = pybind11;

/// The Python class wallpush.InputError (a ValueError), created once at import.
extern PyObject* input_error_type;

/// Raises the Python InputError for `e`: its message is InputError::what(), the line the program
/// prints after "wallpush: error: ", with attributes file, line, key and problem.
void raise_input_error(const InputError& e);

/// Python data (dict with str keys, list/tuple, str, bool, int, float, None, NumPy scalars and
/// arrays) as a yaml-cpp node; `where` is the dotted key, for the error naming what cannot be
/// converted.
YAML::Node to_yaml(py::handle o, const std::string& where);

/// A YAML node as plain Python data: maps to dicts, sequences to lists, and a scalar to bool,
/// int, float or None when YAML would read it so (a quoted scalar stays a str).
py::object from_yaml(const YAML::Node& n);

/// A JSON value (summary.json's object) as Python data.
py::object from_json(const nlohmann::json& j);

/// A path argument (str or os.PathLike) as text.
std::string path_text(py::handle p);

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
ScenarioSource read_source(py::handle scenario, const std::vector<std::string>& sets);

/// Parses a source with the strict parser (which also resolves the gains).
Scenario parse_source(const ScenarioSource& src);

}  // namespace wallpush::python
