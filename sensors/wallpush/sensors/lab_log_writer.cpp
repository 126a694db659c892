// wallpush/sensors/lab_log_writer.cpp: the synthetic lab-log sink.
#include "wallpush/sensors/lab_log_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <tuple>
#include <limits>
#include <sstream>

#include "wallpush/error.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/logs/yaml_vector.hpp"
#include "wallpush/output_files.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::sensors {

namespace fs = std::filesystem;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Hz and s: the bounds of the header (a stream's clock tick, clock_offset * rate, stays far inside
/// an int64 and its times keep sub-microsecond steps).
constexpr double kMaxStreamRate = 1e5, kMaxClockOffset = 1e6;

/// Which multi-file stream a canonical column belongs to.
const char* stream_of(const std::string& n) {
  if (n.rfind("force_", 0) == 0) return "sensor";
  if (n == "thrust" || n.rfind("torque_", 0) == 0 || n.rfind("setpoint_", 0) == 0) return "fc";
  return "mocap";
}

/// A stream's keys: rate, clock, format, noises, then (layout_keys) its format's own keys.
void read_stream_model(const MapReader& r, const std::string& key, StreamModel* s, StreamLayout* l,
                       const std::vector<std::pair<const char*, double*>>& noises, const std::string& layout,
                       const std::function<void(const MapReader&)>& layout_keys) {
  if (!r.has(key)) {
    r.node(key);
    return;
  }
  const MapReader m = r.map(key);
  s->rate = m.positive("rate", s->rate);
  if (s->rate > kMaxStreamRate) m.fail("rate", "must be at most 100000 Hz (100 kHz)");
  s->clock_offset = m.number("clock_offset", s->clock_offset, -kMaxClockOffset, kMaxClockOffset);
  l->format = m.choice("format", l->format, {"canonical", layout});
  for (const auto& [k, v] : noises) *v = m.number(k, *v, 0, kInf);
  if (l->format != "canonical") layout_keys(m);  // else the layout's keys are unknown keys
  m.finish();
}

/// A layout's three numbers at `key` (`fallback` when absent), each positive when `positive`.
std::array<double, 3> three_numbers(const MapReader& m, const std::string& key, const std::array<double, 3>& fallback,
                                    bool positive) {
  const auto v = logs::optional_vector3(m, key, "needs three numbers");
  if (!v) return fallback;
  for (double x : *v)
    if (positive && !(x > 0)) m.fail(key, "needs three positive numbers");
  return *v;
}
}  // namespace

