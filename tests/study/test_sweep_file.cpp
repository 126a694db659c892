// tests/study/test_sweep_file.cpp: the sweep-file loader on inputs the fuzzers found
// (tests/fuzz/regressions/sweep): an InputError naming the key, never an exception of another
// type (the program reports those as I/O failures, exit 1, without file or key).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "wallpush/study/sweep.hpp"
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

TEST(SweepFile, ShardTextIsIOfN) {
  // `--shard I/N` and Python's shard="I/N" read by the same function: I of N, 0 <= I < N.
  EXPECT_EQ(study::parse_shard("0/1"), (std::pair<int, int>{0, 1}));
  EXPECT_EQ(study::parse_shard("3/4"), (std::pair<int, int>{3, 4}));
  for (const auto& [text, problem] : std::vector<std::pair<std::string, std::string>>{
           {"3", "must be I/N"},
           {"1/2x", "must be I/N"},
           {"a/2", "must be I/N"},
           {"1/0", "the number of shards N must be >= 1"},
           {"2/2", "shard index 2 is out of range 0..1"},
           {"-1/2", "shard index -1 is out of range 0..1"}}) {
    try {
      study::parse_shard(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "--shard") << text;
      EXPECT_NE(e.problem().find(problem), std::string::npos) << text << ": " << e.problem();
    }
  }
}

}  // namespace
