// wallpush/limits.hpp: the documented limits on what the program reads and holds, so that a
// valid but huge input is refused up front with a message naming the limit instead of ending
// in an out-of-memory kill: the size of YAML inputs and of one CSV record, and the memory
// budget that the fit (lab logs) and the sweep engine (per-run records) check their estimates
// against (docs/reference/cli.md, "Faults and limits").
#pragma once

#include <cstdint>
#include <string>

namespace wallpush {

/// Largest YAML input (scenario, vehicle, sweep, fit mapping, sensor model, parameters), bytes:
/// 16 MB. yaml-cpp holds the whole document as a node tree, many times the file's size.
inline constexpr std::uint64_t kMaxYamlBytes = 16000000;

/// Largest CSV record (one row of a lab log, quoted line breaks included), bytes: 16 MB.
inline constexpr std::uint64_t kMaxCsvRecordBytes = 16000000;

/// Memory this process may use: the physical memory, or the control group's memory.max when
/// that is smaller (containers, Slurm jobs), bytes.
std::uint64_t usable_memory_bytes();

/// The default memory budget of the fit and the sweep engine: half of usable_memory_bytes().
/// `--max-memory SIZE` replaces it.
std::uint64_t default_memory_budget();

/// A byte count in decimal units with three significant figures: "980 B", "1.50 MB", "10.7 GB"
/// (a double, so that estimates beyond 2^64 print too).
std::string bytes_text(double bytes);

/// A count as a whole number ("31375400"; "1e+24" beyond 1e15), for messages.
std::string count_text(double count);

/// How a memory budget was chosen, for messages: "--max-memory" or "half of the memory, X".
std::string budget_text(std::uint64_t budget, bool from_option);

}  // namespace wallpush
