// wallpush/error.hpp: the exception thrown at input boundaries (YAML, CSV, CLI).
//
// Library code never prints or exits. Code that reads user input throws InputError with the
// file, the line or row (1-based, 0 when not known) and the key or column it concerns; the
// program turns it into one line on stderr and exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace wallpush {

/// A problem with user input: names the file, the line/row and the key.
class InputError : public std::runtime_error {
 public:
  /// file: path as the user gave it ("" for command-line input); line: 1-based, 0 = unknown;
  /// key: dotted key or column name ("" if none); what: the problem, in plain words.
  InputError(std::string file, int line, std::string key, std::string problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, key_, problem_;
  int line_;
};

/// The problem with a text file whose last line has content but no line break: it was most
/// likely cut off while it was written or copied (and its last value may be shortened).
inline constexpr const char* kTruncatedFileProblem =
    "the last line has no line break: the file looks truncated (cut off while it was written or copied); "
    "if it is complete, end it with a line break";

/// Formats "file:line: key 'k': problem" (parts omitted when empty) on one line: control characters
/// are written as \xNN and a very long problem is cut after 400 characters.
std::string format_input_error(const std::string& file, int line, const std::string& key,
                               const std::string& problem);

/// A number for messages and notes, with `significant` digits (6 by default).
std::string format_number(double v, int significant = 6);

}  // namespace wallpush
