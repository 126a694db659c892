// wallpush/simulation.hpp: the loop that composes a plant, a controller and the actuators.
//
// Per plant step k (t_k = k h):
//   every n_c = period/h steps: y = measure(x), sp = setpoints(t_k), u_cmd = controller(t_k, y, sp),
//                              u = mixer.deliver(u_cmd)   (zero-order hold until the next update)
//   w = disturbance sample;  x <- plant.step(x, u, w, h)
//   divergence check: non-finite state (a failure, below), or divergence_of (divergence.hpp:
//                     |Psi|, |Theta|, |phi| > divergence_angle, or |theta| > pi/2)
//                     ->  stop, stable = false, diverged_at = t (a result, not an error)
//   every n_o steps a row goes to the sink (state, delivered command, wall force, setpoints,
//   plant-specific columns); the row at the end of the run is the one a longer run writes at
//   that time (a controller update due then is made for it), so a run's rows are a prefix of
//   a longer run's, byte for byte (tests/cli/test_long_runs.cpp).
// Numerical faults: a non-finite controller output, wall force or plant state ends the run at
// the step it appears (stable = false, RunSummary::failure names the quantity, the time and the
// source); so does a controller that throws. The row of that step is not written, nor any
// after it: the time series holds only finite numbers (a row with a non-finite value that the
// checks above did not name is itself caught, by its column, and not written).
// A Plant is any type with
//   State step(const State&, const Command&, const AngularDisturbance&, double h) const;
//   Measurement measure(const State&) const;   WallForce wall_force(const State&, const Command&) const;
//   static bool finite(const State&);   MonitoredAngles angles(const State&) const;
//   optionally  static std::string first_non_finite(const State&)  (the quantity's name, "" if none)
//   kExtraColumns (a std::array of OutputSpec: name, unit, role; plant_outputs.hpp);
//   void extra_values(const State&, std::span<double>) const;
//   optionally  struct Metrics { static constexpr std::array<OutputSpec, K> kOutputs;
//                                void observe(const Plant&, const State&, double t, double h);
//                                void write(std::vector<PlantMetric>&) const; };  (kOutputs' order)
//   optionally  struct StepCache;  MonitoredAngles angles(const State&, StepCache&) const;
//               State step(const State&, const Command&, const AngularDisturbance&, double h, const StepCache&) const;
//               (angles() of the current state fills the cache; the next step's first stage, at that state,
//               reads it instead of recomputing: the same bits)
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "wallpush/controller.hpp"
#include "wallpush/disturbance.hpp"
#include "wallpush/divergence.hpp"
#include "wallpush/mixer.hpp"
#include "wallpush/plant_outputs.hpp"
#include "wallpush/run_statistics.hpp"
#include "wallpush/schedule.hpp"
#include "wallpush/types.hpp"

namespace wallpush {

/// The plant interface: a pure step and what can be observed of a state.
template <class P>
concept Plant = requires(const P& p, const typename P::State& x, const Command& u, const AngularDisturbance& w,
                         double h, std::span<double> out) {
  { p.step(x, u, w, h) } -> std::convertible_to<typename P::State>;
  { p.measure(x) } -> std::convertible_to<Measurement>;
  { p.wall_force(x, u) } -> std::convertible_to<WallForce>;
  { P::finite(x) } -> std::convertible_to<bool>;
  { p.angles(x) } -> std::convertible_to<MonitoredAngles>;
  { P::kExtraColumns.size() } -> std::convertible_to<std::size_t>;
  p.extra_values(x, out);
};

/// Schedules of the setpoints, s -> SI value.
struct SetpointSchedules {
  Schedule force{2.0};        ///< N
  Schedule contact_yaw{0.0};  ///< rad
  Schedule altitude{0.0};     ///< m
  Schedule lateral{0.0};      ///< m
  Setpoints at(double t) const { return {force(t), contact_yaw(t), altitude(t), lateral(t)}; }
};

/// Timing and stopping rules of one run.
struct LoopConfig {
  double duration = 10.0;           ///< s
  double time_step = 1e-3;          ///< plant step h, s
  double output_period = 0.01;      ///< s between rows; 0 = no rows
  double divergence_angle = 1.0;    ///< rad: |Psi|, |Theta| or |phi| beyond it ends the run
  const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by a signal handler) to end the run early
};

