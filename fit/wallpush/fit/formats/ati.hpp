// wallpush/fit/formats/ati.hpp: the ATI force/torque sensor demo-software CSV (`format: ati`).
#pragma once

#include <string>

#include "wallpush/fit/formats/raw_table.hpp"

namespace wallpush::fit::detail {

/// ATI demo software: metadata rows "Key,Value" (or "Key: Value"), then the header row that
/// starts with "Status", then data. Forces and torques are converted from counts (the
/// metadata's counts per unit force/torque); rows with a non-zero status (sensor faults) are
/// left out and noted, as are gaps in "RDT Sequence" (lost packets); with a sample rate in the
/// metadata the time is the sequence / rate (time key "sequence").
RawTable read_ati(const std::string& file);

}  // namespace wallpush::fit::detail
