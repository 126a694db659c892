// app/cmd_log.cpp: `wallpush log inspect FILE [--format F] [--json]` and `wallpush log inspect
// --map MAP.yaml [--json]`: what the log readers make of a file or a mapping
// (commands/inspect_command.hpp): format and version, rows, time span, median step and rate per
// stream, gaps and segments, columns with their canonical names and units, conversions, rigid
// bodies, warnings; as text or JSON.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options_cli.hpp"
#include "wallpush/commands/inspect_command.hpp"

namespace wallpush::app {

namespace {
/// The command line's options: the library's request and the printing.
struct InspectOptions : commands::InspectRequest {
  bool json = false;
};

int do_inspect(const InspectOptions& o) {
  const logs::LogDescription d = commands::inspect_command(o);
  if (o.json) std::cout << logs::inspect_json(d).dump(2) << "\n";
  else std::cout << logs::inspect_text(d);
  return 0;
}
}  // namespace

void register_log(CLI::App& app, Commands& cmds) {
  CLI::App* log = app.add_subcommand("log", "Lab logs: what the readers make of a file or a mapping (inspect)");
  log->require_subcommand(1);
  auto o = std::make_shared<InspectOptions>();
  CLI::App* c = log->add_subcommand(
      "inspect",
      "Describe a lab log as the readers see it: format and version, rows, time span (s), median step (s) and rate (Hz) "
      "per stream, gaps (steps over 3 median steps: count, longest in s, where), the segments the fit would make and "
      "a suggested max_gap (s) when there are more than 5, every column with its unit and canonical name, unit and "
      "frame conversions, rigid bodies with names and IDs, warnings. Bad input: exit 2 with the reader's one line.");
  add_options(c, std::static_pointer_cast<commands::InspectRequest>(o), commands::inspect_options());
  c->add_flag("--json", o->json, "Write the description as JSON (the same numbers, SI units: s, Hz, m, rad, N)");
  c->callback([o, &cmds] { cmds.action = [o] { return do_inspect(*o); }; });
}

}  // namespace wallpush::app