/// A numerical fault or exception that ended a run: which quantity, when, and where.
struct RunFailure {
  std::string quantity;  ///< e.g. "roll_rate", "controller output torque_yaw", "exception: ..."
  double time = 0;       ///< s
  std::string source;    ///< "plant rigid", "controller contact", ...
};

/// Receives the time-series rows of a run.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  /// Called once before columns() with the plant's extra columns (the last names columns() gets):
  /// their units and roles (plant_outputs.hpp), for sinks that treat outputs by role.
  virtual void plant_columns(std::span<const OutputSpec> extra) { (void)extra; }
  /// Called once before the first row with the column names.
  virtual void columns(const std::vector<std::string>& names) = 0;
  /// One row, in the order of columns().
  virtual void row(std::span<const double> values) = 0;
};

/// Scalar results of a run (summary.json).
struct RunSummary {
  bool stable = true;
  std::optional<double> diverged_at;  ///< s
  std::string divergence_reason;      ///< which quantity left its bound
  std::optional<RunFailure> failure;  ///< a non-finite value or an exception stopped the run
  bool interrupted = false;           ///< LoopConfig::stop was set
  double max_abs_contact_yaw = 0, max_abs_roll = 0, max_abs_contact_pitch = 0;  ///< rad
  std::optional<double> settling_time_contact_yaw;  ///< s after the last setpoint change (2 % band)
  /// Wall normal force, N, sampled at every controller update (and the final state).
  double force_mean = 0, force_min = 0, force_max = 0;
  std::int64_t force_samples = 0;
  double saturation_fraction = 0;  ///< share of controller updates with a clipped motor
  std::optional<double> first_saturation_at;  ///< s: first controller update with a clipped motor
  std::int64_t steps = 0, controller_updates = 0, saturated_updates = 0;
  double simulated_time = 0;  ///< s
  double wall_time_s = 0;     ///< s
  std::vector<PlantMetric> plant_metrics;  ///< the plant's own (Metrics::kOutputs), e.g. slip
};

/// The plant metric with that role (RunSummary::plant_metrics), or nullptr.
inline const PlantMetric* find_metric(const RunSummary& s, OutputRole role) {
  for (const PlantMetric& m : s.plant_metrics)
    if (m.spec.role == role) return &m;
  return nullptr;
}

/// Metrics accumulator of plant P: P::Metrics when the plant defines one, else nothing.
template <class P>
struct PlantMetricsOf {
  struct None {
    void observe(const P&, const typename P::State&, double, double) {}
    void write(std::vector<PlantMetric>&) const {}
  };
  using type = None;
};
template <class P>
  requires requires { typename P::Metrics; }
struct PlantMetricsOf<P> {
  using type = typename P::Metrics;
};

/// P::StepCache for a plant that has one (see simulate), else an empty type.
template <class P>
struct StepCacheType {
  struct None {};
  using type = None;
};
template <class P>
  requires requires { typename P::StepCache; }
struct StepCacheType<P> {
  using type = typename P::StepCache;
};
template <class P>
using StepCacheOf = typename StepCacheType<P>::type;

/// The plant's name for messages ("plant" when it has no static name()).
template <class P>
std::string plant_label() {
  if constexpr (requires { P::name(); }) return "plant " + std::string(P::name());
  else return "plant";
}

