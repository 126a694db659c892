// tests/fit/real_files.hpp: the real instrument exports in ../shared/realfiles (beside the
// project, never copied into it; SOURCES.md lists their origin and quirks) for the tests that
// read them, which skip with a message when the folder is absent.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace wallpush::fit::test {

/// A file of ../shared/realfiles (folder/name).
inline std::string real(const std::string& name) { return std::string(WALLPUSH_REALFILES) + "/" + name; }

}  // namespace wallpush::fit::test

/// Skips the test, saying why, when the real files are not beside the project.
#define SKIP_WITHOUT_REALFILES()                                                                            \
  if (!std::filesystem::is_directory(WALLPUSH_REALFILES))                                                   \
  GTEST_SKIP() << "the real instrument files are not here (" << WALLPUSH_REALFILES                           \
               << " is absent): these tests need the shared folder beside the project"
