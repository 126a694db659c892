// wallpush/commands/design_command.hpp: `wallpush design` as one library call: the contact-yaw
// LQR design (report sections 4.2 and 5.1) of a vehicle for a force range, weights and a model.
// The program (app/cmd_design.cpp) and the Python package (wallpush.design) both call
// design_command.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wallpush/commands/options.hpp"
#include "wallpush/design.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush::commands {

/// What `wallpush design` takes, by its options (SI units); the defaults are the design's
/// (DesignInputs).
struct DesignRequest {
  std::string vehicle;  ///< --vehicle: vehicle YAML file; empty: the report's vehicle
  std::vector<double> force_range{DesignInputs{}.force_lo, DesignInputs{}.force_hi};  ///< --force-range LO HI, N
  std::vector<double> Q{DesignInputs{}.Q(0, 0), DesignInputs{}.Q(1, 1), DesignInputs{}.Q(2, 2),
                        DesignInputs{}.Q(3, 3)};  ///< --Q: diagonal of Q for [Psi, Psi', phi, phi']
  std::vector<double> R{DesignInputs{}.R(0, 0), DesignInputs{}.R(1, 1)};  ///< --R: diagonal of R for [tau_phi, tau_psi]
  std::string model = DesignInputs{}.model;  ///< --model: report or a plant that linearises itself
  bool report_matrices = false;              ///< --report-matrices: the report's printed A and B
};

/// `wallpush design`'s options (names, fields, help with units, checks).
const Schema<DesignRequest>& design_options();

/// A design and the vehicle it is for.
struct DesignOutcome {
  VehicleParams vehicle;   ///< the vehicle designed for
  ContactYawDesign design;  ///< A, B, Q, R, K, N, the closed-loop poles
  nlohmann::json json;     ///< `wallpush design --json`'s object (design_json)
};

/// Designs for `r`: the vehicle of r.vehicle (a file), or `vehicle` when given (a caller's own:
/// Python's built-in names and dicts). Throws InputError naming the option (--force-range, --Q,
/// --R, --model, --report-matrices) or the vehicle file for bad input and for a failed design.
DesignOutcome design_command(const DesignRequest& r, const VehicleParams* vehicle = nullptr);

}  // namespace wallpush::commands
