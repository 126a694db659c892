// tests/core/cli_util.hpp: helpers to run the built `wallpush` program from tests and read
// what it wrote (exit code, stderr, files).
#pragma once

#include <sys/wait.h>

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

/// Path of a shipped scenario.
inline std::string scenario(const std::string& name) { return std::string(WALLPUSH_SCENARIOS) + "/" + name + ".yaml"; }

}  // namespace wallpush::test
