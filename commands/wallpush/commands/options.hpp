// wallpush/commands/options.hpp: a command's options written once: each option's long name,
// the request field it fills, its help with units, its default (read from the request's own
// default) and its checks (range, choices, count). The program binds a schema to CLI11
// (app/options_cli.hpp), the Python package converts keyword arguments through it
// (python/src/options_py.hpp), and the command's library call checks the filled request with
// check_options, so both front ends accept, refuse and describe an option alike.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "wallpush/error.hpp"

namespace wallpush::commands {

/// One option of a command whose request type is R.
template <class R>
struct Option {
  /// The request field the option fills.
  using Field = std::variant<std::string R::*, std::vector<std::string> R::*, double R::*, std::vector<double> R::*,
                             int R::*, std::int64_t R::*, std::uint64_t R::*, bool R::*>;
  std::string name;  ///< long name: the program's `--name`, Python's keyword with `_` for `-`
  Field field;       ///< where the value goes
  std::string help;  ///< what it is, with its unit (the default is appended by help_text)
  std::string short_name{};     ///< one-letter program alias ("o" for -o), or empty
  bool positional = false;      ///< the program takes it without a name (a file argument)
  bool required = false;        ///< the program refuses to run without it
  std::size_t min_count = 0;    ///< list fields: fewest values one use takes (0: any number, repeatable)
  std::size_t max_count = 0;    ///< list fields: most values one use takes (0: as min_count)
  bool bytes = false;           ///< an unsigned size in bytes: the program takes 500M, 2G, ...
  bool negated = false;         ///< a bool that defaults to true: the program's `--no-name` clears it
  double min = -std::numeric_limits<double>::infinity();  ///< numbers: the smallest value allowed
  bool min_exclusive = false;   ///< numbers: `min` itself is refused (> min)
  std::vector<std::string> choices{};  ///< texts: the values allowed (empty: any)
  std::string default_text{};   ///< the default in words when R{}'s value does not say it (e.g. "all cores")
  /// Texts: the program's value when the option is not given, where the library's differs (a
  /// fit writes no folder without `out`; the program writes out/fit).
  std::string program_default{};
};

/// A command's options, in the order the program's help lists them.
template <class R>
using Schema = std::vector<Option<R>>;

/// The options several commands share, written once: `--no-plots` (what is not drawn: "PNG
/// plots", "the PNG maps") and `--max-memory` (what is refused beyond the budget, with its
/// per-item estimate), the budget's default half of the machine's memory (limits.hpp).
template <class R>
Option<R> plots_option(bool R::*field, const std::string& drawn) {
  return {.name = "plots", .field = field, .help = "Do not draw " + drawn, .negated = true};
}
template <class R>
Option<R> max_memory_option(std::uint64_t R::*field, const std::string& refused) {
  return {.name = "max-memory", .field = field, .help = "Memory budget, SIZE in bytes or e.g. 8G: " + refused,
          .bytes = true, .default_text = "half of the machine's memory"};
}

/// The option's name as the program spells it: "--name" ("--no-name" for a negated flag).
template <class R>
std::string cli_name(const Option<R>& o) {
  return o.negated ? "--no-" + o.name : "--" + o.name;
}

/// The option's keyword in Python: the name with `_` for `-`.
template <class R>
std::string python_name(const Option<R>& o) {
  std::string s = o.name;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

/// A number in its shortest round-trip form (0.05, 1e-06).
inline std::string shortest_text(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

/// The option's default in words, from a default-constructed request (or default_text); empty
/// when there is nothing to say (an empty text, an empty list, a flag).
template <class R>
std::string default_of(const Option<R>& o) {
  if (!o.default_text.empty()) return o.default_text;
  if (!o.program_default.empty()) return o.program_default;
  const R r{};
  return std::visit(
      [&](auto field) -> std::string {
        const auto& v = r.*field;
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::string>) {
          return v;
        } else if constexpr (std::is_same_v<V, std::vector<std::string>>) {
          std::string s;
          for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
          return s;
        } else if constexpr (std::is_same_v<V, std::vector<double>>) {
          std::string s;
          for (double x : v) s += (s.empty() ? "" : " ") + shortest_text(x);
          return s;
        } else if constexpr (std::is_same_v<V, bool>) {
          return "";
        } else if constexpr (std::is_same_v<V, double>) {
          return shortest_text(v);
        } else {
          return std::to_string(v);
        }
      },
      o.field);
}

/// The help line: the option's help, "; default X" when it has a default to tell.
template <class R>
std::string help_text(const Option<R>& o) {
  const std::string d = default_of(o);
  return d.empty() ? o.help : o.help + "; default " + d;
}

/// The names a schema accepts in Python, comma-separated (for an unknown keyword's message).
template <class R>
std::string python_names(const Schema<R>& schema) {
  std::string s;
  for (const auto& o : schema) s += (s.empty() ? "" : ", ") + python_name(o);
  return s;
}

namespace detail {
/// Refuses `v` below the option's minimum (key: the option's program name).
template <class R>
void check_min(const Option<R>& o, double v) {
  if (std::isnan(v) || v < o.min || (o.min_exclusive && v == o.min))
    throw InputError("", 0, cli_name(o), std::string("must be ") + (o.min_exclusive ? "> " : ">= ") + format_number(o.min) +
                                             ", not " + format_number(v));
}
}  // namespace detail

/// Checks the filled request against every option's range, choices and count (a value equal
/// to the request's default is always accepted: it stands for the option not given); throws
/// InputError naming the option as the program spells it (`--smoothing`), so the program and
/// Python refuse a value with the same line.
template <class R>
void check_options(const R& r, const Schema<R>& schema) {
  const R defaults{};
  for (const auto& o : schema) {
    std::visit(
        [&](auto field) {
          const auto& v = r.*field;
          using V = std::decay_t<decltype(v)>;
          if (v == defaults.*field) return;  // the default stands for "not given" (a seed of -1: the scenario's)
          if constexpr (std::is_same_v<V, std::string>) {
            if (o.choices.empty() || (v.empty() && !o.required)) return;
            for (const auto& c : o.choices)
              if (c == v) return;
            std::string list;
            for (const auto& c : o.choices) list += (list.empty() ? "" : ", ") + c;
            throw InputError("", 0, cli_name(o), "must be one of " + list + ", not '" + v + "'");
          } else if constexpr (std::is_same_v<V, std::vector<std::string>> || std::is_same_v<V, std::vector<double>>) {
            const std::size_t hi = o.max_count ? o.max_count : o.min_count;
            if (o.min_count && !v.empty() && (v.size() < o.min_count || v.size() > hi))
              throw InputError("", 0, cli_name(o),
                               "takes " + std::to_string(o.min_count) + (hi != o.min_count ? " to " + std::to_string(hi) : "") +
                                   " value(s), not " + std::to_string(v.size()));
            if constexpr (std::is_same_v<V, std::vector<double>>)
              for (double x : v) detail::check_min(o, x);
          } else if constexpr (!std::is_same_v<V, bool>) {
            detail::check_min(o, static_cast<double>(v));
          }
        },
        o.field);
  }
}

}  // namespace wallpush::commands
