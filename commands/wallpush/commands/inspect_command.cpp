// commands/inspect_command.cpp: `wallpush log inspect` as a library call (inspect_command.hpp).
#include "wallpush/commands/inspect_command.hpp"

#include "wallpush/error.hpp"
#include "wallpush/limits.hpp"

namespace wallpush::commands {

namespace {
std::string format_list() {
  std::string s;
  for (const auto& f : logs::inspect_formats()) s += (s.empty() ? "" : ", ") + f;
  return s;
}
}  // namespace

const Schema<InspectRequest>& inspect_options() {
  static const Schema<InspectRequest> s{
      {.name = "file", .field = &InspectRequest::file,
       .help = "A log file: one instrument's export, a ULog (.ulg) or a canonical CSV", .positional = true},
      {.name = "map", .field = &InspectRequest::map,
       .help = "A mapping YAML (as for wallpush fit --map): every stream and the log the fit would make"},
      {.name = "format", .field = &InspectRequest::format,
       .help = "The file's format: " + format_list() +
               ". Default: detected, in that order (ULog magic bytes; Motive line 1 'Format Version'; an ATI 'Status' "
               "header row; a header starting with 'timestamp' (ulog2csv); t and every required canonical column; "
               "else csv)"},
  };
  return s;
}

logs::LogDescription inspect_command(const InspectRequest& r) {
  check_options(r, inspect_options());
  if (r.file.empty() == r.map.empty()) throw InputError("", 0, "FILE", "give either a log file or --map MAP.yaml (not both)");
  if (!r.map.empty() && !r.format.empty())
    throw InputError("", 0, "--format", "is for a single FILE; a mapping names each stream's format");
  // The fit's default memory budget (half of the memory): a common time base beyond it is the
  // fit's refusal, described, not an allocation.
  logs::LogLimits limits;
  limits.memory_budget = default_memory_budget();
  return r.map.empty() ? logs::describe_file(r.file, r.format) : logs::describe_mapping(r.map, limits);
}

}  // namespace wallpush::commands
