// bench/bench_rigid.cpp: plant steps per second of the rigid model (the report's) and, beside
// it, of the exact multibody plant, with the contact controller in the loop (50 Hz controller,
// 1 ms step, single thread), with and without the report's disturbance, Euler and RK4; the path
// of `wallpush run` without rows (run_rigid / run_multibody). Reported as items_per_second
// (= plant steps/s).
#include <benchmark/benchmark.h>

#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/run.hpp"

namespace {

using namespace wallpush;

Scenario bench_scenario(Integrator integ, double dbw) {
  Scenario s;
  s.duration = 10.0;
  s.integrator = integ;
  s.setpoints.force = Schedule(8.5);
  s.initial[kPitch] = pitch_for_force(s.vehicle, 8.5);
  s.controller.model = s.vehicle;
  if (dbw > -100) {
    const double sig = sigma_from_dbw(dbw);
    s.disturbance.sigma = {sig, sig, sig, sig};
  }
  s.output.rate = 0;
  resolve_gains(s);
  return s;
}

void run(benchmark::State& st, Integrator integ, double dbw, bool exact = false) {
  Scenario s = bench_scenario(integ, dbw);
  std::int64_t steps = 0;
  for (auto _ : st) {
    const RunSummary r = exact ? multibody::run_multibody(s, nullptr) : run_rigid(s, nullptr);
    benchmark::DoNotOptimize(r.max_abs_contact_yaw);
    steps += r.steps;
  }
  st.SetItemsProcessed(steps);
}

void BM_RigidEulerNoNoise(benchmark::State& st) { run(st, Integrator::euler, -1000); }
void BM_RigidEulerDisturbance20dBW(benchmark::State& st) { run(st, Integrator::euler, 20); }
void BM_RigidRK4NoNoise(benchmark::State& st) { run(st, Integrator::rk4, -1000); }
void BM_MultibodyEulerNoNoise(benchmark::State& st) { run(st, Integrator::euler, -1000, true); }
void BM_MultibodyEulerDisturbance20dBW(benchmark::State& st) { run(st, Integrator::euler, 20, true); }

}  // namespace

BENCHMARK(BM_RigidEulerNoNoise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RigidEulerDisturbance20dBW)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RigidRK4NoNoise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MultibodyEulerNoNoise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MultibodyEulerDisturbance20dBW)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
