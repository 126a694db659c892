// tests/fit/fit_test_util.hpp: temporary folders and small file writers for the fit suite.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "wallpush/error.hpp"

namespace wallpush::fit::test {

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("wallpush-fit-" + std::string(info ? info->name() : "x") + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` to `name` and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

/// Runs f, expecting an InputError; returns it for checks of file, line and key.
template <class F>
InputError expect_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "none");
}

}  // namespace wallpush::fit::test

#include "wallpush/fit/lab_log_writer.hpp"
#include "wallpush/fit/log.hpp"
#include "wallpush/fit/streams.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::fit::test {

/// The shipped identification scenario on the rigid plant.
inline std::string identification_scenario() { return std::string(WALLPUSH_SCENARIOS) + "/identification-rigid.yaml"; }

/// Runs a scenario on the rigid plant with a lab-log sink and reads the log back (a .csv name:
/// canonical; .yaml: the three mapped streams).
inline Log simulate_lab_log(const TempDir& d, const std::string& scenario, const std::vector<std::string>& sets,
                            const SensorModel& model, const std::string& name = "log.csv", Scenario* out = nullptr) {
  Scenario s = load_scenario(scenario, sets);
  resolve_gains(s);
  LabLogSink lab(d.file(name), model, s.seed, nullptr);
  run_rigid(s, &lab);
  lab.commit();
  if (out) *out = s;
  return name.ends_with(".csv") ? read_canonical_log(d.file(name)) : read_mapped_log(load_mapping(d.file(name)));
}

}  // namespace wallpush::fit::test
