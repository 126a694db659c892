// tests/support/measured.hpp: a test's measured figures go to its JUnit XML record, not to
// stdout. `record_measured("key", "printf format", ...)` is GoogleTest's RecordProperty of the
// formatted text: `TEST_BINARY --gtest_filter=NAME --gtest_output=xml:FILE` writes it as
// <property name="key" value="..."/> of the test's <testcase> (docs/testing.md, "Measured values").
#pragma once

#include <gtest/gtest.h>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace wallpush::test {

/// Records the printf-formatted text as the current test's property `key` (a later record of
/// the same key replaces it: give each figure of a loop its own key).
[[gnu::format(printf, 2, 3)]] inline void record_measured(const std::string& key, const char* format, ...) {
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  ::testing::Test::RecordProperty(key, text);
}

}  // namespace wallpush::test
