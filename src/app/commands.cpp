// app/commands.cpp: the list of subcommands and the option checks they share.
#include "commands.hpp"

#include "wallpush/error.hpp"

namespace wallpush::app {

namespace fs = std::filesystem;

namespace {
/// `p` absolute and lexically normal, without a trailing separator; with `resolve`, the
/// symbolic links of its folder resolved (not of its last name: a rename acts on the name).
fs::path normal_path(const fs::path& p, bool resolve) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec).lexically_normal();
  if (ec) a = p.lexically_normal();
  if (!a.has_filename() && a.has_relative_path()) a = a.parent_path();  // "D/" is "D"
  if (!resolve) return a;
  const fs::path folder = fs::weakly_canonical(a.parent_path(), ec);
  return ec ? a : folder / a.filename();
}

/// "is" when `path` is `folder`, "lies inside" when it lies below it, else "" (both
/// normal_path()s).
std::string within(const fs::path& path, const fs::path& folder) {
  const fs::path rel = path.lexically_relative(folder);
  if (rel.empty() || *rel.begin() == "..") return "";
  return rel == "." ? "is" : "lies inside";
}
}  // namespace

void refuse_inside_output(const fs::path& path, const std::string& key, const fs::path& out, const std::string& what) {
  // Both as written (a symbolic link on the way to `path` that the replacement renames away)
  // and resolved (`path` reaching the output folder by another link).
  std::string how = within(normal_path(path, false), normal_path(out, false));
  if (how.empty()) how = within(normal_path(path, true), normal_path(out, true));
  if (how.empty()) return;
  throw InputError("", 0, key,
                   "'" + path.string() + "' " + how + " the output folder '" + out.string() + "' (-o), which " + what +
                       " replaces when it completes: give a path outside that folder");
}

void register_commands(CLI::App& app, Commands& cmds) {
  register_run(app, cmds);
  register_design(app, cmds);
  register_fit(app, cmds);
  register_sweep(app, cmds);
  register_log(app, cmds);
}

}  // namespace wallpush::app
