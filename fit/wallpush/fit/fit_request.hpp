// wallpush/fit/fit_request.hpp: one `wallpush fit` as a library call: the log (a canonical CSV
// or a mapping YAML), the vehicle, the parameter options and the fit options in; the
// identification and fit.json's content out, plus (when asked) the program's output folder and
// vehicle file. The program (app/cmd_fit.cpp) and the Python package (wallpush.fit) both
// call run_fit, so for the same inputs they give the same fit.json.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wallpush/fit/fit_report.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush::fit {

/// What `wallpush fit` takes, by its options (SI units).
struct FitRequest {
  std::string log;                ///< canonical lab-log CSV (exactly one of log and map)
  std::string map;                ///< mapping YAML naming several instrument streams (--map)
  std::string vehicle;            ///< vehicle YAML (--vehicle); empty: the report's vehicle
  std::string params;             ///< parameter YAML (--params); empty: none
  std::string model = "report";   ///< --model: report or multibody
  std::vector<std::string> fix;   ///< --fix name=value
  std::vector<std::string> free;  ///< --free name
  double smoothing = 0.05;        ///< --smoothing: acceleration smoothing half-width, s (> 0)
  std::string discretisation = "zoh";  ///< --discretisation: zoh (a real vehicle) or euler (inertia_fit.hpp D1, D2)
  double slip_threshold = 0.01;   ///< --slip-threshold: sliding above this slip speed, m/s (> 0)
  std::uint64_t max_memory = 0;   ///< --max-memory, bytes; 0 = half of the machine's memory
  std::string out;                ///< output folder (fit.json, CSVs, plots); empty: nothing written
  bool plots = true;              ///< PNG plots in `out` (no --no-plots)
  std::string write_vehicle;      ///< --write-vehicle: vehicle YAML to write; empty: none
};

/// The result of one fit.
struct FitOutcome {
  logs::Log log;              ///< the log as read (source, samples, segments)
  VehicleParams vehicle;  ///< the starting vehicle
  Identification id;      ///< both fits (with the plot warnings, when plots were drawn)
  nlohmann::json json;    ///< fit.json's content (fit_json)
};

/// Runs the fit of `r`: throws InputError (file, line or row, key; a bad option names it, e.g.
/// "--smoothing") for bad input before anything is written, a vehicle file inside `out` among it
/// (refuse_inside_output); the folder `out` and the vehicle file appear whole or not at all, the
/// folder before the vehicle file.
FitOutcome run_fit(const FitRequest& r);

}  // namespace wallpush::fit
