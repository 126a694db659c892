// tests/core/fault_injection.hpp: faults injected into runs (a controller that turns to NaN or
// throws, a sink that checks every row is finite) and the check of the failure they cause,
// shared by the core and sim2d suites.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallpush/controller.hpp"
#include "wallpush/simulation.hpp"

namespace wallpush::test {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A user controller that misbehaves from t_bad on: NaN output (torque_yaw) or an exception.
struct BadController : Controller {
  std::unique_ptr<Controller> inner;
  double t_bad;
  bool throws;
  BadController(std::unique_ptr<Controller> c, double tb, bool th) : inner(std::move(c)), t_bad(tb), throws(th) {}
  std::string name() const override { return "user-bad"; }
  double period() const override { return inner->period(); }
  Command update(double t, const Measurement& y, const Setpoints& sp) override {
    Command u = inner->update(t, y, sp);
    if (t >= t_bad - 1e-12) {
      if (throws) throw std::runtime_error("boom");
      u.torque_yaw = kNaN;
    }
    return u;
  }
};

/// Counts the rows of a run, the time of the last, and whether every value was finite.
struct AllFinite : SampleSink {
  size_t rows = 0;
  bool finite = true;
  double last_t = -1;
  void columns(const std::vector<std::string>&) override {}
  void row(std::span<const double> v) override {
    ++rows;
    last_t = v[0];
    for (double x : v) finite &= std::isfinite(x);
  }
};

/// Checks that a run was ended by a failure of `quantity` from `source` at time t (s), not
/// stable, with `rows` rows before it (all finite) when a sink recorded them.
inline void expect_failure(const RunSummary& r, const AllFinite* rec, const std::string& quantity,
                           const std::string& source, double t, std::size_t rows) {
  EXPECT_FALSE(r.stable);
  ASSERT_TRUE(r.failure.has_value()) << quantity;
  EXPECT_EQ(r.failure->quantity, quantity);
  EXPECT_EQ(r.failure->source, source);
  EXPECT_NEAR(r.failure->time, t, 1e-9);
  if (!rec) return;
  EXPECT_TRUE(rec->finite) << quantity;
  EXPECT_EQ(rec->rows, rows) << quantity;  // the row of the failing step is not written
  if (rows > 0) { EXPECT_LT(rec->last_t, t); }
}

}  // namespace wallpush::test
