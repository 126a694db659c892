// wallpush/error.cpp: formatting of input errors.
#include "wallpush/error.hpp"

#include <sstream>

namespace wallpush {

namespace {
/// Longest problem text kept in a message (a cell of random bytes can be megabytes long).
constexpr std::size_t kMaxProblemChars = 400;

/// Control characters (line breaks, tabs, escapes, NUL) as \xNN, so a message stays one line
/// whatever bytes the input held; at most `max` characters, then "...".
std::string one_line(const std::string& text, std::size_t max = std::string::npos) {
  std::string o;
  for (const char ch : text) {
    if (o.size() >= max) {
      o += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      o += "\\x";
      o += hex[c >> 4];
      o += hex[c & 15];
    } else {
      o += ch;
    }
  }
  return o;
}
}  // namespace

std::string format_input_error(const std::string& file, int line, const std::string& key,
                               const std::string& problem) {
  std::ostringstream s;
  if (!file.empty()) {
    s << one_line(file);
    if (line > 0) s << ':' << line;
    s << ": ";
  } else if (line > 0) {
    s << "line " << line << ": ";
  }
  if (!key.empty()) s << "key '" << one_line(key, 120) << "': ";
  s << one_line(problem, kMaxProblemChars);
  return s.str();
}

InputError::InputError(std::string file, int line, std::string key, std::string problem)
    : std::runtime_error(format_input_error(file, line, key, problem)),
      file_(std::move(file)),
      key_(std::move(key)),
      problem_(std::move(problem)),
      line_(line) {}

std::string format_number(double v, int significant) {
  std::ostringstream o;
  o.precision(significant);
  o << v;
  return o.str();
}

}  // namespace wallpush
