// wallpush/fit/lab_log_writer.hpp: synthetic lab logs (`wallpush run ... --lab-log FILE`):
// a SampleSink decorator that passes every row on and writes what the lab's instruments would
// have recorded, so a fit can be checked against known truth.
//
// Sensor model (all optional, in a YAML given as the second value of --lab-log):
//   seed: 7                  # noise engine seed (default: the run's seed)
//   sensor: {rate: 1000, clock_offset: 0, force_noise: 0.05, outlier_fraction: 0, outlier_size: 20}
//   mocap:  {rate: 200, clock_offset: 0, angle_noise: 0.002, rate_noise: 0.01, position_noise: 5e-4,
//            slip_velocity_noise: 0.002}
//   fc:     {rate: 100, clock_offset: 0, command_noise: 0}
//   estimate_offset: false   # write `clock_offset: estimate` for the sensor stream in the mapping
// Units: Hz, s, N (forces, thrust), N m (torques), rad, rad/s, m, m/s; noise is the standard
// deviation of white Gaussian noise per sample. Outliers: a fraction of sensor samples get a
// spike of +-outlier_size N on force_normal and force_lateral.
//
// FILE ending in .csv: one canonical CSV at the sensor rate (every column from that one clock).
// FILE ending in .yaml: three CSVs (<stem>_sensor.csv, _mocap.csv, _fc.csv) at their own rates
// and clocks (file time = true time - clock_offset) and the mapping that reads them back.
// Files are written under temporary names and renamed by commit(): never a half-written log.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "wallpush/output.hpp"
#include "wallpush/simulation.hpp"

namespace wallpush::fit {

/// One instrument stream of the sensor model.
struct StreamModel {
  double rate = 1000;         ///< Hz
  double clock_offset = 0.0;  ///< s: the stream's clock reads true time - clock_offset
};

/// The instruments' noise, rates and clocks.
struct SensorModel {
  StreamModel sensor{1000, 0}, mocap{200, 0}, fc{100, 0};
  double force_noise = 0.05;          ///< N (force/torque sensor)
  double outlier_fraction = 0.0;      ///< share of sensor samples with a spike
  double outlier_size = 20.0;         ///< N
  double angle_noise = 0.002;         ///< rad (motion capture, about 0.1 deg)
  double rate_noise = 0.01;           ///< rad/s (gyro)
  double position_noise = 5e-4;       ///< m (ee_y)
  double slip_velocity_noise = 2e-3;  ///< m/s
  double command_noise = 0.0;         ///< N, N m (logged commands are exact by default)
  bool estimate_offset = false;       ///< mapping says `clock_offset: estimate` for the sensor
  std::optional<std::uint64_t> seed;  ///< noise seed (default: the run's)
};

/// Reads a sensor-model YAML (strict; unknown keys rejected).
SensorModel load_sensor_model(const std::string& path);

/// The decorator. Inactive (a pass-through) when constructed with an empty spec.
class LabLogSink : public SampleSink {
 public:
  /// spec: {} (inactive), {FILE} or {FILE, SENSOR.yaml}; seed: the run's seed; next: the sink
  /// rows are passed on to (may be null).
  LabLogSink(const std::vector<std::string>& spec, std::uint64_t seed, SampleSink* next);
  LabLogSink(const std::filesystem::path& file, const SensorModel& model, std::uint64_t seed, SampleSink* next);
  ~LabLogSink() override;

  /// The sink to give the simulation: this when active, else `next`.
  SampleSink* wrap() { return active_ ? this : next_; }
  void columns(const std::vector<std::string>& names) override;
  void row(std::span<const double> values) override;
  /// Closes the files and writes the mapping, all still under temporary names (no-op when
  /// inactive). Throws InputError (key --lab-log) when the run gave no rows or too few for the
  /// streams' rates, std::runtime_error when a write failed (e.g. disk full).
  void finish();
  /// finish() if not done, then renames the files into place. Destroyed without commit(), the
  /// sink removes its temporary files.
  void commit();

 private:
  struct Stream;
  bool active_ = false;
  std::filesystem::path file_;
  SensorModel model_;
  SampleSink* next_ = nullptr;
  std::mt19937_64 rng_;
  std::vector<std::unique_ptr<Stream>> streams_;
  std::vector<std::string> in_names_;
  double last_t_ = -1;
  std::int64_t rows_ = 0;
  bool multi_ = false, finished_ = false;
  std::unique_ptr<OutputFile> mapping_;  ///< the mapping YAML of a multi-file log
  void init(const std::filesystem::path& file, const SensorModel& model, std::uint64_t seed);
  void open(const std::vector<std::string>& names);
};

}  // namespace wallpush::fit
