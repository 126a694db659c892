// wallpush/commands/inspect_command.hpp: `wallpush log inspect` as one library call: what the
// log readers make of one file or of a mapping. The program (app/cmd_log.cpp) and the Python
// package (wallpush.inspect) both call inspect_command.
#pragma once

#include <string>

#include "wallpush/commands/options.hpp"
#include "wallpush/logs/inspect.hpp"

namespace wallpush::commands {

/// What `wallpush log inspect` takes, by its options.
struct InspectRequest {
  std::string file;    ///< a log file (exactly one of file and map)
  std::string map;     ///< --map: a mapping YAML
  std::string format;  ///< --format: the file's format; empty: detected
};

/// `wallpush log inspect`'s options (names, fields, help).
const Schema<InspectRequest>& inspect_options();

/// The description of r.file (in r.format, or detected) or of the mapping r.map, with the fit's
/// default memory budget (a common time base beyond it is described as the fit's refusal).
/// Throws InputError for a bad request or a bad file (the reader's file, line or row, key).
logs::LogDescription inspect_command(const InspectRequest& r);

}  // namespace wallpush::commands
