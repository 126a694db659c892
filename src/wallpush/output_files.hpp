// wallpush/output_files.hpp: publishing outputs atomically: folders and files written under
// a temporary name and renamed when complete, so a result is never seen half-written; and the
// check that no other path of a command lies inside the folder it replaces.
#pragma once

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace wallpush {

/// A directory written under a temporary sibling name and renamed onto `target` by commit().
/// Destroyed without commit(), it removes the temporary directory. An existing target is
/// replaced only at commit time, and only when it is an earlier result: an empty directory or
/// one holding `marker` (e.g. summary.json). Anything else (a regular file, a folder of other
/// files) is refused up front, so `-o` never deletes what wallpush did not write.
class OutputDirectory {
 public:
  /// Creates `<target>.tmp-<pid>-<n>`; throws InputError (key "-o") when that fails or when
  /// the target exists and is not a directory with `marker` in it (an empty marker: any
  /// directory).
  explicit OutputDirectory(const std::filesystem::path& target, const std::string& marker = "");
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Where to write files now.
  const std::filesystem::path& path() const { return tmp_; }
  /// Where the files appear after commit().
  const std::filesystem::path& target() const { return target_; }
  /// Renames the temporary directory onto the target; throws std::runtime_error on failure.
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  bool committed_ = false;
};

/// One output file written under a temporary sibling name and renamed onto its target by
/// commit(); destroyed without commit() (an exception, an interrupt), the temporary file is
/// removed. A target that exists and is not a regular file (a device such as /dev/stdout or
/// /dev/full, a pipe) is written directly, so a rename never replaces it.
class OutputFile {
 public:
  /// Opens the temporary file; throws std::runtime_error naming the file and the reason.
  explicit OutputFile(const std::filesystem::path& target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends text; throws std::runtime_error when the write fails (e.g. disk full).
  void write(const std::string& text);
  /// Flushes and closes (the file stays under its temporary name): every write error shows
  /// here, before anything is published. Throws std::runtime_error on failure.
  void close();
  /// close() if still open, then renames onto the target; throws std::runtime_error on failure.
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  std::FILE* f_ = nullptr;
  bool direct_ = false, closed_ = false;  ///< closed_: closed and not yet renamed
  /// Throws write_failure(tmp_) after closing and removing the temporary file.
  void fail();
};

/// Refuses, before anything is written, a path given by option `key` (an output file such as
/// --lab-log or --write-vehicle, or an input folder such as merge's parts) that is or lies inside
/// the output folder `out` (-o): the command writes `out` under a temporary name
/// (OutputDirectory) and replaces it when done, so whatever is in the old folder goes. Compared
/// as written (a symbolic link on the way that the replacement renames away) and with the links
/// of the folders resolved (the path reaching `out` by another link). Throws InputError (no file,
/// line 0, `key`) naming the path and why; `what` says which command replaces the folder ("the
/// run"). Called by fit::run_fit, study::merge_parts and the program's run command, so the
/// program and the Python package refuse alike.
void refuse_inside_output(const std::filesystem::path& path, const std::string& key, const std::filesystem::path& out,
                          const std::string& what);

/// Writes `text` to `file` through an OutputFile (temporary name, then rename).
void write_file_atomic(const std::filesystem::path& file, const std::string& text);

/// "writing 'FILE' failed: REASON" with the reason of errno (e.g. "No space left on device").
std::string write_failure(const std::filesystem::path& file);

/// Writes JSON with two-space indentation and a final newline; throws on failure.
void write_json(const std::filesystem::path& file, const nlohmann::json& j);

}  // namespace wallpush
