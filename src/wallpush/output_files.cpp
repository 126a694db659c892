// wallpush/output_files.cpp: OutputDirectory, OutputFile, the atomic writers and
// refuse_inside_output (see output_files.hpp).
#include "wallpush/output_files.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"

namespace wallpush {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(const fs::path& target, const std::string& marker) : target_(target) {
  static std::atomic<int> counter{0};
  std::error_code ec;
  const auto st = fs::status(target_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw InputError("", 0, "-o", "'" + target_.string() + "' exists and is not a folder: refusing to replace it");
    if (!marker.empty() && !fs::is_empty(target_, ec) && !fs::exists(target_ / marker, ec))
      throw InputError("", 0, "-o", "the folder '" + target_.string() + "' exists and is not a wallpush result (it has no " +
                                        marker + "): refusing to replace it; give a new or an empty folder");
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw InputError("", 0, "-o", "cannot create the folder '" + parent.string() + "': " + ec.message());
  tmp_ = target_;
  tmp_ += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec)
    throw InputError("", 0, "-o", "cannot create the output folder '" + tmp_.string() + "': " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void OutputDirectory::commit() {
  if (interrupt_requested()) throw Interrupted();
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = target_;
    old += ".old-" + std::to_string(::getpid());
    fs::remove_all(old, ec);
    fs::rename(target_, old, ec);
    if (ec) throw std::runtime_error("cannot replace '" + target_.string() + "': " + ec.message());
  }
  fs::rename(tmp_, target_, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp_.string() + "' to '" + target_.string() + "': " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

std::string write_failure(const fs::path& file) {
  return "writing '" + file.string() + "' failed: " + std::strerror(errno);
}

OutputFile::OutputFile(const fs::path& target) : target_(target), tmp_(target) {
  static std::atomic<int> counter{0};
  std::error_code ec;
  const auto st = fs::status(target_, ec);
  direct_ = fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
  if (!direct_) tmp_ += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write '" + tmp_.string() + "': " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (f_) std::fclose(f_);
  std::error_code ec;
  if ((f_ || closed_) && !direct_) fs::remove(tmp_, ec);
}

void OutputFile::fail() {
  const std::string why = write_failure(tmp_);  // before fclose and remove change errno
  if (f_) std::fclose(f_);
  f_ = nullptr;
  closed_ = false;
  std::error_code ec;
  if (!direct_) fs::remove(tmp_, ec);
  throw std::runtime_error(why);
}

void OutputFile::write(const std::string& text) {
  if (!f_) throw std::logic_error("OutputFile::write after commit");
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) fail();
}

void OutputFile::close() {
  if (!f_) return;
  if (std::fflush(f_) != 0) fail();
  const int rc = std::fclose(f_);
  f_ = nullptr;
  closed_ = true;
  if (rc != 0) fail();
}

void OutputFile::commit() {
  close();
  if (direct_ || !closed_) return;
  closed_ = false;
  std::error_code ec;
  fs::rename(tmp_, target_, ec);
  if (ec) {
    const std::string why = ec.message();  // the rename's reason, before remove() resets ec
    fs::remove(tmp_, ec);
    throw std::runtime_error("cannot rename '" + tmp_.string() + "' to '" + target_.string() + "': " + why);
  }
}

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
  std::string how = within(normal_path(path, false), normal_path(out, false));
  if (how.empty()) how = within(normal_path(path, true), normal_path(out, true));
  if (how.empty()) return;
  throw InputError("", 0, key,
                   "'" + path.string() + "' " + how + " the output folder '" + out.string() + "' (-o), which " + what +
                       " replaces when it completes: give a path outside that folder");
}

void write_file_atomic(const fs::path& file, const std::string& text) {
  OutputFile f(file);
  f.write(text);
  f.commit();
}

void write_json(const fs::path& file, const nlohmann::json& j) { write_file_atomic(file, j.dump(2) + "\n"); }

}  // namespace wallpush
