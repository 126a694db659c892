// tests/study/test_sweep_file.cpp: the sweep-file loader on inputs the fuzzers found
// (tests/fuzz/regressions/sweep): an InputError naming the key, never an exception of another
// type (the program reports those as I/O failures, exit 1, without file or key).
#include <gtest/gtest.h>

#include <string>

#include "wallpush/study/sweep_spec.hpp"

namespace {

using namespace wallpush;

TEST(SweepFile, ScenarioPathTooLongForTheFileSystemDoesNotExist) {
  // fs::exists() threw filesystem_error (ENAMETOOLONG) for a scenario path of 300 characters.
  const std::string text = "scenario: " + std::string(300, 's') + "\naxes: [{key: setpoints.force, values: [1]}]\n";
  try {
    study::parse_sweep(YAML::Load(text), "sweep.yaml", "/tmp");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "sweep.yaml");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.key(), "scenario");
    EXPECT_NE(e.problem().find("does not exist"), std::string::npos) << e.problem();
  }
}

TEST(SweepFile, AxisRangeThatOverflowsIsAnInputError) {
  // from + f (to - from) with to - from = inf gave NaN and infinite axis values.
  try {
    study::parse_sweep(YAML::Load("scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, from: -1e308, to: 1e308, steps: 3}\n"),
                       "sweep.yaml", "/tmp");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "axes[0].to");
    EXPECT_NE(e.problem().find("overflows"), std::string::npos) << e.problem();
  }
}

TEST(SweepFile, TinyBoundaryToleranceIsTheLargestBisectionCount) {
  // log2(range / 1e-320) is infinite: it is clamped before the cast to int, because the cast
  // of an infinity is UB (INT_MIN on x86, then clamped to 0 bisections).
  const auto s = study::parse_sweep(
      YAML::Load("scenario: {duration: 1}\naxes: [{key: setpoints.force, from: 2, to: 10, steps: 3}]\n"
                 "boundary: {axis: setpoints.force, tolerance: 1e-320}\n"),
      "sweep.yaml", "/tmp");
  EXPECT_EQ(s.boundary.iterations, 60);
  const auto t = study::parse_sweep(
      YAML::Load("scenario: {duration: 1}\naxes: [{key: setpoints.force, from: 2, to: 10, steps: 3}]\n"
                 "boundary: {axis: setpoints.force, tolerance: 1}\n"),
      "sweep.yaml", "/tmp");
  EXPECT_EQ(t.boundary.iterations, 3);  // ceil(log2(8 / 1))
}

}  // namespace
