// app/options_cli.hpp: a command's option schema (wallpush/commands/options.hpp) bound to a
// CLI11 subcommand: each option under its name, alias and help (with the default it reads
// from the request), list options with their counts, sizes with K/M/G suffixes, negated flags as
// `--no-name`, texts preset to their program default. The values are checked by the command's library call, not here.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <type_traits>

#include "wallpush/commands/options.hpp"

namespace wallpush::app {

/// Adds every option of `schema` to `c`, filling `*r` when the command line is parsed.
template <class R>
void add_options(CLI::App* c, const std::shared_ptr<R>& r, const commands::Schema<R>& schema) {
  for (const auto& o : schema) {
    const std::string help = commands::help_text(o);
    std::visit(
        [&](auto field) {
          auto& v = (*r).*field;
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, bool>) {
            if (o.negated) c->add_flag_callback(commands::cli_name(o), [r, field] { (*r).*field = false; }, help);
            else c->add_flag(commands::cli_name(o), v, help);
          } else {
            const std::string names =
                o.positional ? o.name : (o.short_name.empty() ? "" : "-" + o.short_name + ",") + commands::cli_name(o);
            if constexpr (std::is_same_v<V, std::string>) {
              if (!o.program_default.empty()) v = o.program_default;
            }
            CLI::Option* opt = c->add_option(names, v, help);
            if (o.required) opt->required();
            if constexpr (std::is_same_v<V, std::vector<std::string>> || std::is_same_v<V, std::vector<double>>) {
              if (o.min_count > 0) opt->expected(static_cast<int>(o.min_count), static_cast<int>(o.max_count ? o.max_count : o.min_count));
            }
            if constexpr (std::is_same_v<V, std::uint64_t>) {
              if (o.bytes) opt->transform(CLI::AsSizeValue(true));
            }
          }
        },
        o.field);
  }
}

}  // namespace wallpush::app