/// The first non-finite quantity of a measurement ("" when all are finite).
std::string first_non_finite(const Measurement& y);
/// The first non-finite field of a command or wall force ("" when all are finite).
std::string first_non_finite(const Command& u);
std::string first_non_finite(const WallForce& f);
/// True when every field is finite: the loop's check at each controller update, which names
/// the field (first_non_finite, a string) only when one is not.
inline bool all_finite(const Command& u) {
  return std::isfinite(u.thrust) && std::isfinite(u.torque_roll) && std::isfinite(u.torque_pitch) &&
         std::isfinite(u.torque_yaw);
}
inline bool all_finite(const WallForce& f) {
  return std::isfinite(f.normal) && std::isfinite(f.lateral) && std::isfinite(f.vertical);
}

/// Names of the common time-series columns (before the plant's own).
std::vector<std::string> common_columns();

namespace loop {

/// The loop's steps (simulate composes them).
/// Plant steps per period; throws std::invalid_argument when the period is not a whole multiple
/// of the time step h (the scenario parser checks this first).
std::int64_t steps_per_period(double period, double h);

/// Marks the run failed by f (stable = false, diverged_at = f.time, reason "failure").
void mark_failed(RunSummary& s, RunFailure f);

/// One controller update at time t: asks the controller and delivers its command through the
/// mixer into u (saturated: a motor clipped). Returns the failure that ends the run (a throwing
/// controller, a non-finite command) or nothing.
std::optional<RunFailure> update_controller(Controller& controller, const Mixer& mixer, double t, const Measurement& y,
                                            const Setpoints& now, Command& u, bool& saturated);

/// Writes a run's time-series rows to a sink: the common columns, then the plant's own.
template <Plant P>
class RowWriter {
 public:
  /// Declares the columns to the sink (none when sink is null).
  explicit RowWriter(SampleSink* sink) : sink_(sink) {
    if (!sink_) return;
    auto names = common_columns();
    for (const OutputSpec& c : P::kExtraColumns) names.emplace_back(c.name);
    sink_->plant_columns(P::kExtraColumns);
    sink_->columns(names);
    row_.resize(names.size());
  }

  /// Fills the row of state x at time t and writes it; returns the first column holding a
  /// non-finite value instead ("" when the row is written).
  std::string write(const P& plant, double t, const typename P::State& x, const Command& u, const WallForce& f,
                    const Setpoints& spt, bool saturated) {
    constexpr std::size_t n_extra = P::kExtraColumns.size();
    const Measurement y = plant.measure(x);
    std::size_t i = 0;
    row_[i++] = t;
    for (double v : {y.contact_yaw, y.contact_yaw_rate, y.contact_pitch, y.contact_pitch_rate, y.roll, y.roll_rate,
                     y.pitch, y.pitch_rate, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, f.normal, f.lateral,
                     f.vertical})
      row_[i++] = v;
    row_[i++] = spt.force;
    row_[i++] = spt.contact_yaw;
    row_[i++] = saturated ? 1.0 : 0.0;
    if constexpr (n_extra > 0) plant.extra_values(x, std::span<double>(row_.data() + i, n_extra));
    for (std::size_t c = 0; c < row_.size(); ++c)
      if (!std::isfinite(row_[c])) {
        const auto common = common_columns();
        return c < common.size() ? common[c] : std::string(P::kExtraColumns[c - common.size()].name);
      }
    sink_->row(row_);
    return "";
  }

