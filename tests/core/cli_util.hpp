// tests/core/cli_util.hpp: helpers to run the built `wallpush` program from tests and read
// what it wrote (exit code, stderr, files); runs in the background (to signal them) or with
// a limit on the size of the files they write (a full disk); damaged versions of input files.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace wallpush::test {

/// Result of one program run.
struct CliResult {
  int code = -1;
  std::string out, err;
};

/// A fresh empty scratch folder under the system temp dir.
inline std::filesystem::path scratch(const std::string& name) {
  static std::mt19937_64 rng(std::random_device{}());
  auto p = std::filesystem::temp_directory_path() / ("wallpush-test-" + name + "-" + std::to_string(rng() % 1000000000));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The lines of a text file (without their newlines).
inline std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::istringstream in(read_file(p));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

/// A path in single quotes, for the shell-quoted argument strings of run_cli (test paths hold
/// no single quote).
inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// Runs `wallpush ARGS` (a shell-quoted argument string) and captures exit code and streams.
inline CliResult run_cli(const std::string& args) {
  const auto dir = scratch("cli");
  const std::string cmd = std::string("'") + WALLPUSH_EXE + "' " + args + " > '" + (dir / "out").string() + "' 2> '" +
                          (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(dir / "out");
  r.err = read_file(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

/// A `wallpush` started in the background (stdout and stderr to files in its own folder).
struct Background {
  pid_t pid = -1;
  std::filesystem::path dir;
  /// Waits for the end; the exit code, or -signal when a signal ended it.
  CliResult wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
    r.out = read_file(dir / "out");
    r.err = read_file(dir / "err");
    std::filesystem::remove_all(dir);
    return r;
  }
};

/// Starts `wallpush ARGS` (shell words). max_file_bytes > 0 limits the size of every file it
/// writes (RLIMIT_FSIZE, with SIGXFSZ ignored: a write beyond it fails with EFBIG, as on a full
/// disk); root is not exempt from it, unlike from file permissions.
inline Background start_cli(const std::string& args, std::uint64_t max_file_bytes = 0) {
  Background b;
  b.dir = scratch("bg");
  const std::string cmd = std::string("exec '") + WALLPUSH_EXE + "' " + args + " > '" + (b.dir / "out").string() +
                          "' 2> '" + (b.dir / "err").string() + "'";
  b.pid = ::fork();
  if (b.pid == 0) {
    if (max_file_bytes > 0) {
      const rlimit lim{max_file_bytes, max_file_bytes};
      ::setrlimit(RLIMIT_FSIZE, &lim);
      ::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
    }
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return b;
}

/// Runs `wallpush ARGS` with every written file limited to max_file_bytes (see start_cli).
inline CliResult run_cli_limited(const std::string& args, std::uint64_t max_file_bytes) {
  return start_cli(args, max_file_bytes).wait();
}

/// Number of lines of a text (its '\n').
inline long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

/// Entries of a folder whose names start with `prefix` (e.g. left-over temporary folders).
inline std::vector<std::string> entries_starting(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::string> v;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0) v.push_back(it->path().filename().string());
  return v;
}

/// "" when `r` is a clean refusal of bad input: exit code 2 and one line "wallpush: error: ..."
/// that contains `names` (e.g. the file's name), with `out` not created (nor a temporary folder
/// next to it); otherwise what is wrong, for the test's message.
inline std::string refusal_problem(const CliResult& r, const std::string& names, const std::filesystem::path& out) {
  std::string p;
  if (r.code != 2) p += "exit code " + std::to_string(r.code) + " (2 expected); ";
  if (lines(r.err) != 1 || r.err.empty() || r.err.back() != '\n') p += "not one line; ";
  if (r.err.rfind("wallpush: error: ", 0) != 0) p += "no 'wallpush: error: ' prefix; ";
  if (r.err.find(names) == std::string::npos) p += "'" + names + "' not named; ";
  if (std::filesystem::exists(out)) p += "output created; ";
  if (!entries_starting(out.parent_path(), out.filename().string() + ".").empty()) p += "temporary output left; ";
  return p.empty() ? "" : p + "stderr: " + r.err;
}

/// One damaged version of an input file.
struct DamagedFile {
  std::string kind;   ///< truncated | random | one-byte | newline | header-only
  std::string bytes;
};

/// The damaged versions every reader must refuse with exit code 2 and one line naming the file:
/// the valid text cut in the middle of a line (about 3/5 in), 4096 random bytes (fixed seed),
/// the valid text's first byte, a lone line break, and `header_only` (the header rows of a CSV,
/// the comments and document marker of a YAML file).
inline std::vector<DamagedFile> damaged_versions(const std::string& valid, const std::string& header_only,
                                                 std::uint64_t seed = 7) {
  std::size_t cut = valid.size() * 3 / 5;
  while (cut > 1 && cut < valid.size() && (valid[cut - 1] == '\n' || valid[cut - 1] == ' ')) ++cut;
  std::mt19937_64 rng(seed);
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xff);
  return {{"truncated", valid.substr(0, cut)},
          {"random", noise},
          {"one-byte", valid.substr(0, 1)},
          {"newline", "\n"},
          {"header-only", header_only}};
}

/// Path of a shipped scenario.
inline std::string scenario(const std::string& name) { return std::string(WALLPUSH_SCENARIOS) + "/" + name + ".yaml"; }

}  // namespace wallpush::test
