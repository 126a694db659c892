// wallpush/study/records.cpp: classification, runs.csv rows and Wilson intervals.
#include "wallpush/study/records.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "wallpush/output.hpp"

namespace wallpush::study {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The plant's metric with that role; 0 from a plant that reports none.
double plant_metric(const RunSummary& s, OutputRole role) {
  const PlantMetric* m = find_metric(s, role);
  return m ? m->value : 0.0;
}

void opt(std::string& out, const std::optional<double>& v) {
  if (v) append_number(out, *v);
}

/// Splits a CSV line (no quoting in runs.csv).
std::vector<std::string_view> split(const std::string& line) {
  std::vector<std::string_view> f;
  std::size_t a = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',') {
      f.emplace_back(line.data() + a, i - a);
      a = i + 1;
    }
  return f;
}

template <class T>
T parse_num(std::string_view s) {
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) throw std::runtime_error("bad number '" + std::string(s) + "'");
  return v;
}
std::optional<double> parse_opt(std::string_view s) {
  if (s.empty()) return std::nullopt;
  return parse_num<double>(s);
}
}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::held: return "held";
    case Outcome::slipped: return "slipped";
    case Outcome::saturated: return "saturated";
    case Outcome::unstable: return "unstable";
  }
  return "?";
}

RunRecord classify(const RunEvents& e, double saturation_threshold) {
  const RunSummary& s = e.summary;
  RunRecord r;
  r.diverged_at = s.diverged_at;
  r.max_abs_contact_yaw = s.max_abs_contact_yaw;
  r.max_abs_roll = s.max_abs_roll;
  r.max_abs_contact_pitch = s.max_abs_contact_pitch;
  r.settling_time = s.settling_time_contact_yaw;
  r.force_mean = s.force_mean;
  r.force_min = s.force_min;
  r.force_max = s.force_max;
  r.saturation_fraction = s.saturation_fraction;
  r.steps = s.steps;
  r.slip_events = plant_metric(s, OutputRole::slip_events);
  r.max_slip_distance = plant_metric(s, OutputRole::max_slip_distance);
  r.time_slipping = plant_metric(s, OutputRole::time_slipping);
  if (const PlantMetric* d = find_metric(s, OutputRole::first_slip_direction); d && std::isfinite(d->value))
    r.first_slip_direction = d->value;
  r.unstable = !s.stable;
  r.slipped = r.slip_events > 0;
  r.saturated = s.saturation_fraction > saturation_threshold && s.saturated_updates > 0;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Candidates in tie order: saturated, slipped, unstable.
  const double t_sat = r.saturated ? e.first_saturation.value_or(inf) : kNaN;
  const double t_slip = r.slipped ? e.first_slip.value_or(inf) : kNaN;
  const double t_div = r.unstable ? s.diverged_at.value_or(inf) : kNaN;
  double best = kNaN;
  const auto consider = [&](double t, Outcome o) {
    if (std::isnan(t)) return;
    if (std::isnan(best) || t < best) {
      best = t;
      r.outcome = o;
    }
  };
  consider(t_sat, Outcome::saturated);
  consider(t_slip, Outcome::slipped);
  consider(t_div, Outcome::unstable);
  if (!std::isnan(best) && std::isfinite(best)) r.first_event_time = best;
  return r;
}

std::string runs_header(const std::vector<std::string>& axis_keys) {
  std::string h = "point,repeat,seed";
  for (const auto& k : axis_keys) h += "," + k;
  h += ",outcome,first_event_time,unstable,slipped,saturated,diverged_at,max_abs_contact_yaw,max_abs_roll,"
       "max_abs_contact_pitch,settling_time_contact_yaw,force_mean,force_min,force_max,saturation_fraction,steps,"
       "slip_events,max_slip_distance,time_slipping,first_slip_direction\n";
  return h;
}

void append_run_row(std::string& o, const RunRecord& r) {
  o += std::to_string(r.point) + ',' + std::to_string(r.repeat) + ',' + std::to_string(r.seed);
  for (double v : r.values) o += ',', append_number(o, v);
  o += ',';
  o += outcome_name(r.outcome);
  o += ',';
  opt(o, r.first_event_time);
  o += r.unstable ? ",1" : ",0";
  o += r.slipped ? ",1" : ",0";
  o += r.saturated ? ",1," : ",0,";
  opt(o, r.diverged_at);
  for (double v : {r.max_abs_contact_yaw, r.max_abs_roll, r.max_abs_contact_pitch}) o += ',', append_number(o, v);
  o += ',';
  opt(o, r.settling_time);
  for (double v : {r.force_mean, r.force_min, r.force_max, r.saturation_fraction}) o += ',', append_number(o, v);
  o += ',' + std::to_string(r.steps);
  for (double v : {r.slip_events, r.max_slip_distance, r.time_slipping}) o += ',', append_number(o, v);
  o += ',';
  opt(o, r.first_slip_direction);
  o += '\n';
}

