// wallpush/interrupt.hpp: a process-wide request to stop long work early. The program's
// SIGINT/SIGTERM handlers set it (the only thing a signal handler may safely do); the
// simulation loop and the sweep workers poll it and return "interrupted", so outputs are
// never left half-written.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace wallpush {

/// The flag; lock-free, safe to set from a signal handler.
std::atomic<bool>& interrupt_requested();

/// Thrown when work is abandoned because of an interrupt request (e.g. by
/// OutputDirectory::commit(), which then removes its temporary directory instead of renaming).
class Interrupted : public std::runtime_error {
 public:
  /// what: what was kept and how to continue (the program prints it after "interrupted: ").
  explicit Interrupted(const std::string& what = "nothing half-written was left behind") : std::runtime_error(what) {}
};

/// The signal that set it (0 if none), for the exit code 128 + signal.
std::atomic<int>& interrupt_signal();

}  // namespace wallpush
