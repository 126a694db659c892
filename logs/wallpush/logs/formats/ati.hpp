// wallpush/logs/formats/ati.hpp: the ATI force/torque sensor demo-software CSV (`format: ati`).
#pragma once

#include <string>

#include "wallpush/logs/formats/raw_table.hpp"

namespace wallpush::logs::detail {

/// ATI demo software: metadata rows "Key,Value" (or "Key: Value"), then the header row that
/// starts with "Status", then data (", " separators and a trailing separator accepted, status
/// in hex with or without "0x"). Forces and torques in integer counts are divided by the
/// metadata's counts per unit, cells with decimals are units as written (noted either way);
/// rows with a non-zero status (sensor faults) are left out and noted, as are gaps in "RDT
/// Sequence" or "RDTSequence" (lost packets); with a sample rate in the metadata the time is
/// the sequence / rate (time key "sequence"), not the host clock.
RawTable read_ati(const std::string& file);

}  // namespace wallpush::logs::detail
