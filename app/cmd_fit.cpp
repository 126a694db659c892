// app/cmd_fit.cpp: `wallpush fit [LOG.csv] [--map MAP.yaml] [-o DIR] [--model report|multibody]
// [--vehicle FILE] [--params FILE] [--fix name=value] [--free name] [--write-vehicle FILE]`:
// identifies the inertias of the report's or the exact model (and optional command scales) and
// the wall friction from a lab log (commands/fit_command.hpp), with a summary of the estimates.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options_cli.hpp"
#include "wallpush/commands/fit_command.hpp"

namespace wallpush::app {

namespace {
/// The command line's options: the library's request (fit_request.hpp) and the printing.
struct FitOptions : fit::FitRequest {
  bool quiet = false;
};

int do_fit(const FitOptions& o) {
  const fit::FitOutcome r = commands::fit_command(o);
  const fit::FitModel model = fit::fit_model_from_name(o.model);
  for (const auto& w : r.id.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  if (!o.quiet) {
    std::cout << "fit of " << r.log.source << ": " << r.log.size() << " samples, " << r.log.segments.size() << " segment(s), "
              << (r.id.inertia.converged ? "converged" : "NOT converged") << "\n";
    for (int p : fit::model_parameters(model)) {
      const auto& e = r.id.params[static_cast<std::size_t>(p)];
      if (e.fixed) continue;
      std::cout << "  " << fit::param_name(p) << " = " << e.value << " +- " << e.std << " " << fit::param_unit(p)
                << (e.identifiable ? "" : "  (not identifiable: " + e.note + ")") << "\n";
    }
    std::cout << "wrote " << o.out << (o.write_vehicle.empty() ? "" : " and " + o.write_vehicle) << "\n";
  }
  return 0;
}
}  // namespace

void register_fit(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* c = app.add_subcommand(
      "fit", "Identify inertias (kg m^2), command scales and wall friction from a lab log; writes fit.json and plots to DIR.");
  add_options(c, std::static_pointer_cast<fit::FitRequest>(o), commands::fit_options());
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  c->callback([o, &cmds] { cmds.action = [o] { return do_fit(*o); }; });
}

}  // namespace wallpush::app
