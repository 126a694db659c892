// wallpush/study.hpp: umbrella header of wallpush::study, sweeps and Monte Carlo: sweep files, the
// engine, bounds, records and merge.
#pragma once

#include "wallpush/study/bounds.hpp"
#include "wallpush/study/lockstep.hpp"
#include "wallpush/study/maps.hpp"
#include "wallpush/study/merge.hpp"
#include "wallpush/study/records.hpp"
#include "wallpush/study/sweep.hpp"
#include "wallpush/study/sweep_spec.hpp"
