// commands/design_command.cpp: `wallpush design` as a library call (design_command.hpp).
#include "wallpush/commands/design_command.hpp"

#include "wallpush/error.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::commands {

const Schema<DesignRequest>& design_options() {
  static const Schema<DesignRequest> s{
      {.name = "vehicle", .field = &DesignRequest::vehicle, .help = "Vehicle YAML file",
       .default_text = "the report's"},
      {.name = "force-range", .field = &DesignRequest::force_range,
       .help = "LO HI: force range in N whose pitch extremes are averaged (eq. 12)", .min_count = 2},
      {.name = "Q", .field = &DesignRequest::Q, .help = "Diagonal of Q for [Psi, Psi', phi, phi']", .min_count = 4},
      {.name = "R", .field = &DesignRequest::R, .help = "Diagonal of R for [tau_phi, tau_psi]", .min_count = 2},
      {.name = "model", .field = &DesignRequest::model,
       .help = "Model A and B are derived from: report (eq. 17, the rigid plant's) or multibody (the exact dynamics "
               "linearised at the design pitch)"},
      {.name = "report-matrices", .field = &DesignRequest::report_matrices,
       .help = "Use the report's printed, rounded A (eq. 17) and B (eq. 21) instead of deriving them"},
  };
  return s;
}

namespace {
/// The report's printed, rounded matrices: eq. 17's A (eq. 20 has a misprint) and eq. 21's B.
void report_matrices(DesignInputs* in) {
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0, 0, 0, 19.1, 0, 0, 0, 0, 1, 0, 0, 0, 0;
  Eigen::Matrix<double, 4, 2> B;
  B << 0, 0, -1.15, 2.18, 0, 0, 35.7, 0;
  in->A = A;
  in->B = B;
}
}  // namespace

DesignOutcome design_command(const DesignRequest& r, const VehicleParams* vehicle) {
  check_options(r, design_options());
  DesignOutcome o;
  o.vehicle = vehicle ? *vehicle : r.vehicle.empty() ? VehicleParams{} : load_vehicle_file(r.vehicle);
  DesignInputs in = design_inputs(r.force_range.at(0), r.force_range.at(1), r.Q, r.R, r.model);
  if (r.report_matrices && r.model != "report")
    throw InputError("", 0, "--report-matrices", "gives the report's printed matrices: it cannot go with --model " + r.model);
  if (r.report_matrices) report_matrices(&in);
  o.design = design_contact_yaw(o.vehicle, in);
  if (!o.design.ok()) throw InputError(r.vehicle, 0, "", "the contact-yaw LQR design failed: " + o.design.message);
  o.json = design_json(o.design, o.vehicle.name);
  return o;
}

}  // namespace wallpush::commands