RunRecord parse_run_row(const std::string& line, std::size_t n_axes) {
  const auto f = split(line);
  if (f.size() != 22 + n_axes) throw std::runtime_error("a runs row has " + std::to_string(f.size()) + " fields, not " + std::to_string(22 + n_axes));
  RunRecord r;
  std::size_t i = 0;
  r.point = parse_num<std::uint64_t>(f[i++]);
  r.repeat = parse_num<std::uint64_t>(f[i++]);
  r.seed = parse_num<std::uint64_t>(f[i++]);
  for (std::size_t a = 0; a < n_axes; ++a) r.values.push_back(parse_num<double>(f[i++]));
  const std::string_view o = f[i++];
  bool known = false;
  for (Outcome k : {Outcome::held, Outcome::slipped, Outcome::saturated, Outcome::unstable})
    if (o == outcome_name(k)) r.outcome = k, known = true;
  if (!known) throw std::runtime_error("unknown outcome '" + std::string(o) + "'");
  r.first_event_time = parse_opt(f[i++]);
  r.unstable = f[i++] == "1";
  r.slipped = f[i++] == "1";
  r.saturated = f[i++] == "1";
  r.diverged_at = parse_opt(f[i++]);
  r.max_abs_contact_yaw = parse_num<double>(f[i++]);
  r.max_abs_roll = parse_num<double>(f[i++]);
  r.max_abs_contact_pitch = parse_num<double>(f[i++]);
  r.settling_time = parse_opt(f[i++]);
  r.force_mean = parse_num<double>(f[i++]);
  r.force_min = parse_num<double>(f[i++]);
  r.force_max = parse_num<double>(f[i++]);
  r.saturation_fraction = parse_num<double>(f[i++]);
  r.steps = parse_num<std::int64_t>(f[i++]);
  r.slip_events = parse_num<double>(f[i++]);
  r.max_slip_distance = parse_num<double>(f[i++]);
  r.time_slipping = parse_num<double>(f[i++]);
  r.first_slip_direction = parse_opt(f[i++]);
  return r;
}

Interval wilson95(std::int64_t k, std::int64_t n) {
  if (n <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

PointStats aggregate(const std::vector<RunRecord>& runs) {
  PointStats p;
  p.n = static_cast<std::int64_t>(runs.size());
  if (runs.empty()) return p;
  double t_sum = 0, dir_sin = 0, dir_cos = 0;
  std::int64_t t_n = 0, dir_n = 0;
  p.min_force = std::numeric_limits<double>::infinity();
  for (const auto& r : runs) {
    p.held += r.outcome == Outcome::held;
    p.stable += !r.unstable;
    p.slipped += r.slipped;
    p.saturated += r.saturated;
    p.unstable += r.unstable;
    p.first_slipped += r.outcome == Outcome::slipped;
    p.first_saturated += r.outcome == Outcome::saturated;
    p.first_unstable += r.outcome == Outcome::unstable;
    p.mean_max_abs_contact_yaw += r.max_abs_contact_yaw;
    p.max_max_abs_contact_yaw = std::max(p.max_max_abs_contact_yaw, r.max_abs_contact_yaw);
    p.mean_max_abs_roll += r.max_abs_roll;
    p.mean_force += r.force_mean;
    p.min_force = std::min(p.min_force, r.force_min);
    p.mean_saturation_fraction += r.saturation_fraction;
    p.mean_max_slip_distance += r.max_slip_distance;
    p.steps += r.steps;
    if (r.first_event_time) t_sum += *r.first_event_time, ++t_n;
    if (r.first_slip_direction) {
      const double s = std::sin(*r.first_slip_direction), c = std::cos(*r.first_slip_direction);
      dir_sin += s, dir_cos += c, ++dir_n;
      constexpr double kSector = 0.70710678118654752;  // 1/sqrt2: the sectors' edges at +-pi/4
      if (std::abs(c) >= kSector) ++p.first_slips_sideways;
      else if (s < 0) ++p.first_slips_down;
      else ++p.first_slips_up;
    }
  }
  const double n = static_cast<double>(p.n);
  p.mean_max_abs_contact_yaw /= n;
  p.mean_max_abs_roll /= n;
  p.mean_force /= n;
  p.mean_saturation_fraction /= n;
  p.mean_max_slip_distance /= n;
  p.mean_first_event_time = t_n ? t_sum / static_cast<double>(t_n) : kNaN;
  p.mean_first_slip_direction = dir_n ? std::atan2(dir_sin, dir_cos) : kNaN;
  p.first_slip_sin_sum = dir_sin, p.first_slip_cos_sum = dir_cos;
  return p;
}

std::string PointStats::limit() const {
  if (held == n) return "none";
  if (first_saturated >= first_slipped && first_saturated >= first_unstable) return "saturated";
  if (first_slipped >= first_unstable) return "slipped";
  return "unstable";
}

double metric_value(const PointStats& p, Metric m) {
  const double n = p.n > 0 ? static_cast<double>(p.n) : 1.0;
  switch (m) {
    case Metric::p_held: return static_cast<double>(p.held) / n;
    case Metric::p_stable: return static_cast<double>(p.stable) / n;
    case Metric::p_slip: return static_cast<double>(p.slipped) / n;
    case Metric::p_saturated: return static_cast<double>(p.saturated) / n;
    case Metric::p_unstable: return static_cast<double>(p.unstable) / n;
  }
  return 0;
}

}  // namespace wallpush::study
