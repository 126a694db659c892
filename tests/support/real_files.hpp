// tests/support/real_files.hpp: the real instrument exports in the real files folder beside the
// checkout (WALLPUSH_REALFILES; never copied into the project; the folder's SOURCES.md lists
// their origin and quirks) for the tests that read them, which skip with a message when the
// folder is absent.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace wallpush::fit::test {

/// A file of the real files folder (WALLPUSH_REALFILES; folder/name).
inline std::string real(const std::string& name) { return std::string(WALLPUSH_REALFILES) + "/" + name; }

}  // namespace wallpush::fit::test

/// Skips the test, saying why, when the real files are not beside the project.
#define SKIP_WITHOUT_REALFILES()                                                                            \
  if (!std::filesystem::is_directory(WALLPUSH_REALFILES))                                                   \
  GTEST_SKIP() << "the real instrument files are not here (" << WALLPUSH_REALFILES                           \
               << " is absent): these tests need the shared folder beside the project"
