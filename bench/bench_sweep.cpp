// bench/bench_sweep.cpp: a rigid-plant Monte Carlo sweep (the report's vehicle, 50 Hz contact
// controller, 1 ms Euler step, 20 dBW disturbance, motor limits on) run by the sweep engine
// with 1 and 2 jobs: counters runs_per_second and run_steps_per_second (plant steps of all
// runs per wall-clock second). Also the lock-step kernel alone on one core, and the scalar
// loop (--no-lockstep) for comparison, and the multibody plant's kernel on the same runs. Goals:
// 50 M run-steps/s per core, 1.8x with 2 jobs; the multibody kernel 30 M run-steps/s
// per job with 20 dBW.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/run.hpp"
#include "wallpush/study/lockstep.hpp"
#include "wallpush/study/sweep.hpp"

namespace {

using namespace wallpush;

const char* kSweep = R"(
name: bench
scenario:
  duration: 10.0
  time_step: 0.001
  plant: rigid
  saturation: true
  controller: {type: contact, rate: 50}
  disturbance: {power_dbw: 20}
  output: {rate: 0, plots: false}
seed: 7
seeds: 64
axes:
  - {key: setpoints.force, from: 2, to: 15, steps: 16}
)";

study::SweepSpec spec() {
  return study::parse_sweep(YAML::Load(kSweep), "", ".");
}

void sweep(benchmark::State& st, bool lockstep) {
  const auto s = spec();
  const auto dir = std::filesystem::temp_directory_path() / "wallpush-bench-sweep";
  study::SweepOptions opt;
  opt.out = dir;
  opt.jobs = static_cast<int>(st.range(0));
  opt.plots = false;
  opt.lockstep = lockstep;
  const study::RunFunction run = [](const Scenario& sc, SampleSink* sink) { return run_rigid(sc, sink); };
  double runs = 0, steps = 0, wall = 0;
  for (auto _ : st) {
    const auto r = study::run_sweep(s, run, opt);
    runs += static_cast<double>(r.runs_run);
    steps += static_cast<double>(r.steps);
    wall += r.wall_time_s;
  }
  st.counters["runs_per_second"] = runs / wall;
  st.counters["run_steps_per_second"] = steps / wall;
  std::filesystem::remove_all(dir);
}

void BM_SweepLockstep(benchmark::State& st) { sweep(st, true); }
void BM_SweepScalar(benchmark::State& st) { sweep(st, false); }

/// The kernel alone, one core: 64 runs of 10 s at 8.5 N on `plant`.
void lockstep_kernel(benchmark::State& st, const char* plant) {
  const auto s = spec();
  Scenario sc = study::point_scenario(s, {8.5});
  sc.plant = plant;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t k = 0; k < 64; ++k) seeds.push_back(k + 1);
  std::int64_t steps = 0;
  for (auto _ : st) {
    const auto ev = study::run_lockstep(sc, seeds);
    for (const auto& e : ev) steps += e.summary.steps;
  }
  st.counters["run_steps_per_second"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_LockstepKernel(benchmark::State& st) { lockstep_kernel(st, "rigid"); }
void BM_LockstepKernelMultibody(benchmark::State& st) { lockstep_kernel(st, "multibody"); }

[[maybe_unused]] const bool kRegistered = [] {
  register_plant(multibody::multibody_plant_module());
  return true;
}();

}  // namespace

BENCHMARK(BM_SweepLockstep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_SweepScalar)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_LockstepKernel)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LockstepKernelMultibody)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
