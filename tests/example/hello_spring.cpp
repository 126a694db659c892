// tests/example/hello_spring.cpp: a scenario run on a module's plant from an installed wallpush
// (find_package(wallpush REQUIRED COMPONENTS sim2d multibody spring3d logs sensors fit study modules
// commands)), and a test. Loads the
// scenario given as argument 1 (spring-step-response.yaml) with the overrides that follow (e.g.
// duration=3) and runs it on the Box2D spring plant, on the exact multibody plant and on the 3-D
// spring plant, each registered the way a program registers a module (one line); exits 0 when
// every run is stable and its mean wall force is within 2 % of the force setpoint, and the
// program's `design` command, called as a library, solves the report's design (Riccati residual
// below 1e-9).
#include <wallpush/commands.hpp>  // the umbrella headers of the installed components
#include <wallpush/fit.hpp>
#include <wallpush/logs.hpp>
#include <wallpush/multibody.hpp>
#include <wallpush/sensors.hpp>
#include <wallpush/sim2d.hpp>
#include <wallpush/sliding.hpp>
#include <wallpush/spring3d.hpp>
#include <wallpush/study.hpp>
#include <wallpush/wallpush.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) try {
  if (argc < 2) return std::printf("usage: hello_spring SCENARIO.yaml [KEY=VALUE...]\n"), 2;
  wallpush::register_plant(wallpush::sim2d::spring_plant_module());  // `plant: spring2d` now parses
  wallpush::register_plant(wallpush::multibody::multibody_plant_module());  // and `plant: multibody`
  wallpush::register_plant(wallpush::spring3d::spring3d_plant_module());    // and `plant: spring3d`
  const wallpush::Scenario s = wallpush::load_scenario(argv[1], std::vector<std::string>(argv + 2, argv + argc));
  const auto r = wallpush::run_on_plant(s, nullptr);
  const double setpoint = s.setpoints.force(s.duration);
  std::printf("hello spring: stable %d, force %.3f N (setpoint %.3f N), %lld steps\n", r.stable, r.force_mean,
              setpoint, static_cast<long long>(r.steps));
  // The same push on the exact multibody plant (the scenario's spring keys do not apply there).
  wallpush::Scenario m = s;
  m.plant = "multibody";
  m.plant_options.reset();
  const auto rm = wallpush::run_on_plant(m, nullptr);
  std::printf("hello multibody: stable %d, force %.3f N\n", rm.stable, rm.force_mean);
  // And on the 3-D spring plant, with its defaults.
  wallpush::Scenario t = m;
  t.plant = "spring3d";
  const auto rt = wallpush::run_on_plant(t, nullptr);
  std::printf("hello spring3d: stable %d, force %.3f N\n", rt.stable, rt.force_mean);
  const auto d = wallpush::commands::design_command({});
  std::printf("hello design: K(0,0) %.4f, Riccati residual %.2e\n", d.design.K(0, 0), d.design.riccati_residual);
  const bool ok = d.design.ok() && d.design.riccati_residual < 1e-9 && r.stable && r.steps > 0 && std::abs(r.force_mean - setpoint) < 0.02 * setpoint && rm.stable &&
                  std::abs(rm.force_mean - setpoint) < 0.02 * setpoint && rt.stable &&
                  std::abs(rt.force_mean - setpoint) < 0.02 * setpoint;
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  return std::printf("hello spring: %s\n", e.what()), 1;
}
