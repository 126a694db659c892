// app/cmd_design.cpp: `wallpush design [--vehicle FILE] [--force-range LO HI] [--model M] [--json]`:
// the contact-yaw LQR design of section 4.2/5.1 (A, B, Q, R, K, N, closed-loop poles).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "wallpush/design.hpp"
#include "wallpush/error.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::app {

namespace {
/// The command's options; their defaults are the design's (DesignInputs).
struct DesignOptions {
  std::string vehicle;
  std::vector<double> force_range{DesignInputs{}.force_lo, DesignInputs{}.force_hi};
  std::vector<double> q{DesignInputs{}.Q(0, 0), DesignInputs{}.Q(1, 1), DesignInputs{}.Q(2, 2), DesignInputs{}.Q(3, 3)};
  std::vector<double> r{DesignInputs{}.R(0, 0), DesignInputs{}.R(1, 1)};
  bool json = false, report_matrices = false;
  std::string model = DesignInputs{}.model;
};

/// The report's printed, rounded matrices: eq. 17's A (eq. 20 has a misprint) and eq. 21's B.
void report_matrices(DesignInputs* in) {
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0, 0, 0, 19.1, 0, 0, 0, 0, 1, 0, 0, 0, 0;
  Eigen::Matrix<double, 4, 2> B;
  B << 0, 0, -1.15, 2.18, 0, 0, 35.7, 0;
  in->A = A;
  in->B = B;
}

int do_design(const DesignOptions& o) {
  const VehicleParams v = o.vehicle.empty() ? VehicleParams{} : load_vehicle_file(o.vehicle);
  DesignInputs in = design_inputs(o.force_range[0], o.force_range[1], o.q, o.r, o.model);
  if (o.report_matrices && o.model != "report")
    throw InputError("", 0, "--report-matrices", "gives the report's printed matrices: it cannot go with --model " + o.model);
  if (o.report_matrices) report_matrices(&in);
  const ContactYawDesign d = design_contact_yaw(v, in);
  if (!d.ok()) throw InputError(o.vehicle, 0, "", "the contact-yaw LQR design failed: " + d.message);
  if (o.json) {
    const nlohmann::json j = design_json(d, v.name);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const Eigen::IOFormat f(5, 0, "  ", "\n", "    [", "]");
  std::cout << std::setprecision(6) << "contact-yaw LQR design (report section 4.2, 5.1); vehicle: " << v.name
            << "; model: " << d.model_source << "\n"
            << "theta_bar = " << d.theta_bar << " rad (eq. 12), T = " << d.thrust << " N (eq. 13)\n"
            << "x = [Psi (rad), Psi' (rad/s), phi (rad), phi' (rad/s)], u = [tau_phi, tau_psi] (N m)\n"
            << (o.model == "report" ? "A (eq. 17) =\n" : "A (exact model, linearised) =\n") << d.A.format(f)
            << (o.model == "report" ? "\nB (eq. 21) =\n" : "\nB (exact model, linearised) =\n") << d.B.format(f) << "\nQ =\n" << d.Q.format(f)
            << "\nR =\n" << d.R.format(f) << "\nK (eq. 24) =\n" << d.K.format(f) << "\nN (eq. 25) =\n"
            << d.N.format(f) << "\nclosed-loop poles (1/s):\n";
  for (int i = 0; i < d.closed_loop_poles.size(); ++i)
    std::cout << "    " << d.closed_loop_poles[i].real() << (d.closed_loop_poles[i].imag() < 0 ? " - " : " + ")
              << std::abs(d.closed_loop_poles[i].imag()) << "i\n";
  std::cout << "Riccati residual " << d.riccati_residual << "\n";
  return 0;
}
}  // namespace

void register_design(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* c = app.add_subcommand("design", "Design the contact-yaw LQR gains (eq. 17-25) and print A, B, Q, R, K, N and the closed-loop poles.");
  c->add_option("--vehicle", o->vehicle, "Vehicle YAML file (default: the report's vehicle)")->check(CLI::ExistingFile);
  c->add_option("--force-range", o->force_range, "LO HI: force range in N whose pitch extremes are averaged (eq. 12); default 2 15")->expected(2);
  c->add_option("--Q", o->q, "Diagonal of Q for [Psi, Psi', phi, phi'] (default 1 0 1 0)")->expected(4);
  c->add_option("--R", o->r, "Diagonal of R for [tau_phi, tau_psi] (default 1 5)")->expected(2);
  c->add_option("--model", o->model,
                 "Model A and B are derived from: report (eq. 17, the rigid plant's) or multibody (the exact dynamics "
                 "linearised at the design pitch); default report");
  c->add_flag("--report-matrices", o->report_matrices, "Use the report's printed, rounded A (eq. 17) and B (eq. 21) instead of deriving them");
  c->add_flag("--json", o->json, "Print JSON (keys theta_bar, thrust, A, B, Q, R, K, N, closed_loop_poles)");
  c->callback([o, &cmds] { cmds.action = [o] { return do_design(*o); }; });
}

}  // namespace wallpush::app
