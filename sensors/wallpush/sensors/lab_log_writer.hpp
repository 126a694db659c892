// wallpush/sensors/lab_log_writer.hpp: synthetic lab logs (`wallpush run ... --lab-log FILE`):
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
// deviation of white Gaussian noise per sample. Bounds: every rate in (0, 100000] Hz (100 kHz)
// and every clock_offset in [-1e6, 1e6] s (11.6 days), so a stream's clock tick
// (clock_offset * rate <= 1e11) fits an integer and its times keep steps far below a period; a
// rate above the run's rows (output.rate) is refused by the writer. Outliers: a fraction of
// sensor samples get a spike of +-outlier_size N on force_normal and force_lateral.
//
// Real instrument layouts (lab_log_layouts.hpp; FILE.yaml only), chosen per stream by `format`
// (default `canonical`, the CSV below), with the layout's own keys:
//   sensor: {format: ati_demo, ...}         # ATI demo CSV; the sequence counts from clock 0, so
//                                           # clock_offset <= 0 (the sensor started earlier)
//   mocap:  {format: motive, rigid_body: vehicle, contact_point: [1.0, 1.2, 0.0], contact_distance: 0.5, ...}
//                                           # Motive 1.24, YXZ degrees, mm; contact_point m in
//                                           # Motive's frame (Y up), contact_distance m (the
//                                           # vehicle's r: where the body's origin is written)
//   fc:     {format: ulog2csv, thrust_scale: 40, torque_scale: [1, 1, 0.5], jitter: 0.1,
//            late_fraction: 0.02, dropouts: {every: 20, min: 0.3, max: 1.0}, ...}
//                                           # actuator_controls_0 in N and N m per unit; clock =
//                                           # time since boot, so clock_offset <= 0
//   jitter: each step is period * (1 + U(-jitter, jitter)); late_fraction: the share of steps
//   that are period * U(3, 6) instead (a logger stall); dropouts: the logger writes nothing for
//   U(min, max) s, every * U(0.5, 1.5) s after the previous one ends (s; every 0 = none).
//   A real-layout stream samples at its clock's ticks (clock_offset + j / rate, or the jittered
//   schedule), measurements interpolated linearly between the run's rows; the flight
//   controller's commands are logged at each change (as PX4 publishes them), the jittered
//   schedule restarting after it, and held between changes. The mapping then sets max_gap = 8 periods of the slowest stream (dropouts must be longer than
//   twice that), so jitter and late steps stay inside a segment and dropouts split the log.
//
// FILE ending in .csv: one canonical CSV at the sensor rate (every column from that one clock).
// FILE ending in .yaml: three streams (<stem>_sensor.csv, _mocap.csv, _fc.csv, or the layouts'
// files) at their own rates and clocks (file time = true time - clock_offset) and the mapping
// that reads them back.
// Files are written under temporary names and renamed by commit(): never a half-written log.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/sensors/lab_log_layouts.hpp"
#include "wallpush/output.hpp"
#include "wallpush/simulation.hpp"

namespace wallpush::sensors {

/// Logging dropouts of a stream (s): none when every is 0.
struct DropoutModel {
  double every = 0.0;            ///< s, mean spacing (each gap every * U(0.5, 1.5) after the last)
  double min = 0.3, max = 1.0;   ///< s, length U(min, max)
};

/// One instrument stream of the sensor model.
struct StreamModel {
  double rate = 1000;         ///< Hz, in (0, 100000]
  double clock_offset = 0.0;  ///< s, in [-1e6, 1e6]: the stream's clock reads true time - clock_offset
};

/// How a stream is written: its layout and (ulog2csv) its logger's timing.
struct StreamLayout {
  std::string format = "canonical";  ///< canonical | ati_demo (sensor) | motive (mocap) | ulog2csv (fc)
  double jitter = 0.0;        ///< share of the period, each step period * (1 + U(-jitter, jitter)) (ulog2csv)
  double late_fraction = 0.0; ///< share of steps of period * U(3, 6) (ulog2csv)
  DropoutModel dropouts;      ///< ulog2csv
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
  StreamLayout sensor_layout, mocap_layout, fc_layout;  ///< `format` and timing of each stream
  MotiveLayoutModel motive;           ///< mocap `format: motive`
  Ulog2csvLayoutModel ulog2csv;       ///< fc `format: ulog2csv`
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
  /// Keeps the plant's column roles (the tip's position and slip velocity get their noise by
  /// role) and passes them on.
  void plant_columns(std::span<const OutputSpec> extra) override;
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
  SampleStream rng_;  ///< the sensor model's draws (noise.hpp)
  std::vector<std::unique_ptr<Stream>> streams_;
  std::vector<std::string> in_names_;
  std::vector<OutputSpec> plant_columns_;  ///< the plant's extra columns (plant_columns())
  double last_t_ = -1;
  std::int64_t rows_ = 0;
  bool multi_ = false, finished_ = false;
  std::unique_ptr<OutputFile> mapping_;  ///< the mapping YAML of a multi-file log
  std::vector<std::unique_ptr<OutputFile>> layout_files_;  ///< the real layouts' files
  std::vector<double> prev_;             ///< the run's previous row (the real layouts interpolate and
                                         ///< hold from it; kept only when a stream has one)
  bool keep_prev_ = false;               ///< some stream has a real layout: row() keeps prev_
  double max_gap() const;                ///< s, the mapping's max_gap for real layouts (0: none)
  void sample_layout(Stream& s, std::span<const double> v);
  void init(const std::filesystem::path& file, const SensorModel& model, std::uint64_t seed);
  void open(const std::vector<std::string>& names);
};

}  // namespace wallpush::sensors
