// tests/fit/test_spring_fit.cpp: identification on the spring plant's lab logs (sim2d, Box2D),
// whose truth is the vehicle file: the rigid-model inertia fit on a no-slip excitation log
// (recovery within 5 %, 95 % intervals over 20 seeds, friction identifiability without slip),
// and the friction fit on stick-slip from brake releases (within 0.03, intervals over 20 seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fit_test_util.hpp"
#include "wallpush/fit/friction_fit.hpp"
#include "wallpush/fit/inertia_fit.hpp"

namespace wallpush::fit {
namespace {

using test::at;
using test::kInertiaParams;
using test::TempDir;
using test::truth;



// The released brake of identification-friction.yaml.
constexpr double kMuStaticTruth = 0.3, kMuKineticTruth = 0.2;

TEST(SpringFit, InertiasWithin5PercentAndNoSlipFrictionBounds) {
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::spring_identification_scenario(), {}, SensorModel{}, "log.csv", &s);
  ASSERT_EQ(s.plant, "spring2d");
  FitParameters start = default_parameters(s.vehicle);
  for (int i : kInertiaParams) start[i].initial *= 1.3;  // 30 % off: the fit has to move
  const InertiaFitResult r = fit_inertias(log, s.vehicle, start);
  EXPECT_TRUE(r.converged) << r.solver_message;
  for (int i : kInertiaParams) {
    const double rel = at(r, i).value / truth(s, i) - 1;
    std::printf("spring recovery %-22s truth %.5f fit %.5f (%+.2f %%, %.2f std)\n", std::string(param_name(i)).c_str(),
                truth(s, i), at(r, i).value, 100 * rel, (at(r, i).value - truth(s, i)) / at(r, i).std);
    EXPECT_LT(std::abs(rel), 0.05) << param_name(i);
    EXPECT_TRUE(at(r, i).identifiable) << at(r, i).note;
  }
  // mu_s 0.9 never reached: a lower bound below it, mu_k unknown.
  const FrictionFitResult f = fit_friction(log, default_parameters(s.vehicle));
  EXPECT_EQ(f.slip_events, 0u);
  EXPECT_TRUE(f.mu_static.lower_bound);
  EXPECT_FALSE(f.mu_static.identifiable);
  EXPECT_GT(f.mu_static.value, 0.05);
  EXPECT_LT(f.mu_static.value, 0.9);
  EXPECT_FALSE(f.mu_kinetic.identifiable);
}

TEST(SpringFit, InertiaIntervalsCalibratedOver20Seeds) {
  std::array<int, 4> hits{};
  for (int seed = 1; seed <= 20; ++seed) {
    TempDir d;
    Scenario s;
    const Log log = test::simulate_lab_log(d, test::spring_identification_scenario(),
                                           {"seed=" + std::to_string(seed)}, SensorModel{}, "log.csv", &s);
    const InertiaFitResult r = fit_inertias(log, s.vehicle, default_parameters(s.vehicle));
    for (std::size_t k = 0; k < 4; ++k) {
      const auto& e = at(r, kInertiaParams[k]);
      hits[k] += e.lo <= truth(s, kInertiaParams[k]) && truth(s, kInertiaParams[k]) <= e.hi;
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    std::printf("spring calibration %-22s %d / 20 intervals contain the truth\n",
                std::string(param_name(kInertiaParams[k])).c_str(), hits[k]);
    EXPECT_GE(hits[k], 17) << param_name(kInertiaParams[k]);
  }
}

TEST(SpringFit, FrictionWithin003AndIntervalsCalibratedOver20Seeds) {
  int hits_s = 0, hits_k = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    TempDir d;
    Scenario s;
    const Log log = test::simulate_lab_log(d, test::friction_identification_scenario(), {"seed=" + std::to_string(seed)},
                                           SensorModel{}, "log.csv", &s);
    const FrictionFitResult f = fit_friction(log, default_parameters(s.vehicle));
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GE(f.slip_events, 10u);  // five releases, stick-slip in each
    EXPECT_TRUE(f.mu_static.identifiable) << f.mu_static.note;
    EXPECT_TRUE(f.mu_kinetic.identifiable) << f.mu_kinetic.note;
    EXPECT_NEAR(f.mu_static.value, kMuStaticTruth, 0.03);
    EXPECT_NEAR(f.mu_kinetic.value, kMuKineticTruth, 0.03);
    hits_s += f.mu_static.lo <= kMuStaticTruth && kMuStaticTruth <= f.mu_static.hi;
    hits_k += f.mu_kinetic.lo <= kMuKineticTruth && kMuKineticTruth <= f.mu_kinetic.hi;
  }
  std::printf("spring friction calibration: mu_static %d / 20, mu_kinetic %d / 20\n", hits_s, hits_k);
  EXPECT_GE(hits_s, 17);
  EXPECT_GE(hits_k, 17);
}

}  // namespace
}  // namespace wallpush::fit
