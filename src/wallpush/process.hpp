// wallpush/process.hpp: starting a helper program (gnuplot) from an argument vector, with no
// shell in between: no file or folder name is ever parsed as a command.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wallpush {

/// How a program started by run_program() ended.
struct ProgramResult {
  int exit_code = -1;   ///< its exit status when it exited, -1 otherwise
  int signal = 0;       ///< the signal that ended it, 0 when it exited
  std::string failure;  ///< why it could not be started or waited for ("" when it ran)
  /// True when it ran and exited with status 0.
  bool ok() const { return failure.empty() && signal == 0 && exit_code == 0; }
  /// "", or in words what went wrong: the failure, "exit status N" or "ended by signal N".
  std::string problem() const;
};

/// Runs argv[0] (looked up in PATH unless it contains a '/') with the arguments argv[1...]
/// passed as they are (posix_spawnp; no shell), in the working folder `cwd`, with standard
/// input from /dev/null and standard output and error both written to `output_log` (created
/// or truncated; a relative name is relative to the caller's working folder, not to `cwd`).
/// Waits for its end. The environment, signal mask and ignored signals are inherited. When it
/// cannot be started (program missing, `cwd` or `output_log` unusable) the result's failure
/// says why, and that text is also written to `output_log` if possible.
ProgramResult run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                          const std::filesystem::path& output_log);

}  // namespace wallpush
