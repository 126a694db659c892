// tests/fuzz/fuzz_input.hpp: what the fuzz targets share: the per-process scratch folder the
// input is written to (the loaders take file paths), the expected-outcome rule (InputError is a
// clean rejection; any other exception, a crash or a sanitizer report is a finding) and checks
// of what a loader promises about the data it accepted (a broken promise aborts, so libFuzzer
// and the corpus replay report it like a crash).
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "wallpush/error.hpp"

namespace wallpush::fuzz {

/// The scratch folder of this process (created on first use, removed at exit). Every target
/// writes its input and fixed companion files (vehicle, scenario, streams) here. In /dev/shm
/// when there is one: rewriting a file on ext4 starts a write-back at each close (auto_da_alloc),
/// which makes the targets wait for the disk (13 instead of hundreds of executions per second).
inline const std::filesystem::path& scratch() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      std::error_code ec;
      const std::filesystem::path base =
          std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : std::filesystem::temp_directory_path();
      path = base / ("wallpush-fuzz-" + std::to_string(::getpid()));
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// Writes `size` bytes to scratch()/name (replacing it) and returns the path.
inline std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratch() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  if (!f) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p.string();
}

/// Writes a text companion file to scratch()/name and returns the path.
inline std::string write_file(const std::string& name, const std::string& text) {
  return write_file(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

/// The text of a shipped file (path under the repository's scenarios/ folder), or abort.
inline std::string shipped(const std::string& relative) {
  const std::string p = std::string(WALLPUSH_SCENARIOS) + "/" + relative;
  std::ifstream f(p, std::ios::binary);
  if (!f) {
    std::fprintf(stderr, "fuzz harness: cannot read %s\n", p.c_str());
    std::abort();
  }
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Reports a broken promise of a loader and aborts (a finding).
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz: accepted input breaks a promise: %s\n", what);
  std::abort();
}

/// Runs `load` on the input; an InputError (bad input, rejected with file, line and key) is the
/// expected outcome and returns false. Its message must name the problem. With the environment
/// variable WALLPUSH_FUZZ_VERBOSE set, says what was accepted or why it was rejected.
template <class F>
bool accepts(F&& load) {
  static const bool verbose = std::getenv("WALLPUSH_FUZZ_VERBOSE") != nullptr;
  try {
    load();
    if (verbose) std::fprintf(stderr, "accepted\n");
    return true;
  } catch (const InputError& e) {
    if (e.problem().empty()) broken("an InputError without a problem text");
    if (verbose) std::fprintf(stderr, "rejected: %s\n", e.what());
    return false;
  }
}

/// True when every entry is finite.
inline bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// True when the times are finite and strictly increasing.
inline bool strictly_increasing(const std::vector<double>& t) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) return false;
  return true;
}

}  // namespace wallpush::fuzz
