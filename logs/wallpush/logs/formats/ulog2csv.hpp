// wallpush/logs/formats/ulog2csv.hpp: a CSV with one header row: PX4 ulog2csv's per-topic files
// (`format: ulog2csv`, time `timestamp` in us) and the plain `format: csv`.
#pragma once

#include <string>

#include "wallpush/logs/formats/raw_table.hpp"

namespace wallpush::logs::detail {

/// A header row of column names, then data rows (short rows padded with NaN). An unnamed
/// column is called "column N" (1-based), noted; a header ending in a separator loses its
/// blank last name (add_row then drops the rows' blank last cell).
RawTable read_plain(const std::string& file);

}  // namespace wallpush::logs::detail
