// wallpush/fit/lab_log_writer.cpp: the synthetic lab-log sink.
#include "wallpush/fit/lab_log_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "wallpush/error.hpp"
#include "wallpush/fit/log.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::fit {

namespace fs = std::filesystem;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Which multi-file stream a canonical column belongs to.
const char* stream_of(const std::string& n) {
  if (n.rfind("force_", 0) == 0) return "sensor";
  if (n == "thrust" || n.rfind("torque_", 0) == 0 || n.rfind("setpoint_", 0) == 0) return "fc";
  return "mocap";
}

void read_stream_model(const MapReader& r, const std::string& key, StreamModel* s,
                       const std::vector<std::pair<const char*, double*>>& noises) {
  if (!r.has(key)) {
    r.node(key);
    return;
  }
  const MapReader m = r.map(key);
  s->rate = m.positive("rate", s->rate);
  s->clock_offset = m.number("clock_offset", s->clock_offset, -kInf, kInf);
  for (const auto& [k, v] : noises) *v = m.number(k, *v, 0, kInf);
  m.finish();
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
  read_stream_model(r, "sensor", &m.sensor,
                    {{"force_noise", &m.force_noise}, {"outlier_fraction", &outlier_fraction}, {"outlier_size", &m.outlier_size}});
  if (outlier_fraction > 1) r.fail("sensor", "outlier_fraction must be in [0, 1]");
  m.outlier_fraction = outlier_fraction;
  read_stream_model(r, "mocap", &m.mocap,
                    {{"angle_noise", &m.angle_noise},
                     {"rate_noise", &m.rate_noise},
                     {"position_noise", &m.position_noise},
                     {"slip_velocity_noise", &m.slip_velocity_noise}});
  read_stream_model(r, "fc", &m.fc, {{"command_noise", &m.command_noise}});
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
  rng_.seed(model.seed.value_or(seed) ^ 0x9e3779b97f4a7c15ULL);
  std::error_code ec;
  if (fs::exists(file_, ec) && !fs::is_regular_file(file_, ec))
    throw InputError("", 0, "--lab-log", "'" + file_.string() + "' exists and is not a regular file: give a file path");
  const std::string ext = file_.extension().string();
  if (ext != ".csv" && ext != ".yaml" && ext != ".yml")
    throw InputError("", 0, "--lab-log", "FILE must end in .csv (canonical log) or .yaml (mapped multi-file log)");
  multi_ = ext != ".csv";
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
    if (n == "ee_y") return model_.position_noise;
    if (n == "ee_slip_velocity") return model_.slip_velocity_noise;
    return 0.0;
  };
  const std::string tag = "." + std::to_string(::getpid()) + ".tmp";
  const auto make = [&](const std::string& name, const StreamModel& clock, const fs::path& path) {
    auto s = std::make_unique<Stream>();
    s->name = name;
    s->clock = clock;
    s->final_path = path;
    s->tmp_path = path;
    s->tmp_path += tag;
    streams_.push_back(std::move(s));
  };
  if (!multi_) make("log", model_.sensor, file_);
  else
    for (const auto& [n, c] : {std::pair{"sensor", model_.sensor}, {"mocap", model_.mocap}, {"fc", model_.fc}})
      make(n, c, file_.parent_path() / (file_.stem().string() + "_" + n + ".csv"));
  for (std::size_t i = 1; i < names.size(); ++i) {
    if (!is_canonical(names[i])) continue;
    for (auto& s : streams_) {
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

void LabLogSink::columns(const std::vector<std::string>& names) {
  in_names_ = names;
  if (next_) next_->columns(names);
  if (active_) open(names);
}

void LabLogSink::row(std::span<const double> v) {
  if (next_) next_->row(v);
  if (!active_) return;
  const double t = v[0];
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (auto& s : streams_) {
    const double period = 1.0 / s->clock.rate;
    if (rows_ > 0 && t - last_t_ > period * (1 + 1e-6))
      throw InputError("", 0, "--lab-log",
                       "the run's rows come every " + std::to_string(t - last_t_) + " s, slower than the " + s->name +
                           " stream's " + std::to_string(s->clock.rate) + " Hz: raise output.rate (--set output.rate=" +
                           std::to_string(static_cast<long>(std::ceil(s->clock.rate))) + ")");
    if (t + 1e-9 * period < static_cast<double>(s->k) * period) continue;
    ++s->k;
    s->buf[0] = t - s->clock.clock_offset;
    // Both draws always happen, so a log with outliers differs from one without only in the spikes.
    const double u_spike = u01(rng_), u_sign = u01(rng_);
    const bool spike = s->name != "mocap" && s->name != "fc" && u_spike < model_.outlier_fraction;
    const double sign = u_sign < 0.5 ? -1.0 : 1.0;
    for (std::size_t c = 0; c < s->src.size(); ++c) {
      double x = v[s->src[c]];
      if (s->sigma[c] > 0) x += s->sigma[c] * n01(rng_);
      if (spike && s->spike[c]) x += sign * model_.outlier_size;
      s->buf[c + 1] = x;
    }
    s->csv->row(s->buf);
  }
  last_t_ = t;
  ++rows_;
}

void LabLogSink::finish() {
  if (!active_ || finished_) return;
  if (rows_ < 2)
    throw InputError("", 0, "--lab-log", "the run wrote no time-series rows (output.rate is 0?): no lab log written");
  for (auto& s : streams_) s->csv->close();
  if (multi_) {
    // The mapping that reads the three files back (the offsets are the known truth).
    std::ostringstream m;
    m << "# Mapping written by wallpush run --lab-log: three streams at their own rates and clocks.\n";
    m << "rate: " << model_.sensor.rate << "   # Hz, common time base\nstreams:\n";
    for (auto& s : streams_) {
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
    fs::rename(s->tmp_path, s->final_path);
    s->tmp_path.clear();
  }
  if (mapping_) mapping_->commit();
}

}  // namespace wallpush::fit
