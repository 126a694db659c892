// app/cmd_log.cpp: `wallpush log inspect FILE [--format F] [--json]` and `wallpush log inspect
// --map MAP.yaml [--json]`: what the log readers make of a file or a mapping (logs/inspect.hpp):
// format and version, rows, time span, median step and rate per stream, gaps and segments,
// columns with their canonical names and units, conversions, rigid bodies, warnings.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "wallpush/error.hpp"
#include "wallpush/logs/inspect.hpp"
#include "wallpush/limits.hpp"

namespace wallpush::app {

namespace {
struct InspectOptions {
  std::string file, map, format;
  bool json = false;
};

int do_inspect(const InspectOptions& o) {
  if (o.file.empty() == o.map.empty())
    throw InputError("", 0, "FILE", "give either a log file or --map MAP.yaml (not both)");
  if (!o.map.empty() && !o.format.empty())
    throw InputError("", 0, "--format", "is for a single FILE; a mapping names each stream's format");
  // The fit's default memory budget (half of the memory): a common time base beyond it is the
  // fit's refusal, described, not an allocation.
  logs::LogLimits limits;
  limits.memory_budget = default_memory_budget();
  const logs::LogDescription d = o.map.empty() ? logs::describe_file(o.file, o.format) : logs::describe_mapping(o.map, limits);
  if (o.json) std::cout << logs::inspect_json(d).dump(2) << "\n";
  else std::cout << logs::inspect_text(d);
  return 0;
}

std::string format_list() {
  std::string s;
  for (const auto& f : logs::inspect_formats()) s += (s.empty() ? "" : ", ") + f;
  return s;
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
  c->add_option("file", o->file, "A log file: one instrument's export, a ULog (.ulg) or a canonical CSV");
  c->add_option("--map", o->map, "A mapping YAML (as for wallpush fit --map): every stream and the log the fit would make");
  c->add_option("--format", o->format,
                "The file's format: " + format_list() +
                    ". Default: detected, in that order (ULog magic bytes; Motive line 1 'Format Version'; an ATI "
                    "'Status' header row; a header starting with 'timestamp' (ulog2csv); t and every required "
                    "canonical column; else csv)");
  c->add_flag("--json", o->json, "Write the description as JSON (the same numbers, SI units: s, Hz, m, rad, N)");
  c->callback([o, &cmds] { cmds.action = [o] { return do_inspect(*o); }; });
}

}  // namespace wallpush::app