 private:
  SampleSink* sink_;
  std::vector<double> row_;
};

/// The quantity a non-finite state of P is reported by: the plant's own name for it, else the
/// first non-finite measurement, else "state".
template <Plant P>
std::string state_fault(const P& plant, const typename P::State& x) {
  if constexpr (requires { P::first_non_finite(x); }) {
    if (std::string bad = P::first_non_finite(x); !bad.empty()) return bad;
  }
  const std::string bad = first_non_finite(plant.measure(x));
  return bad.empty() ? "state" : bad;
}

/// The wall force of the row written at the end of a run: the one a longer run writes at this
/// time. When a controller update is due (due_update), it is made for the row with the command it
/// gives (u and saturated take it; the statistics, which end with the last step, do not count it);
/// should that update throw or give a non-finite command or force, the held command stays.
template <Plant P>
WallForce last_row_force(const P& plant, const typename P::State& x, Controller& controller, const Mixer& mixer,
                         const Setpoints& now, double t, bool due_update, Command& u, bool& saturated, WallForce held) {
  if (!due_update) return held;
  try {
    const Command cmd = controller.update(t, plant.measure(x), now);
    if (!first_non_finite(cmd).empty()) return held;
    bool sat = false;
    const Command delivered = mixer.deliver(cmd, &sat);
    if (const WallForce g = plant.wall_force(x, delivered); first_non_finite(g).empty()) {
      u = delivered;
      saturated = sat;
      return g;
    }
  } catch (...) {
  }
  return held;
}

/// The wall force of state x under u at time t: into the statistics at a controller update,
/// into the row when one is due. Returns the quantity that fails the run ("" when none).
template <Plant P>
std::string force_and_row(const P& plant, const typename P::State& x, const Command& u, double t, bool update,
                          bool record, const SetpointSchedules& sp, bool saturated, RunTally& tally, RowWriter<P>& rows) {
  const WallForce f = plant.wall_force(x, u);
  if (!all_finite(f)) return first_non_finite(f);
  if (update) tally.add_force(f.normal);
  return record ? rows.write(plant, t, x, u, f, sp.at(t), saturated) : std::string();
}

/// The end of a run that went to its duration (s.simulated_time): the final state's force joins
/// the statistics, and (row_due) the last row is written with last_row_force's command. A
/// non-finite force or row fails the run.
template <Plant P>
void end_of_run(const P& plant, const typename P::State& x, Controller& controller, const Mixer& mixer,
                const Setpoints& now, bool row_due, bool update_due, RowWriter<P>& rows, Command& u, bool& saturated,
                RunTally& tally, RunSummary& s) {
  const double t = s.simulated_time;
  const WallForce f = plant.wall_force(x, u);
  if (!first_non_finite(f).empty()) {
    mark_failed(s, {first_non_finite(f), t, plant_label<P>()});
    return;
  }
  tally.add_force(f.normal);
  if (!row_due) return;
  const WallForce f_row = last_row_force(plant, x, controller, mixer, now, t, update_due, u, saturated, f);
  if (std::string bad = rows.write(plant, t, x, u, f_row, now, saturated); !bad.empty())
    mark_failed(s, {std::move(bad), t, plant_label<P>()});
}

/// Whether the run ends after the step to time t1 (s) that gave state x with angles a: a
/// non-finite state (a failure) or the divergence rule (stable = false, a result).
template <Plant P>
bool ends_after_step(const P& plant, const typename P::State& x, const MonitoredAngles& a, double t1,
                     double divergence_angle, RunSummary& s) {
  if (!P::finite(x)) {
    mark_failed(s, {state_fault(plant, x), t1, plant_label<P>()});
    return true;
  }
  if (const Divergence d = divergence_of(a.contact_yaw, a.contact_pitch, a.roll, a.pitch, divergence_angle);
      d != Divergence::none) {
    s.stable = false;
    s.diverged_at = t1;
    s.divergence_reason = divergence_name(d);
    return true;
  }
  return false;
}

/// Largest |angle| of a run so far, rad (R1): kept in locals of the loop, into the tally after it.
struct AngleMaxima {
  double yaw = 0, roll = 0, contact_pitch = 0;
  void add(const MonitoredAngles& a) {
    yaw = std::max(yaw, std::abs(a.contact_yaw));
    roll = std::max(roll, std::abs(a.roll));
    contact_pitch = std::max(contact_pitch, std::abs(a.contact_pitch));
  }
};

}  // namespace loop

