// app/cmd_design.cpp: `wallpush design [--vehicle FILE] [--force-range LO HI] [--model M] [--json]`:
// the contact-yaw LQR design of section 4.2/5.1 (commands/design_command.hpp) printed as text
// (A, B, Q, R, K, N, closed-loop poles) or as JSON.
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options_cli.hpp"
#include "wallpush/commands/design_command.hpp"

namespace wallpush::app {

namespace {
/// The command line's options: the library's request and the printing.
struct DesignOptions : commands::DesignRequest {
  bool json = false;
};

int do_design(const DesignOptions& o) {
  const commands::DesignOutcome out = commands::design_command(o);
  if (o.json) {
    std::cout << out.json.dump(2) << "\n";
    return 0;
  }
  const ContactYawDesign& d = out.design;
  const bool report = o.model == "report";
  const Eigen::IOFormat f(5, 0, "  ", "\n", "    [", "]");
  std::cout << std::setprecision(6) << "contact-yaw LQR design (report section 4.2, 5.1); vehicle: " << out.vehicle.name
            << "; model: " << d.model_source << "\n"
            << "theta_bar = " << d.theta_bar << " rad (eq. 12), T = " << d.thrust << " N (eq. 13)\n"
            << "x = [Psi (rad), Psi' (rad/s), phi (rad), phi' (rad/s)], u = [tau_phi, tau_psi] (N m)\n"
            << (report ? "A (eq. 17) =\n" : "A (exact model, linearised) =\n") << d.A.format(f)
            << (report ? "\nB (eq. 21) =\n" : "\nB (exact model, linearised) =\n") << d.B.format(f) << "\nQ =\n" << d.Q.format(f)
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
  add_options(c, std::static_pointer_cast<commands::DesignRequest>(o), commands::design_options());
  c->add_flag("--json", o->json, "Print JSON (keys theta_bar, thrust, A, B, Q, R, K, N, closed_loop_poles)");
  c->callback([o, &cmds] { cmds.action = [o] { return do_design(*o); }; });
}

}  // namespace wallpush::app