SensorModel load_sensor_model(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const YamlOrigin origin{path, {}};
  const MapReader r(root, origin, "");
  SensorModel m;
  if (r.has("seed")) m.seed = static_cast<std::uint64_t>(r.integer("seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  else r.node("seed");
  double outlier_fraction = m.outlier_fraction;
  read_stream_model(r, "sensor", &m.sensor, &m.sensor_layout,
                    {{"force_noise", &m.force_noise}, {"outlier_fraction", &outlier_fraction}, {"outlier_size", &m.outlier_size}},
                    "ati_demo", [](const MapReader&) {});
  if (outlier_fraction > 1) r.fail("sensor", "outlier_fraction must be in [0, 1]");
  m.outlier_fraction = outlier_fraction;
  read_stream_model(r, "mocap", &m.mocap, &m.mocap_layout,
                    {{"angle_noise", &m.angle_noise},
                     {"rate_noise", &m.rate_noise},
                     {"position_noise", &m.position_noise},
                     {"slip_velocity_noise", &m.slip_velocity_noise}},
                    "motive", [&](const MapReader& k) {
                      m.motive.rigid_body = k.string("rigid_body", m.motive.rigid_body);
                      if (m.motive.rigid_body.empty() || m.motive.rigid_body.find_first_of(",\"\r\n:") != std::string::npos)
                        k.fail("rigid_body", "needs a name without commas, quotes, colons or line breaks");
                      m.motive.contact_point = three_numbers(k, "contact_point", m.motive.contact_point, false);
                      m.motive.contact_distance = k.positive("contact_distance", m.motive.contact_distance);
                    });
  read_stream_model(r, "fc", &m.fc, &m.fc_layout, {{"command_noise", &m.command_noise}}, "ulog2csv", [&](const MapReader& k) {
    m.ulog2csv.thrust_scale = k.positive("thrust_scale", m.ulog2csv.thrust_scale);
    m.ulog2csv.torque_scale = three_numbers(k, "torque_scale", m.ulog2csv.torque_scale, true);
    m.fc_layout.jitter = k.number("jitter", m.fc_layout.jitter, 0, 0.5);
    m.fc_layout.late_fraction = k.number("late_fraction", m.fc_layout.late_fraction, 0, 0.5);
    if (k.has("dropouts")) {
      const MapReader d = k.map("dropouts");
      m.fc_layout.dropouts.every = d.number("every", m.fc_layout.dropouts.every, 0, kInf);
      m.fc_layout.dropouts.min = d.positive("min", m.fc_layout.dropouts.min);
      m.fc_layout.dropouts.max = d.positive("max", m.fc_layout.dropouts.max);
      if (m.fc_layout.dropouts.max < m.fc_layout.dropouts.min) d.fail("max", "must be at least min");
      if (m.fc_layout.dropouts.every > 0 && m.fc_layout.dropouts.every < 2 * m.fc_layout.dropouts.max)
        d.fail("every", "must be at least twice max (or 0: no dropouts)");
      d.finish();
    } else k.node("dropouts");
  });
  m.estimate_offset = r.boolean("estimate_offset", m.estimate_offset);
  r.finish();
  return m;
}

/// One output file: the input columns it takes, their noise, its rate and clock.
struct LabLogSink::Stream {
  std::string name;
  StreamModel clock;
  std::vector<std::size_t> src;
  std::vector<std::string> names;
  std::vector<double> sigma;
  std::vector<bool> spike;  ///< outliers on this column
  fs::path final_path, tmp_path;
  std::unique_ptr<CsvSink> csv;
  std::int64_t k = 0;       ///< samples written
  std::vector<double> buf;
  // A real layout (lab_log_layouts.hpp) instead of the CSV:
  StreamLayout how;
  std::unique_ptr<LayoutWriter> layout;
  bool hold = false;                 ///< commands: held between the run's rows, not interpolated
  double next = 0;                   ///< s, true time of the next sample
  std::int64_t tick = 0;             ///< the clock's tick of `next` (no jitter)
  double drop_start = kInf, drop_end = kInf;  ///< s, the next dropout
  SampleStream timing;              ///< jitter and dropouts
  std::vector<double> values;
};

LabLogSink::LabLogSink(const std::vector<std::string>& spec, std::uint64_t seed, SampleSink* next) : next_(next) {
  if (spec.empty()) return;
  if (spec.size() > 2) throw InputError("", 0, "--lab-log", "takes FILE and optionally a sensor-model YAML");
  init(spec[0], spec.size() == 2 ? load_sensor_model(spec[1]) : SensorModel{}, seed);
}

LabLogSink::LabLogSink(const fs::path& file, const SensorModel& model, std::uint64_t seed, SampleSink* next)
    : next_(next) {
  init(file, model, seed);
}

void LabLogSink::init(const fs::path& file, const SensorModel& model, std::uint64_t seed) {
  active_ = true;
  file_ = file;
  model_ = model;
  rng_ = SampleStream(model.seed.value_or(seed) ^ 0x9e3779b97f4a7c15ULL);
  std::error_code ec;
  if (fs::exists(file_, ec) && !fs::is_regular_file(file_, ec))
    throw InputError("", 0, "--lab-log", "'" + file_.string() + "' exists and is not a regular file: give a file path");
  const std::string ext = file_.extension().string();
  if (ext != ".csv" && ext != ".yaml" && ext != ".yml")
    throw InputError("", 0, "--lab-log", "FILE must end in .csv (canonical log) or .yaml (mapped multi-file log)");
  multi_ = ext != ".csv";
  const std::tuple<const char*, const StreamModel*, const StreamLayout*> streams[] = {
      {"sensor", &model_.sensor, &model_.sensor_layout}, {"mocap", &model_.mocap, &model_.mocap_layout}, {"fc", &model_.fc, &model_.fc_layout}};
  for (const auto& [name, m, l] : streams) {
    // The loader's bounds (read_stream_model) again, for a model built in C++.
    if (!(m->rate > 0 && m->rate <= kMaxStreamRate))
      throw InputError("", 0, "--lab-log", std::string(name) + ".rate must be in (0, 100000] Hz, got " + wallpush::format_number(m->rate));
    if (!(std::abs(m->clock_offset) <= kMaxClockOffset))
      throw InputError("", 0, "--lab-log", std::string(name) + ".clock_offset must be in [-1000000, 1000000] s, got " +
                                             wallpush::format_number(m->clock_offset));
    if (l->format == "canonical") continue;
    if (!multi_)
      throw InputError("", 0, "--lab-log", std::string(name) + " format " + l->format + " is a real instrument layout: give FILE.yaml (a mapped multi-file log)");
    if (m->clock_offset > 0)
      throw InputError("", 0, "--lab-log", std::string(name) + ".clock_offset must be <= 0 s for format " + l->format +
                                             ": its clock counts from the instrument's start, before the run");
  }
  const double gap = max_gap();
  if (gap > 0 && model_.fc_layout.dropouts.every > 0 && !(model_.fc_layout.dropouts.min > 2 * gap))
    throw InputError("", 0, "--lab-log", "fc.dropouts.min must exceed twice the mapping's max_gap (" + std::to_string(gap) +
                                           " s, 8 periods of the slowest stream) to be told from jitter");
}

double LabLogSink::max_gap() const {
  bool real = false;
  double slowest = 0;
  for (const auto& [m, l] : {std::pair{&model_.sensor, &model_.sensor_layout}, {&model_.mocap, &model_.mocap_layout}, {&model_.fc, &model_.fc_layout}}) {
    real = real || l->format != "canonical";
    slowest = std::max(slowest, 1.0 / m->rate);
  }
  return real ? 8 * slowest : 0.0;
}

LabLogSink::~LabLogSink() {
  std::error_code ec;
  for (auto& s : streams_) {
    if (!s) continue;
    s->csv.reset();
    if (!s->tmp_path.empty()) fs::remove(s->tmp_path, ec);
  }
}

void LabLogSink::open(const std::vector<std::string>& names) {
  const auto sigma_of = [&](const std::string& n) {
    if (n == "roll" || n == "pitch" || n == "contact_yaw" || n == "contact_pitch") return model_.angle_noise;
    if (n.ends_with("_rate")) return model_.rate_noise;
    if (n.rfind("force_", 0) == 0) return model_.force_noise;
    if (n == "thrust" || n.rfind("torque_", 0) == 0) return model_.command_noise;
    switch (role_of(plant_columns_, n)) {
      case OutputRole::tip_lateral: return model_.position_noise;
      case OutputRole::tip_slip_velocity: return model_.slip_velocity_noise;
      default: return 0.0;
    }
  };
  std::string tag = ".";  // (built up in steps: GCC 12's -Wrestrict misreads "." + string)
  tag += std::to_string(::getpid());
  tag += ".tmp";
  const auto make = [&](const std::string& name, const StreamModel& clock, const fs::path& path) {
    auto s = std::make_unique<Stream>();
    s->name = name;
    s->clock = clock;
    if (multi_) s->how = name == "sensor" ? model_.sensor_layout : name == "mocap" ? model_.mocap_layout : model_.fc_layout;
    s->final_path = path;
    s->tmp_path = path;
    s->tmp_path += tag;
    streams_.push_back(std::move(s));
  };
  if (!multi_) make("log", model_.sensor, file_);
  else
    for (const auto& [n, c] : {std::pair{"sensor", model_.sensor}, {"mocap", model_.mocap}, {"fc", model_.fc}})
      make(n, c, file_.parent_path() / (file_.stem().string() + "_" + n + ".csv"));
  for (auto& s : streams_) {
    if (s->how.format == "canonical") continue;
    if (s->how.format == "ati_demo")
      s->layout = ati_demo_layout(file_.stem().string(), s->clock.rate, model_.force_noise, model_.outlier_fraction, model_.outlier_size);
    else if (s->how.format == "motive")
      s->layout = motive_layout(file_.stem().string(), s->clock.rate, model_.motive, model_.angle_noise, model_.position_noise);
    else s->layout = ulog2csv_layout(file_.stem().string(), model_.ulog2csv, model_.command_noise);
    s->hold = s->name == "fc";
    for (const auto& in : s->layout->inputs()) {
      const auto it = std::find(names.begin(), names.end(), in);
      if (it == names.end())
        throw InputError("", 0, "--lab-log", "the run has no column '" + in + "' for the " + s->how.format + " layout of " + s->name);
      s->src.push_back(static_cast<std::size_t>(it - names.begin()));
    }
    s->values.resize(s->src.size());
    keep_prev_ = true;
    s->timing = SampleStream(rng_.bits());
    // The first tick at or after the run's start (t = 0): clock_offset + j / rate.
    s->tick = static_cast<std::int64_t>(std::ceil(-s->clock.clock_offset * s->clock.rate - 1e-9));
    s->next = s->clock.clock_offset + static_cast<double>(s->tick) / s->clock.rate;
    if (s->how.dropouts.every > 0) {
      s->drop_start = s->how.dropouts.every * (0.5 + s->timing.uniform());
      s->drop_end = s->drop_start + s->how.dropouts.min + (s->how.dropouts.max - s->how.dropouts.min) * s->timing.uniform();
    }
  }
  for (std::size_t i = 1; i < names.size(); ++i) {
    if (!logs::is_canonical(names[i])) continue;
    for (auto& s : streams_) {
      if (s->layout) continue;
      if (multi_ && s->name != stream_of(names[i])) continue;
      s->src.push_back(i);
      s->names.push_back(names[i]);
      s->sigma.push_back(sigma_of(names[i]));
      s->spike.push_back(names[i] == "force_normal" || names[i] == "force_lateral");
    }
  }
  for (auto& s : streams_) {
    std::error_code ec;
    if (s->final_path.has_parent_path()) fs::create_directories(s->final_path.parent_path(), ec);
    if (s->layout) continue;
    try {
      s->csv = std::make_unique<CsvSink>(s->tmp_path);
    } catch (const std::runtime_error& e) {
      throw InputError("", 0, "--lab-log", e.what());
    }
    std::vector<std::string> header{multi_ ? "time" : "t"};
    header.insert(header.end(), s->names.begin(), s->names.end());
    s->csv->columns(header);
    s->buf.resize(header.size());
  }
}

void LabLogSink::plant_columns(std::span<const OutputSpec> extra) {
  plant_columns_.assign(extra.begin(), extra.end());
  if (next_) next_->plant_columns(extra);
}

void LabLogSink::columns(const std::vector<std::string>& names) {
  in_names_ = names;
  if (next_) next_->columns(names);
  if (active_) open(names);
}

void LabLogSink::row(std::span<const double> v) {
  if (next_) next_->row(v);
  if (!active_) return;
  const double t = v[0];
  for (auto& s : streams_) {
    const double period = 1.0 / s->clock.rate;
    if (rows_ > 0 && t - last_t_ > period * (1 + 1e-6))
      throw InputError("", 0, "--lab-log",
                       "the run's rows come every " + std::to_string(t - last_t_) + " s, slower than the " + s->name +
                           " stream's " + std::to_string(s->clock.rate) + " Hz: raise output.rate (--set output.rate=" +
                           std::to_string(static_cast<long>(std::ceil(s->clock.rate))) + ")");
    if (s->layout) {
      sample_layout(*s, v);
      continue;
    }
    if (t + 1e-9 * period < static_cast<double>(s->k) * period) continue;
    ++s->k;
    s->buf[0] = t - s->clock.clock_offset;
    // Both draws always happen, so a log with outliers differs from one without only in the spikes.
    const double u_spike = rng_.uniform(), u_sign = rng_.uniform();
    const bool spike = s->name != "mocap" && s->name != "fc" && u_spike < model_.outlier_fraction;
    const double sign = u_sign < 0.5 ? -1.0 : 1.0;
    for (std::size_t c = 0; c < s->src.size(); ++c) {
      double x = v[s->src[c]];
      if (s->sigma[c] > 0) x += s->sigma[c] * rng_.normal();
      if (spike && s->spike[c]) x += sign * model_.outlier_size;
      s->buf[c + 1] = x;
    }
    s->csv->row(s->buf);
  }
  last_t_ = t;
  ++rows_;
  if (keep_prev_) prev_.assign(v.begin(), v.end());
}

void LabLogSink::sample_layout(Stream& s, std::span<const double> v) {
  const double t = v[0], period = 1.0 / s.clock.rate;
  const auto dropped = [&](double tau) {
    while (tau >= s.drop_end) {  // the dropout after the last one
      s.drop_start = s.drop_end + s.how.dropouts.every * (0.5 + s.timing.uniform());
      s.drop_end = s.drop_start + s.how.dropouts.min + (s.how.dropouts.max - s.how.dropouts.min) * s.timing.uniform();
    }
    return tau >= s.drop_start;
  };
  const auto step = [&] {  // the logger's next step: jitter, now and then a stall
    const bool late = s.timing.uniform() < s.how.late_fraction;
    const double u = s.timing.uniform();
    return period * (late ? 3 + 3 * u : 1 + s.how.jitter * (2 * u - 1));
  };
  // Commands (the flight controller's) change at the controller's ticks, and the controller
  // publishes then: a change is logged at its own time and the logger's schedule restarts, so
  // the held commands never lag their log. Measurements are interpolated between the rows.
  bool changed = false;
  if (s.hold && rows_ > 0)
    for (std::size_t c : s.src) changed = changed || v[c] != prev_[c];
  const double until = changed ? t - 1e-6 : t + 1e-9 * period;  // 1 us: the timestamps' resolution
  while (s.next <= until) {
    const double tau = s.next;
    if (!dropped(tau)) {
      const double w = rows_ == 0 || t <= last_t_ ? 1.0 : std::clamp((tau - last_t_) / (t - last_t_), 0.0, 1.0);
      for (std::size_t c = 0; c < s.src.size(); ++c) {
        const double a = rows_ == 0 ? v[s.src[c]] : prev_[s.src[c]], b = v[s.src[c]];
        s.values[c] = s.hold ? (w > 1 - 1e-9 ? b : a) : a + (b - a) * w;
      }
      s.layout->sample(tau - s.clock.clock_offset, s.values, rng_);
    }
    if (s.hold) s.next += step();
    else {
      ++s.tick;
      s.next = s.clock.clock_offset + static_cast<double>(s.tick) / s.clock.rate;
    }
  }
  if (changed) {
    if (!dropped(t)) {
      for (std::size_t c = 0; c < s.src.size(); ++c) s.values[c] = v[s.src[c]];
      s.layout->sample(t - s.clock.clock_offset, s.values, rng_);
    }
    s.next = t + step();
  }
}

void LabLogSink::finish() {
  if (!active_ || finished_) return;
  if (rows_ < 2)
    throw InputError("", 0, "--lab-log", "the run wrote no time-series rows (output.rate is 0?): no lab log written");
  for (auto& s : streams_) {
    if (!s->layout) {
      s->csv->close();
      continue;
    }
    if (s->layout->samples() < 2)
      throw InputError("", 0, "--lab-log", "the " + s->name + " stream (" + s->how.format + ") got fewer than two samples: run longer");
    for (const auto& [name, text] : s->layout->files()) {
      layout_files_.push_back(std::make_unique<OutputFile>(file_.parent_path() / name));
      layout_files_.back()->write(text);
      layout_files_.back()->close();
    }
  }
  if (multi_) {
    // The mapping that reads the three files back (the offsets are the known truth).
    std::ostringstream m;
    m << "# Mapping written by wallpush run --lab-log: three streams at their own rates and clocks.\n";
    m << "rate: " << model_.sensor.rate << "   # Hz, common time base\n";
    if (max_gap() > 0) m << "max_gap: " << max_gap() << "   # s, 8 periods of the slowest stream: logging dropouts split the log, jitter does not\n";
    m << "streams:\n";
    for (auto& s : streams_) {
      if (s->layout) {
        m << "  " << s->name << ":\n";
        if (s->name == "sensor" && model_.estimate_offset) m << "    clock_offset: estimate\n    max_offset: 1   # s\n";
        else m << "    clock_offset: " << s->clock.clock_offset << "   # s\n";
        m << s->layout->mapping();
        continue;
      }
      m << "  " << s->name << ":\n    file: " << s->final_path.filename().string() << "\n    time: {column: time, unit: s}\n";
      if (s->name == "sensor" && model_.estimate_offset) m << "    clock_offset: estimate\n";
      else m << "    clock_offset: " << s->clock.clock_offset << "   # s\n";
      m << "    columns:\n";
      for (const auto& n : s->names) m << "      " << n << ": " << n << "\n";
    }
    mapping_ = std::make_unique<OutputFile>(file_);
    mapping_->write(m.str());
    mapping_->close();
  }
  finished_ = true;
}

void LabLogSink::commit() {
  if (!active_) return;
  finish();
  for (auto& s : streams_) {
    if (s->layout) continue;
    fs::rename(s->tmp_path, s->final_path);
    s->tmp_path.clear();
  }
  for (auto& f : layout_files_) f->commit();
  if (mapping_) mapping_->commit();
}

}  // namespace wallpush::sensors