/// Runs one simulation. The controller is reset first. Throws std::invalid_argument when the
/// periods are not whole multiples of the time step (the scenario parser checks this first).
template <Plant P>
RunSummary simulate(const P& plant, typename P::State x, Controller& controller, const Mixer& mixer,
                    const SetpointSchedules& sp, DisturbanceSource& disturbance, const LoopConfig& cfg,
                    SampleSink* sink = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  const double h = cfg.time_step;
  const std::int64_t n_ctrl = loop::steps_per_period(controller.period(), h);
  const std::int64_t n_out = cfg.output_period > 0 ? loop::steps_per_period(cfg.output_period, h) : 0;
  const auto n_steps = static_cast<std::int64_t>(std::llround(cfg.duration / h));
  loop::RowWriter<P> rows(sink);
  typename PlantMetricsOf<P>::type metrics{};
  // A plant with a StepCache keeps what its angles() computed of the current state for the next
  // step's first stage (the same bits as recomputing them).
  constexpr bool kCached = requires { typename P::StepCache; };
  StepCacheOf<P> cache{};
  if constexpr (kCached) (void)plant.angles(x, cache);

  RunSummary s;
  controller.reset();
  Command u{};
  Setpoints now{};
  bool saturated = false;
  RunTally tally;  // the statistics (run_statistics.hpp, R1-R4)
  const auto [yaw_before, yaw_after] = sp.contact_yaw.last_change();
  const SettlingBand band = SettlingBand::of(sp.contact_yaw.last_change_time(), yaw_before, yaw_after);
  double last_outside = band.t_change;
  loop::AngleMaxima maxima;  // in locals (registers), into the tally after the loop
  std::int64_t k = 0;
  // Steps until the next controller update and the next row (counters, not k % n: a division
  // per step is a tenth of a rigid step's cost).
  std::int64_t to_update = 0, to_row = 0;
  for (; k < n_steps; ++k) {
    const double t = static_cast<double>(k) * h;
    const bool update = to_update == 0, record = sink && n_out && to_row == 0;
    to_update = update ? n_ctrl - 1 : to_update - 1;
    if (n_out) to_row = to_row == 0 ? n_out - 1 : to_row - 1;
    if (cfg.stop && (k & 1023) == 0 && cfg.stop->load(std::memory_order_relaxed)) {
      s.interrupted = true;
      break;
    }
    if (update) {
      now = sp.at(t);
      if (auto f = loop::update_controller(controller, mixer, t, plant.measure(x), now, u, saturated)) {
        loop::mark_failed(s, std::move(*f));
        break;
      }
      tally.add_update(t, saturated);
    }
    if (update || record) {
      if (std::string bad = loop::force_and_row(plant, x, u, t, update, record, sp, saturated, tally, rows);
          !bad.empty()) {
        loop::mark_failed(s, {std::move(bad), t, plant_label<P>()});
        break;
      }
    }
    const AngularDisturbance w = disturbance.sample();
    if constexpr (kCached) x = plant.step(x, u, w, h, cache);
    else x = plant.step(x, u, w, h);
    const double t1 = static_cast<double>(k + 1) * h;
    metrics.observe(plant, x, t1, h);

    MonitoredAngles a;
    if constexpr (kCached) a = plant.angles(x, cache);
    else a = plant.angles(x);
    maxima.add(a);
    if (band.outside(t1, a.contact_yaw)) last_outside = t1;
    if (loop::ends_after_step(plant, x, a, t1, cfg.divergence_angle, s)) {
      ++k;
      break;
    }
  }
  tally.max_yaw = maxima.yaw;
  tally.max_roll = maxima.roll;
  tally.max_contact_pitch = maxima.contact_pitch;
  tally.last_outside = last_outside;
  s.steps = k;
  s.simulated_time = static_cast<double>(k) * h;
  if (s.stable && !s.interrupted) {
    const bool row_due = sink && n_out && k % n_out == 0;
    loop::end_of_run(plant, x, controller, mixer, sp.at(s.simulated_time), row_due, k % n_ctrl == 0, rows, u,
                     saturated, tally, s);
  }
  finish_statistics(tally, band, s);
  metrics.write(s.plant_metrics);
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace wallpush
