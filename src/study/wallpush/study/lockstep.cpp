// wallpush/study/lockstep.cpp: from a scenario to the kernel's plain parameters and back to
// run summaries (the kernel itself is lockstep_rigid.cpp).
#include "wallpush/study/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "wallpush/contact_controller.hpp"
#include "wallpush/mixer.hpp"
#include "wallpush/study/lockstep_kernel.hpp"

namespace wallpush::study {

static_assert(kLanes == kernel::kWidth);

bool lockstep_supported(const Scenario& s) {
  static const bool cpu = kernel::cpu_supported();
  return cpu && s.plant == "rigid" && s.controller.type == "contact";
}

std::vector<RunEvents> run_lockstep(const Scenario& s, std::span<const std::uint64_t> seeds) {
  const auto t0 = std::chrono::steady_clock::now();
  kernel::Params P{};
  P.model = rigid_coefficients(s.vehicle);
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
  P.theta_sp = theta.data(), P.yaw_sp = yaw.data(), P.altitude_sp = alt.data();
  P.n_table = static_cast<std::int64_t>(theta.size());
  P.law = contact_law_of(s.controller.model, s.controller.gains);
  P.mixer = Mixer(s.vehicle, s.saturation).coefficients();
  const DisturbanceSigma& d = s.disturbance.sigma;
  P.noise = d.any();
  P.sigma[0] = d.contact_yaw, P.sigma[1] = d.contact_pitch, P.sigma[2] = d.roll, P.sigma[3] = d.pitch;
  P.integrator = s.integrator;
  P.divergence_angle = s.divergence_angle;
  P.t_change = s.setpoints.contact_yaw.last_change_time();
  const auto [yb, ya] = s.setpoints.contact_yaw.last_change();
  P.yaw_after = ya;
  P.band = 0.02 * std::abs(ya - yb);
  P.track_settling = P.band > 0;
  for (int k = 0; k < kRigidStateSize; ++k) P.initial[k] = s.initial[k];

  std::vector<RunEvents> out(seeds.size());
  for (std::size_t base = 0; base < seeds.size(); base += kLanes) {
    // A partial batch is padded with its first seed: the same code for every run.
    std::uint64_t lane_seeds[kLanes];
    for (std::size_t j = 0; j < kLanes; ++j) lane_seeds[j] = seeds[base + j < seeds.size() ? base + j : base];
    kernel::LaneResult res[kLanes];
    kernel::run_batch(P, lane_seeds, res);
    for (std::size_t j = 0; j < kLanes && base + j < seeds.size(); ++j) {
      const kernel::LaneResult& o = res[j];
      RunEvents& e = out[base + j];
      RunSummary& m = e.summary;
      m.stable = o.stable;
      m.steps = o.steps;
      m.simulated_time = static_cast<double>(o.steps) * s.time_step;
      if (!o.stable) {
        m.diverged_at = m.simulated_time;
        // As the scalar loop: a non-finite state is a failure of the plant, else the rule's reason.
        m.divergence_reason = o.finite ? divergence_name(o.reason) : "failure";
        if (!o.finite) m.failure = RunFailure{"state", m.simulated_time, "plant rigid"};
      }
      m.max_abs_contact_yaw = o.max_yaw;
      m.max_abs_roll = o.max_roll;
      m.max_abs_contact_pitch = o.max_contact_pitch;
      m.force_samples = o.force_samples;
      m.force_mean = o.force_samples ? o.force_sum / static_cast<double>(o.force_samples) : 0.0;
      m.force_min = o.force_samples ? o.force_min : 0.0;
      m.force_max = o.force_samples ? o.force_max : 0.0;
      m.controller_updates = o.updates;
      m.saturated_updates = o.saturated_updates;
      m.saturation_fraction = o.updates ? static_cast<double>(o.saturated_updates) / static_cast<double>(o.updates) : 0.0;
      if (P.track_settling && m.stable && m.simulated_time > P.t_change && o.last_outside < m.simulated_time)
        m.settling_time_contact_yaw = o.last_outside - P.t_change;
      if (!std::isnan(o.first_saturation)) e.first_saturation = o.first_saturation;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& e : out) e.summary.wall_time_s = wall / static_cast<double>(out.size());
  return out;
}

}  // namespace wallpush::study
