// wallpush/process.cpp: run_program() with posix_spawnp and waitpid (see process.hpp).
#include "wallpush/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace wallpush {

namespace fs = std::filesystem;

std::string ProgramResult::problem() const {
  if (!failure.empty()) return failure;
  if (signal != 0) return "ended by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  if (exit_code != 0) return "exit status " + std::to_string(exit_code);
  return "";
}

namespace {
/// The file actions and attributes of one spawn, released however the function is left.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  SpawnSetup() { posix_spawn_file_actions_init(&actions); }
  ~SpawnSetup() { posix_spawn_file_actions_destroy(&actions); }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

ProgramResult start_failure(const std::string& why, const fs::path& output_log) {
  ProgramResult r;
  r.failure = why;
  std::ofstream(output_log, std::ios::trunc) << "wallpush: " << why << "\n";
  return r;
}
}  // namespace

ProgramResult run_program(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& output_log) {
  if (argv.empty() || argv[0].empty()) return start_failure("no program to start", output_log);
  const std::string& name = argv[0];
  std::error_code ec;
  if (!fs::is_directory(cwd, ec))
    return start_failure("cannot start '" + name + "': '" + cwd.string() + "' is not a folder", output_log);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  SpawnSetup s;
  // In this order: the log is opened relative to the caller's folder, then the child enters cwd.
  int rc = posix_spawn_file_actions_addopen(&s.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (rc == 0)
    rc = posix_spawn_file_actions_addopen(&s.actions, STDOUT_FILENO, output_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (rc == 0) rc = posix_spawn_file_actions_adddup2(&s.actions, STDOUT_FILENO, STDERR_FILENO);
  if (rc == 0) rc = posix_spawn_file_actions_addchdir_np(&s.actions, cwd.c_str());
  if (rc != 0) return start_failure("cannot start '" + name + "': " + std::strerror(rc), output_log);
  pid_t pid = -1;
  rc = posix_spawnp(&pid, name.c_str(), &s.actions, nullptr, args.data(), environ);
  if (rc != 0) return start_failure("cannot start '" + name + "': " + std::strerror(rc), output_log);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno == EINTR) continue;  // a signal (e.g. the interrupt handler) came while waiting
    ProgramResult r;
    r.failure = "waiting for '" + name + "' failed: " + std::strerror(errno);
    return r;
  }
  ProgramResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace wallpush
