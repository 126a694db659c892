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

/// Formats "file:line: key 'k': problem" (parts omitted when empty).
std::string format_input_error(const std::string& file, int line, const std::string& key,
                               const std::string& problem);

}  // namespace wallpush
