// tests/spring3d/slip_rows.hpp: the row where a captured run (spring3d or sim2d: both write a
// `stick` column) first slips, shared by the spring3d suite's onset measurements.
#pragma once

#include <cstddef>

#include "sim2d/helpers.hpp"

namespace wallpush::spring3d::test {

/// The first row after the first whose `stick` is 0 (the onset), 0 when the tip never slips.
inline std::size_t first_slip_row(const sim2d::test::Capture& c) {
  const int stick = c.col("stick");
  for (std::size_t i = 1; i < c.rows.size(); ++i)
    if (c.rows[i][stick] == 0) return i;
  return 0;
}

}  // namespace wallpush::spring3d::test
