// wallpush/logs.hpp: umbrella header of wallpush::logs, the lab logs: the canonical log, the
// instrument readers, mappings, frames, resampling, clock offsets and log inspect.
#pragma once

#include "wallpush/logs/clock_offset.hpp"
#include "wallpush/logs/formats/ati.hpp"
#include "wallpush/logs/formats/motive.hpp"
#include "wallpush/logs/formats/ulog.hpp"
#include "wallpush/logs/formats/ulog2csv.hpp"
#include "wallpush/logs/frames.hpp"
#include "wallpush/logs/inspect.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/logs/mapping.hpp"
#include "wallpush/logs/resampling.hpp"
#include "wallpush/logs/streams.hpp"
