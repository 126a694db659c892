// wallpush/fit/formats/motive.hpp: the OptiTrack Motive CSV export (`format: motive`).
#pragma once

#include <string>

#include "wallpush/fit/formats/raw_table.hpp"

namespace wallpush::fit::detail {

/// OptiTrack Motive: line 1 key/value pairs, line 2 empty, then Type, Name, ID, quantity and
/// component rows; data rows "frame, time, values...". Keys are "Type/Name/Quantity/Component";
/// positions are converted to m from the export's length units; blank cells stay NaN (occlusions).
RawTable read_motive(const std::string& file);

}  // namespace wallpush::fit::detail
