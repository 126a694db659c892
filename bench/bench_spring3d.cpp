// bench/bench_spring3d.cpp: plant steps per second of the 3-D spring plant (spring3d), the
// report's vehicle, 1 ms steps, Euler (4 sub-steps: the arm's mode), no rows:
//   BM_Spring3dStuck: the contact controller (50 Hz) holding 7.27 N for 10 s, the tip stuck;
//   BM_Spring3dSlipping: the same with a 1.8 kg controller model at mu_s = mu_k = 0.1: the tip
//     slides down from the start until the vehicle falls away (about 0.6 s: the run's set-up
//     counts in it);
//   BM_Spring3dSlidingSteps: plant steps alone, the tip sliding down the wall at mu_k 0.1 under
//     a held command (1000 steps from the same sliding state, the steps of a run that slides);
//   BM_Sim2dStuck: the spring plant on Box2D (sim2d) holding the same push.
// items_per_second = steps/s; the goal is spring3d >= 1 M steps/s, stuck or sliding, and >= 2x
// sim2d.
#include <benchmark/benchmark.h>

#include <cmath>

#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/sim2d/spring_plant.hpp"
#include "wallpush/spring3d/spring3d_plant.hpp"

namespace {

using namespace wallpush;

Scenario push(const std::string& plant, double duration) {
  Scenario s;
  s.plant = plant;
  s.duration = duration;
  s.setpoints.force = Schedule(7.27);
  s.initial[kPitch] = pitch_for_force(s.vehicle, 7.27);
  s.controller.model = s.vehicle;
  s.output.rate = 0;
  resolve_gains(s);
  return s;
}

template <class Run>
void steps_of(benchmark::State& st, const Scenario& s, Run run) {
  std::int64_t steps = 0, slipped = 0;
  for (auto _ : st) {
    const RunSummary r = run(s);
    benchmark::DoNotOptimize(r.max_abs_contact_yaw);
    steps += r.steps;
    for (const auto& [k, v] : r.plant_metrics)
      if (k.name == "time_slipping") slipped += static_cast<std::int64_t>(v * 1000);
  }
  st.SetItemsProcessed(steps);
  st.counters["sliding_share"] = steps > 0 ? static_cast<double>(slipped) / static_cast<double>(steps) : 0.0;
}

void BM_Spring3dStuck(benchmark::State& st) {
  steps_of(st, push("spring3d", 10.0), [](const Scenario& s) { return spring3d::run_spring3d(s, nullptr); });
}

void BM_Spring3dSlipping(benchmark::State& st) {
  Scenario s = push("spring3d", 2.0);
  s.controller.model.mass = 1.8;  // loads the tip down the wall (spring3d/README)
  s.controller.model_mismatch = true;
  resolve_gains(s);
  spring3d::Spring3dConfig c;
  c.friction_static = Schedule(0.1);
  c.friction_kinetic = Schedule(0.1);
  s.plant_options = c;
  steps_of(st, s, [](const Scenario& sc) { return spring3d::run_spring3d(sc, nullptr); });
}

void BM_Spring3dSlidingSteps(benchmark::State& st) {
  const VehicleParams v;
  spring3d::Spring3dConfig c;
  c.friction_static = Schedule(0.1);
  c.friction_kinetic = Schedule(0.1);
  const spring3d::Spring3dPlant plant(v, c, Integrator::euler, 1e-3);
  const double theta = pitch_for_force(v, 7.27);
  RigidState x0 = RigidState::Zero();
  x0[kPitch] = theta;
  spring3d::Spring3dState start = plant.initial_state(x0, 7.27);
  start.mode = spring3d::ContactMode::sliding;
  start.dir_y = 0, start.dir_z = -1;
  const Command u{0.9 * v.mass * kGravity / std::cos(theta), 0, 0, 0};  // short of the weight: it slides down
  std::int64_t steps = 0, sliding = 0;
  for (auto _ : st) {
    spring3d::Spring3dState x = start;
    for (int k = 0; k < 1000; ++k) {
      x = plant.step(x, u, {}, 1e-3);
      sliding += x.mode == spring3d::ContactMode::sliding;
    }
    benchmark::DoNotOptimize(x.q[spring3d::kTipZ]);
    steps += 1000;
  }
  st.SetItemsProcessed(steps);
  st.counters["sliding_share"] = static_cast<double>(sliding) / static_cast<double>(steps);
}

void BM_Sim2dStuck(benchmark::State& st) {
  steps_of(st, push("spring2d", 10.0), [](const Scenario& s) { return sim2d::run_spring2d(s, nullptr); });
}

}  // namespace

BENCHMARK(BM_Spring3dStuck)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Spring3dSlipping)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Spring3dSlidingSteps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim2dStuck)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
