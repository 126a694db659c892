// wallpush/sliding/friction.cpp: the `friction:` block and the vehicle's friction coefficients.
#include "wallpush/sliding/friction.hpp"

#include <string>
#include <vector>

#include "wallpush/error.hpp"
#include "wallpush/scenario.hpp"  // read_schedule

namespace wallpush::sliding {

void vehicle_wall_friction(const VehicleParams& v, Schedule& mu_static, Schedule& mu_kinetic) {
  if (!v.friction) return;
  mu_static = Schedule(v.friction->static_coefficient);
  mu_kinetic = Schedule(v.friction->kinetic_coefficient);
}

void read_wall_friction(const MapReader& root, Schedule& mu_static, Schedule& mu_kinetic, double& stick_velocity) {
  if (!root.has("friction")) {
    root.node("friction");
    return;
  }
  const MapReader f = root.map("friction");
  mu_static = read_schedule(f, "static", mu_static(0), 0, 10);
  mu_kinetic = read_schedule(f, "kinetic", mu_kinetic(0), 0, 10);
  stick_velocity = f.positive("stick_velocity", stick_velocity);
  // mu_k <= mu_s at every breakpoint of either schedule.
  std::vector<double> ts{0.0};
  for (auto& q : mu_static.points()) ts.push_back(q.first);
  for (auto& q : mu_kinetic.points()) ts.push_back(q.first);
  for (double t : ts)
    if (mu_kinetic(t) > mu_static(t) + 1e-12)
      f.fail("kinetic", "mu_k (" + format_number(mu_kinetic(t)) + ") must not exceed mu_s (" + format_number(mu_static(t)) +
                            ") at t = " + format_number(t) + " s");
  f.finish();
}

}  // namespace wallpush::sliding
