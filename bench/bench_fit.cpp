// bench/bench_fit.cpp: `wallpush fit` on a 10-minute lab log at 1 kHz (600,000 rows, 197 MB of
// canonical CSV): reading the CSV plus both fits, single run per iteration. Goal: at most
// 2 s and at most 300 MB. Time is wall time, CPU
// the process's (every thread: Ceres' too). Reports the peak resident memory
// as max_rss_MB. Run with --benchmark_repetitions=5 and quote the minimum and the median,
// because other load on the machine spreads the times.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>

#include "wallpush/fit/fit_report.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"
#include "wallpush/logs/streams.hpp"
#include "wallpush/run.hpp"

namespace {

using namespace wallpush;

/// Writes the 600 s identification log once (the shipped excitation scenario, 1 kHz).
const std::string& log_file() {
  static const std::string path = [] {
    const auto p = std::filesystem::temp_directory_path() / "wallpush-bench-fit-600s.csv";
    Scenario s = load_scenario(WALLPUSH_SCENARIOS "/identification-rigid.yaml", {"duration=600"});
    resolve_gains(s);
    sensors::LabLogSink lab(p, sensors::SensorModel{}, s.seed, nullptr);
    run_rigid(s, &lab);
    lab.commit();
    return p.string();
  }();
  return path;
}

void BM_Fit600kRows(benchmark::State& st) {
  const std::string& file = log_file();
  std::size_t rows = 0;
  fit::InertiaFitOptions euler;  // the log is the simulator's at its default integrator (inertia_fit.hpp D1)
  euler.discretisation = fit::Discretisation::euler;
  for (auto _ : st) {
    const logs::Log log = logs::load_log(file, "");
    const fit::Identification id = fit::identify(log, VehicleParams{}, fit::default_parameters(VehicleParams{}), euler);
    benchmark::DoNotOptimize(id.params[fit::kInertiaRoll].value);
    rows = log.size();
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  st.counters["rows"] = static_cast<double>(rows);
  st.counters["max_rss_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_Fit600kRows)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

/// The CSV reading alone (libcsv and number parsing), for the split of the figure above.
void BM_Read600kRows(benchmark::State& st) {
  const std::string& file = log_file();
  for (auto _ : st) benchmark::DoNotOptimize(logs::load_log(file, "").size());
}
BENCHMARK(BM_Read600kRows)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
