// tests/support/cli_util.hpp: helpers shared by the suites: scratch folders, files read and
// written, damaged versions of input files, the shipped scenarios' paths; and, in suites built
// with WALLPUSH_EXE (the CLI tests), running the built `wallpush` program (from an argument
// vector, no shell) and reading what it wrote (exit code, stdout, stderr, files): in the
// background (to signal it), in another folder, with a limit on the size of the files it writes
// (a full disk) or its stdout on a given file. A unit suite has no WALLPUSH_EXE: a test in it
// that runs the program does not compile.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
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

#ifdef WALLPUSH_EXE
/// A `wallpush` started in the background (stdout and stderr to files in its own folder).
struct Background {
  pid_t pid = -1;
  std::filesystem::path dir;
  /// Waits for the end; the exit code, or -signal when a signal ended it.
  CliResult wait() {
    int status = 0;
    const bool ended = pid > 0 && ::waitpid(pid, &status, 0) == pid;  // pid -1: fork failed
    CliResult r;
    r.code = !ended ? -1000 : WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
    r.out = read_file(dir / "out");
    r.err = read_file(dir / "err");
    std::filesystem::remove_all(dir);
    return r;
  }
};

/// How start_cli starts `wallpush`; every field is optional.
struct CliOptions {
  std::filesystem::path cwd{};        ///< its working folder ("": the test's own)
  std::uint64_t max_file_bytes = 0;   ///< > 0: the size limit of every file it writes (see start_cli)
  std::filesystem::path stdout_to{};  ///< its standard output to this file (e.g. /dev/full) instead of CliResult::out
};

/// Starts `wallpush ARGS...` in the background with fork and execv, no shell: each argument
/// arrives as it is. Standard input is /dev/null; standard output and error go to files in the
/// Background's folder. opts.max_file_bytes > 0 limits the size of every file it writes
/// (RLIMIT_FSIZE, with SIGXFSZ ignored: a write beyond it fails with EFBIG, as on a full disk);
/// root is not exempt from it, unlike from file permissions.
inline Background start_cli(const std::vector<std::string>& args, const CliOptions& opts = {}) {
  Background b;
  b.dir = scratch("bg");
  // Everything the child needs is made before fork: it calls only async-signal-safe functions.
  const std::string out = opts.stdout_to.empty() ? (b.dir / "out").string() : opts.stdout_to.string();
  const std::string err = (b.dir / "err").string(), cwd = opts.cwd.string();
  std::vector<char*> argv{const_cast<char*>(WALLPUSH_EXE)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const char failed[] = "wallpush test: starting the program failed\n";
  b.pid = ::fork();
  if (b.pid == 0) {
    const int in_fd = ::open("/dev/null", O_RDONLY);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0 || ::dup2(in_fd, STDIN_FILENO) < 0 || ::dup2(out_fd, STDOUT_FILENO) < 0 ||
        ::dup2(err_fd, STDERR_FILENO) < 0)
      ::_exit(127);
    for (const int fd : {in_fd, out_fd, err_fd})
      if (fd > STDERR_FILENO) ::close(fd);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) {
      (void)!::write(STDERR_FILENO, failed, sizeof failed - 1);
      ::_exit(127);
    }
    if (opts.max_file_bytes > 0) {
      const rlimit lim{opts.max_file_bytes, opts.max_file_bytes};
      ::setrlimit(RLIMIT_FSIZE, &lim);
      ::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
    }
    ::execv(WALLPUSH_EXE, argv.data());
    (void)!::write(STDERR_FILENO, failed, sizeof failed - 1);
    ::_exit(127);
  }
  return b;
}

/// Runs `wallpush ARGS...` (see start_cli) and waits: exit code (or -signal) and both streams.
inline CliResult run_cli(const std::vector<std::string>& args, const CliOptions& opts = {}) {
  return start_cli(args, opts).wait();
}
#endif  // WALLPUSH_EXE

/// The arguments `a` followed by `b` (e.g. a call's own arguments, then flags common to several).
inline std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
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

/// "" when `r` either succeeded (exit 0, `out` written) or is a refusal_problem()-clean refusal
/// naming `names`; else what is wrong. For inputs that may or may not still be valid (a YAML
/// file cut at some byte: a YAML file without a final line break is read).
inline std::string run_or_refusal_problem(const CliResult& r, const std::string& names,
                                          const std::filesystem::path& out) {
  if (r.code == 0) return std::filesystem::exists(out) ? "" : "exit code 0 but no output; stderr: " + r.err;
  return refusal_problem(r, names, out);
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

/// damaged_versions() without the cut one, for YAML readers: they read a file whose last line
/// has no line break, so a cut file may still be valid YAML and is checked
/// with run_or_refusal_problem() instead.
inline std::vector<DamagedFile> yaml_damaged_versions(const std::string& valid, const std::string& header_only) {
  auto v = damaged_versions(valid, header_only);
  v.erase(v.begin());  // "truncated"
  return v;
}

/// Path of a shipped scenario.
inline std::string scenario(const std::string& name) { return std::string(WALLPUSH_SCENARIOS) + "/" + name + ".yaml"; }

}  // namespace wallpush::test
