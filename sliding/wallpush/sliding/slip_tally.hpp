// wallpush/sliding/slip_tally.hpp: the slip metrics every plant whose tip slips writes to
// summary.json (slip_events, max_slip_distance, time_slipping), counted once per step:
//   a slip event starts at a step whose tip is not stuck after one that was (or the first);
//   time_slipping = h x the steps not stuck, s;
//   max_slip_distance = max |p_e - p_start|, m, p_e the tip's position in the wall plane
//     (y, z; z = 0 for a planar plant, where hypot(d, 0) = |d| exactly), p_start its position
//     when the last event started, taken per the plant's rule:
//     while_slipping (each slipping step and the step that sticks again) or since_first_slip
//     (every step after the first event, whatever the tip's mode).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "wallpush/plant_outputs.hpp"

namespace wallpush::sliding {

/// summary.json's slip metrics, in SlipTally::values()'s order.
inline constexpr std::array<OutputSpec, 3> kSlipOutputs{{{"slip_events", "1", OutputRole::slip_events},
                                                         {"max_slip_distance", "m", OutputRole::max_slip_distance},
                                                         {"time_slipping", "s", OutputRole::time_slipping}}};

/// When the slip distance is taken (see the header).
enum class SlipDistanceRule { while_slipping, since_first_slip };

/// The slip metrics of one run.
struct SlipTally {
  double events = 0, max_distance = 0, time_slipping = 0;  ///< 1, m, s
  bool slipping = false;
  double start_y = 0, start_z = 0;  ///< the tip where the last event started, m

  /// One step of h s that ends with the tip at (y, z) m, stuck or not; true when an event starts.
  bool observe(bool stuck, double y, double z, double h, SlipDistanceRule rule) {
    bool started = false;
    const bool was_slipping = slipping;
    if (!stuck) {
      if (!slipping) {
        slipping = started = true;
        events += 1;
        start_y = y;
        start_z = z;
      }
      time_slipping += h;
    } else {
      slipping = false;
    }
    const bool measure = rule == SlipDistanceRule::since_first_slip ? events > 0 : !stuck || was_slipping;
    if (measure) max_distance = std::max(max_distance, std::hypot(y - start_y, z - start_z));
    return started;
  }
  /// slip_events, max_slip_distance, time_slipping (kSlipOutputs' order).
  std::array<double, 3> values() const { return {events, max_distance, time_slipping}; }
};

}  // namespace wallpush::sliding
