// tests/sliding/test_slip_tally.cpp: the slip metrics (slip_tally.hpp) on hand-made step
// sequences whose counts, times and distances are worked out by hand.
#include <gtest/gtest.h>

#include "wallpush/sliding/slip_tally.hpp"

namespace {

using wallpush::sliding::SlipDistanceRule;
using wallpush::sliding::SlipTally;

struct Step {
  bool stuck;
  double y, z;
};

SlipTally run(std::initializer_list<Step> steps, SlipDistanceRule rule, int* started = nullptr) {
  SlipTally t;
  for (const Step& s : steps)
    if (t.observe(s.stuck, s.y, s.z, 0.01, rule) && started) ++*started;
  return t;
}

// Two events: the first slides from 0.10 to 0.13 m and sticks there, the second from 0.20 to
// 0.24 m (the jump 0.13 -> 0.20 while stuck is not slip under while_slipping).
TEST(SlipTally, WhileSlippingCountsEventsTimeAndTheLongestSlide) {
  int started = 0;
  const SlipTally t = run({{true, 0.10, 0}, {false, 0.10, 0}, {false, 0.12, 0}, {true, 0.13, 0}, {true, 0.20, 0},
                           {false, 0.20, 0}, {false, 0.23, 0}, {true, 0.24, 0}},
                          SlipDistanceRule::while_slipping, &started);
  EXPECT_EQ(started, 2);
  EXPECT_EQ(t.values()[0], 2.0);
  EXPECT_NEAR(t.values()[1], 0.04, 1e-15);  // 0.24 - 0.20, taken at the step that sticks again
  EXPECT_NEAR(t.values()[2], 0.04, 1e-15);  // four steps of 0.01 s not stuck
}

// since_first_slip: a stuck (or lifted) tip's travel after the event counts, in the plane.
TEST(SlipTally, SinceFirstSlipMeasuresEveryStepAfterTheEventInThePlane) {
  const SlipTally t = run({{true, 0, 0}, {false, 0, 0}, {false, 0.03, 0.0}, {true, 0.03, 0.04}, {true, 0.0, 0.0}},
                          SlipDistanceRule::since_first_slip);
  EXPECT_EQ(t.values()[0], 1.0);
  EXPECT_DOUBLE_EQ(t.values()[1], 0.05);  // hypot(0.03, 0.04) while stuck
  EXPECT_NEAR(t.values()[2], 0.02, 1e-15);
  // The same steps under while_slipping: only the slide itself (0.03 m).
  const SlipTally w = run({{true, 0, 0}, {false, 0, 0}, {false, 0.03, 0.0}, {true, 0.03, 0.04}, {true, 0.0, 0.0}},
                          SlipDistanceRule::while_slipping);
  EXPECT_DOUBLE_EQ(w.values()[1], 0.05);  // the step that sticks again is measured (at 0.03, 0.04)
}

TEST(SlipTally, NeverSlippingLeavesEverythingZero) {
  const SlipTally t = run({{true, 0.1, 0}, {true, 0.5, 0.2}}, SlipDistanceRule::since_first_slip);
  EXPECT_EQ(t.values()[0], 0.0);
  EXPECT_EQ(t.values()[1], 0.0);
  EXPECT_EQ(t.values()[2], 0.0);
}

}  // namespace
