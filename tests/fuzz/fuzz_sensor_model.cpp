// tests/fuzz/fuzz_sensor_model.cpp: libFuzzer target for the sensor-model YAML of
// `wallpush run --lab-log FILE.yaml SENSOR.yaml` (fit/wallpush/sensors/lab_log_writer.hpp
// load_sensor_model), then, for an accepted model, the writer itself: a LabLogSink on
// scratch()/log.yaml (and log.csv when every stream is canonical) fed the rows of a short run
// (the shipped identification-rigid.yaml cut to 1 s, recorded once per process), finish() and no
// commit (the destructor removes the temporary files).
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "fuzz_yaml.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"
#include "wallpush/registry.hpp"

namespace {

using namespace wallpush;

/// A SampleSink that keeps every row, to feed the same run to each input's writer.
struct RecordingSink : SampleSink {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  void columns(const std::vector<std::string>& n) override { names = n; }
  void row(std::span<const double> v) override { rows.emplace_back(v.begin(), v.end()); }
};

/// The 1 s run (1 kHz rows, the rigid plant's columns), simulated on first use.
const RecordingSink& recorded_run() {
  static const RecordingSink run = [] {
    RecordingSink r;
    Scenario s = load_scenario(std::string(WALLPUSH_SCENARIOS) + "/identification-rigid.yaml", {"duration=1"});
    resolve_gains(s);
    run_on_plant(s, &r);
    if (r.rows.size() < 2) fuzz::broken("the recorded run has fewer than two rows");
    return r;
  }();
  return run;
}

/// x is finite and in [lo, hi].
bool in(double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; }

/// The promises of an accepted model (lab_log_writer.hpp's header).
void check_model(const sensors::SensorModel& m) {
  for (const sensors::StreamModel* s : {&m.sensor, &m.mocap, &m.fc}) {
    if (!(std::isfinite(s->rate) && s->rate > 0)) fuzz::broken("a stream rate not positive and finite");
    if (!std::isfinite(s->clock_offset)) fuzz::broken("a clock offset not finite");
  }
  for (double x : {m.force_noise, m.outlier_size, m.angle_noise, m.rate_noise, m.position_noise, m.slip_velocity_noise,
                   m.command_noise})
    if (!(std::isfinite(x) && x >= 0)) fuzz::broken("a noise (or outlier_size) negative or not finite");
  if (!in(m.outlier_fraction, 0, 1)) fuzz::broken("outlier_fraction outside [0, 1]");
  if (m.sensor_layout.format != "canonical" && m.sensor_layout.format != "ati_demo") fuzz::broken("sensor format");
  if (m.mocap_layout.format != "canonical" && m.mocap_layout.format != "motive") fuzz::broken("mocap format");
  if (m.fc_layout.format != "canonical" && m.fc_layout.format != "ulog2csv") fuzz::broken("fc format");
  for (const sensors::StreamLayout* l : {&m.sensor_layout, &m.mocap_layout, &m.fc_layout}) {
    if (!in(l->jitter, 0, 0.5) || !in(l->late_fraction, 0, 0.5)) fuzz::broken("jitter or late_fraction outside [0, 0.5]");
    const sensors::DropoutModel& d = l->dropouts;
    if (!(in(d.every, 0, INFINITY) && std::isfinite(d.min) && d.min > 0 && std::isfinite(d.max) && d.max >= d.min))
      fuzz::broken("dropouts: every < 0, min <= 0 or max < min");
    if (d.every > 0 && d.every < 2 * d.max) fuzz::broken("dropouts: every below twice max");
  }
  if (m.motive.rigid_body.empty() || m.motive.rigid_body.find_first_of(",\"\r\n:") != std::string::npos)
    fuzz::broken("a Motive rigid-body name that is empty or breaks the CSV");
  for (double x : m.motive.contact_point)
    if (!std::isfinite(x)) fuzz::broken("a Motive contact point not finite");
  if (!(std::isfinite(m.motive.contact_distance) && m.motive.contact_distance > 0)) fuzz::broken("contact_distance");
  if (!(std::isfinite(m.ulog2csv.thrust_scale) && m.ulog2csv.thrust_scale > 0)) fuzz::broken("thrust_scale");
  for (double x : m.ulog2csv.torque_scale)
    if (!(std::isfinite(x) && x > 0)) fuzz::broken("a torque scale not positive and finite");
}

/// The writer on the recorded run, up to finish(); an InputError (rates above the run's rows,
/// clock offsets a layout refuses, too few samples) is a clean rejection.
void write_log(const std::string& name, const sensors::SensorModel& m) {
  const RecordingSink& run = recorded_run();
  fuzz::accepts([&] {
    sensors::LabLogSink lab(fuzz::scratch() / name, m, 1, nullptr);
    lab.columns(run.names);
    for (const auto& r : run.rows) lab.row(r);
    lab.finish();
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)recorded_run();  // before the first input: the run is not part of any input's work
  const std::string path = fuzz::write_file("sensor.yaml", data, size);
  sensors::SensorModel m;
  if (!fuzz::accepts([&] { m = sensors::load_sensor_model(path); })) return 0;
  check_model(m);
  write_log("log.yaml", m);
  if (m.sensor_layout.format == "canonical" && m.mocap_layout.format == "canonical" && m.fc_layout.format == "canonical")
    write_log("log.csv", m);
  return 0;
}
