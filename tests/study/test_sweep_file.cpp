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

}  // namespace
