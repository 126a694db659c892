// wallpush/lockstep.cpp: from a scenario to the kernels' plain parameters and from the lanes'
// results back to run summaries (the kernels themselves: lockstep_batch.hpp and each plant's
// kernel file, e.g. lockstep_rigid.cpp); the rigid plant's lock-step entry.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "wallpush/lockstep.hpp"

#include "wallpush/contact_controller.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/mixer.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush {

using kernel::BatchParams;
using kernel::LaneResult;
using kernel::kWidth;

BatchParams batch_params(const Scenario& s, std::vector<double>& tables) {
  BatchParams P{};
  P.stop = &interrupt_requested();  // SIGINT/SIGTERM stop a batch as they stop the scalar loop
  P.h = s.time_step;
  P.n_ctrl = std::max<std::int64_t>(1, std::llround(1.0 / s.controller.rate / s.time_step));
  P.n_steps = static_cast<std::int64_t>(std::llround(s.duration / s.time_step));
  // The setpoint tables end at the first update at or after the schedules' last points: from
  // there on every schedule returns its last value, which the kernel holds. Their length (and
  // memory) is set by the schedules, not by the length of the run.
  const SetpointSchedules& sch = s.setpoints;
  const double t_hold = std::max({sch.force.points().back().first, sch.contact_yaw.points().back().first,
                                  sch.altitude.points().back().first});
  std::vector<double> theta, yaw, alt;
  for (std::int64_t k = 0; k < P.n_steps; k += P.n_ctrl) {
    const double t = static_cast<double>(k) * s.time_step;
    const Setpoints sp = sch.at(t);
    theta.push_back(pitch_for_force(s.controller.model, sp.force));  // eq. 11
    yaw.push_back(sp.contact_yaw);
    alt.push_back(sp.altitude);
    if (t >= t_hold) break;
  }
  if (theta.empty()) theta = {0.0}, yaw = {0.0}, alt = {0.0};  // a run of no steps
  P.n_table = static_cast<std::int64_t>(theta.size());
  tables.clear();
  tables.insert(tables.end(), theta.begin(), theta.end());
  tables.insert(tables.end(), yaw.begin(), yaw.end());
  tables.insert(tables.end(), alt.begin(), alt.end());
  P.theta_sp = tables.data(), P.yaw_sp = tables.data() + P.n_table, P.altitude_sp = tables.data() + 2 * P.n_table;
  P.law = contact_law_of(s.controller.model, s.controller.gains);
  P.mixer = Mixer(s.vehicle, s.saturation).coefficients();
  const DisturbanceSigma& d = s.disturbance.sigma;
  P.noise = d.any();
  P.sigma[0] = d.contact_yaw, P.sigma[1] = d.contact_pitch, P.sigma[2] = d.roll, P.sigma[3] = d.pitch;
  P.integrator = s.integrator;
  P.divergence_angle = s.divergence_angle;
  const auto [yb, ya] = s.setpoints.contact_yaw.last_change();
  P.settling = SettlingBand::of(s.setpoints.contact_yaw.last_change_time(), yb, ya);
  return P;
}

std::vector<RunSummary> run_batches(const Scenario& s, const BatchParams& P, const std::string& plant,
                                    std::span<const std::uint64_t> seeds,
                                    const std::function<void(const std::uint64_t* seeds, LaneResult* out)>& batch) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RunSummary> out(seeds.size());
  for (std::size_t base = 0; base < seeds.size(); base += kWidth) {
    std::uint64_t lane_seeds[kWidth];
    for (std::size_t j = 0; j < kWidth; ++j) lane_seeds[j] = seeds[base + j < seeds.size() ? base + j : base];
    LaneResult res[kWidth];
    batch(lane_seeds, res);
    for (std::size_t j = 0; j < kWidth && base + j < seeds.size(); ++j) {
      const LaneResult& o = res[j];
      RunSummary& m = out[base + j];
      m.stable = o.stable;
      m.interrupted = P.stop != nullptr && P.stop->load() && o.stable && o.steps < P.n_steps;  // stopped early
      m.steps = o.steps;
      m.simulated_time = static_cast<double>(o.steps) * s.time_step;
      if (!o.stable) {
        m.diverged_at = m.simulated_time;
        // As the scalar loop: a non-finite state is a failure of the plant, else the rule's reason.
        m.divergence_reason = o.finite ? divergence_name(o.reason) : "failure";
        if (!o.finite) m.failure = RunFailure{"state", m.simulated_time, plant};
      }
      finish_statistics(o.tally, P.settling, m);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& m : out) m.wall_time_s = wall / static_cast<double>(out.size());
  return out;
}

std::vector<RunSummary> rigid_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds) {
  std::vector<double> tables;
  BatchParams P = batch_params(s, tables);
  for (int k = 0; k < kRigidStateSize; ++k) P.initial[k] = s.initial[k];
  const RigidCoefficients<double> c = rigid_coefficients(s.vehicle);
  return run_batches(s, P, plant_label<RigidPlant>(), seeds, [&](const std::uint64_t* lane_seeds, LaneResult* out) {
    kernel::rigid_batch(P, c, lane_seeds, out);
  });
}

}  // namespace wallpush
