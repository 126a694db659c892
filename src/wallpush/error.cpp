// wallpush/error.cpp: formatting of input errors.
#include "wallpush/error.hpp"

#include <sstream>

namespace wallpush {

std::string format_input_error(const std::string& file, int line, const std::string& key,
                               const std::string& problem) {
  std::ostringstream s;
  if (!file.empty()) {
    s << file;
    if (line > 0) s << ':' << line;
    s << ": ";
  } else if (line > 0) {
    s << "line " << line << ": ";
  }
  if (!key.empty()) s << "key '" << key << "': ";
  s << problem;
  return s.str();
}

InputError::InputError(std::string file, int line, std::string key, std::string problem)
    : std::runtime_error(format_input_error(file, line, key, problem)),
      file_(std::move(file)),
      key_(std::move(key)),
      problem_(std::move(problem)),
      line_(line) {}

}  // namespace wallpush
