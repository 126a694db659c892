// wallpush/logs/csv_reader.hpp: CSV records from a file through libcsv (RFC 4180 quoting,
// CR/LF line ends), with the 1-based line each record starts on, for error messages.
// Blank lines are skipped (their line numbers still count). Cells are numbers by
// parse_cell(): empty cells are NaN (occluded markers, missing samples).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace wallpush::logs {

/// Calls `on_record(cells, line)` for each record of `path`; a false return stops reading.
/// Throws InputError when the file cannot be opened or is not valid CSV, when a record is longer
/// than kMaxCsvRecordBytes (limits.hpp), or when the last line has content but no line break
/// (a truncated file: its last row is refused rather than read with a cut-off number).
/// Throws Interrupted (wallpush/interrupt.hpp) at the next 64 KiB once an interrupt is requested,
/// so Ctrl-C does not wait for a long log to be read.
void read_csv_records(const std::string& path,
                      const std::function<bool(std::span<const std::string_view> cells, int line)>& on_record);

/// The number in a cell: NaN for an empty cell (or "nan"); nullopt-like failure is reported by
/// returning false. Accepts surrounding blanks and a leading '+'.
bool parse_cell(std::string_view cell, double* value);

/// A cell with blanks and surrounding quotes removed.
std::string_view trim_cell(std::string_view cell);

}  // namespace wallpush::logs
