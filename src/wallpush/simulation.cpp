// wallpush/simulation.cpp: the loop's out-of-line steps (period ratios, failures, the controller
// update), the column names shared by every plant's time series, the first non-finite value of a
// measurement or command, and a run's statistics (run_statistics.hpp).
#include "wallpush/simulation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wallpush {

namespace loop {

std::int64_t steps_per_period(double period, double h) {
  const double n = period / h;
  const auto k = static_cast<std::int64_t>(std::llround(n));
  if (k < 1 || std::abs(n - static_cast<double>(k)) > 1e-6 * n)
    throw std::invalid_argument("period " + std::to_string(period) + " s is not a whole multiple of the time step");
  return k;
}

void mark_failed(RunSummary& s, RunFailure f) {
  s.diverged_at = f.time;
  s.failure = std::move(f);
  s.stable = false;
  s.divergence_reason = "failure";
}

std::optional<RunFailure> update_controller(Controller& controller, const Mixer& mixer, double t, const Measurement& y,
                                            const Setpoints& now, Command& u, bool& saturated) {
  Command cmd;
  try {
    cmd = controller.update(t, y, now);
  } catch (const std::exception& e) {
    return RunFailure{std::string("exception: ") + e.what(), t, "controller " + controller.name()};
  } catch (...) {
    return RunFailure{"exception of unknown type", t, "controller " + controller.name()};
  }
  if (!all_finite(cmd)) return RunFailure{"controller output " + first_non_finite(cmd), t, "controller " + controller.name()};
  u = mixer.deliver(cmd, &saturated);
  return std::nullopt;
}

}  // namespace loop

void finish_statistics(const RunTally& t, const SettlingBand& b, RunSummary& s) {
  s.max_abs_contact_yaw = t.max_yaw;  // (R1)
  s.max_abs_roll = t.max_roll;
  s.max_abs_contact_pitch = t.max_contact_pitch;
  s.force_samples = t.force_samples;  // (R3)
  s.force_mean = t.force_samples > 0 ? t.force_sum / static_cast<double>(t.force_samples) : 0.0;
  s.force_min = t.force_samples > 0 ? t.force_min : 0.0;
  s.force_max = t.force_samples > 0 ? t.force_max : 0.0;
  s.controller_updates = t.updates;  // (R4)
  s.saturated_updates = t.saturated_updates;
  s.saturation_fraction = t.updates ? static_cast<double>(t.saturated_updates) / static_cast<double>(t.updates) : 0.0;
  if (!std::isnan(t.first_saturation)) s.first_saturation_at = t.first_saturation;
  // (R2): settled only if the band was held for the last part of the run.
  if (b.band > 0 && s.stable && s.simulated_time > b.t_change && t.last_outside < s.simulated_time)
    s.settling_time_contact_yaw = t.last_outside - b.t_change;
}

std::vector<std::string> common_columns() {
  return {"t",          "contact_yaw",   "contact_yaw_rate", "contact_pitch",  "contact_pitch_rate",
          "roll",       "roll_rate",     "pitch",            "pitch_rate",     "thrust",
          "torque_roll", "torque_pitch", "torque_yaw",       "force_normal",   "force_lateral",
          "force_vertical", "setpoint_force", "setpoint_contact_yaw", "saturated"};
}

std::string first_non_finite(const Measurement& y) {
  const std::pair<const char*, double> q[] = {
      {"contact_yaw", y.contact_yaw}, {"contact_yaw_rate", y.contact_yaw_rate}, {"contact_pitch", y.contact_pitch},
      {"contact_pitch_rate", y.contact_pitch_rate}, {"roll", y.roll}, {"roll_rate", y.roll_rate}, {"pitch", y.pitch},
      {"pitch_rate", y.pitch_rate}, {"yaw", y.yaw}, {"yaw_rate", y.yaw_rate}, {"x", y.x}, {"y", y.y}, {"z", y.z},
      {"vx", y.vx}, {"vy", y.vy}, {"vz", y.vz}};
  for (const auto& [name, v] : q)
    if (!std::isfinite(v)) return name;
  return "";
}

std::string first_non_finite(const Command& u) {
  if (!std::isfinite(u.thrust)) return "thrust";
  if (!std::isfinite(u.torque_roll)) return "torque_roll";
  if (!std::isfinite(u.torque_pitch)) return "torque_pitch";
  if (!std::isfinite(u.torque_yaw)) return "torque_yaw";
  return "";
}

std::string first_non_finite(const WallForce& f) {
  if (!std::isfinite(f.normal)) return "force_normal";
  if (!std::isfinite(f.lateral)) return "force_lateral";
  if (!std::isfinite(f.vertical)) return "force_vertical";
  return "";
}

}  // namespace wallpush
