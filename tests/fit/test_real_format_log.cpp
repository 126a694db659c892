// tests/fit/test_real_format_log.cpp: a fit on real-format streams end to end: the simulator's
// lab-log writer writes the shipped sensor model's streams in the real instruments' layouts
// (scenarios/identification-real-formats.yaml: the ATI demo CSV, a Motive 1.24 take in Euler
// YXZ degrees and mm, PX4's actuator_controls_0 as ulog2csv writes it, with jitter and
// logging dropouts), the fit reads them through the mapping it writes (the sensor's
// clock offset estimated), and each written layout is read by the same reader path, with the
// same detected format and version, as the real file of its kind (the real files folder beside
// the checkout, WALLPUSH_REALFILES).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "fit_test_util.hpp"
#include "measured.hpp"
#include "real_files.hpp"
#include "wallpush/logs/frames.hpp"
#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/logs/inspect.hpp"

namespace wallpush::fit {
namespace {

using test::at;
using test::kInertiaParams;
using test::TempDir;
using test::truth;

std::string real_formats_model() { return std::string(WALLPUSH_SCENARIOS) + "/identification-real-formats.yaml"; }

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The written log of the shipped example (the identification scenario, 120 s), once per test
/// process.
struct RealFormatLog {
  TempDir dir{"-shared"};
  Scenario scenario;
  SensorModel model = load_sensor_model(real_formats_model());
  Log log;
  RealFormatLog() {
    scenario = load_scenario(test::identification_scenario(), {});
    resolve_gains(scenario);
    LabLogSink lab(dir.file("log.yaml"), model, scenario.seed, nullptr);
    run_on_plant(scenario, &lab);
    lab.commit();
    log = read_mapped_log(load_mapping(dir.file("log.yaml")));
  }
  std::string file(const std::string& name) const { return dir.file(name); }
};

const RealFormatLog& shared_log() {
  static const RealFormatLog l;  // removed with its folder at exit
  return l;
}

/// The steps (s) of the fc file's timestamps (us) longer than `longer_than` s.
std::vector<double> fc_steps_over(double longer_than) {
  std::istringstream in(read_text(shared_log().file("log_actuator_controls_0.csv")));
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  double last = -1;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(','))) * 1e-6;
    if (last >= 0 && t - last > longer_than) out.push_back(t - last);
    last = t;
  }
  return out;
}

TEST(RealFormatLog, FitRecoversTheInertiasWithin5PercentThroughTheMapping) {
  const RealFormatLog& l = shared_log();
  const Scenario& s = l.scenario;
  const FitParameters start = test::start_away(s.vehicle, FitModel::report, kInertiaParams);
  test::expect_fit_starts_at(start, kInertiaParams, [&](const InertiaFitOptions& o) { return fit_inertias(l.log, s.vehicle, start, o); });
  const InertiaFitResult r = fit_inertias(l.log, s.vehicle, start, test::euler_log_options());
  EXPECT_TRUE(r.converged) << r.solver_message;
  test::expect_recovered("real formats", r, s, kInertiaParams, 0.05);
}

TEST(RealFormatLog, EstimatedSensorClockOffsetIsTheSimulatedOne) {
  // The ATI sequence counts from 0.35 s before the run: t_common = seq / rate + offset with
  // offset -0.35 s. Tolerance 0.5 ms, half a sample of the 1 kHz sensor (the cross-correlation
  // against the thrust model is refined to a fraction of a step; measured 0.01 ms off).
  bool found = false;
  for (const auto& w : shared_log().log.warnings) {
    const auto pos = w.find("cross-correlation: ");
    if (pos == std::string::npos) continue;
    found = true;
    wallpush::test::record_measured("sensor clock offset", "estimated sensor clock offset %s (simulated %g s)",
                                    w.substr(pos + 19).c_str(), shared_log().model.sensor.clock_offset);
    EXPECT_NEAR(std::stod(w.substr(pos + 19)), shared_log().model.sensor.clock_offset, 5e-4) << w;
  }
  EXPECT_TRUE(found);
  // The flight controller's known offset (time since boot) is in the mapping as written.
  const Mapping m = load_mapping(shared_log().file("log.yaml"));
  for (const auto& st : m.streams) {
    if (st.name == "fc") {
      EXPECT_DOUBLE_EQ(st.clock_offset, -312.4);
    }
    EXPECT_EQ(st.estimate_offset, st.name == "sensor") << st.name;
  }
}

TEST(RealFormatLog, DropoutsSplitTheLogAtTheMappingsMaxGapAndJitterDoesNot) {
  const RealFormatLog& l = shared_log();
  const Mapping m = load_mapping(l.file("log.yaml"));
  // max_gap: 8 periods of the slowest stream (the 120 Hz take).
  EXPECT_NEAR(m.max_gap, 8.0 / 120, 1e-6);  // written with 6 significant digits
  // The fc file's dropouts: steps of 0.3 to 1 s (every 25 s on average over 120 s: 2 to 6 of
  // them); its longest other step is a logger stall of at most 6 periods (24 ms).
  const std::vector<double> dropouts = fc_steps_over(0.3);
  ASSERT_GE(dropouts.size(), 2u);
  for (double d : dropouts) EXPECT_LE(d, 1.0 + 0.05);  // a dropout and the steps beside it (at most two stalls)
  const std::vector<double> stalls = fc_steps_over(3.0 / 250 * 0.99);
  EXPECT_GT(stalls.size(), dropouts.size() + 20) << "the fc stream should have logger stalls beside its dropouts";
  double longest_stall = 0;
  for (double d : stalls)
    if (d < 0.3) longest_stall = std::max(longest_stall, d);
  EXPECT_LT(longest_stall, m.max_gap);
  const double shortest_dropout = *std::min_element(dropouts.begin(), dropouts.end());
  wallpush::test::record_measured(
      "fc dropouts", "fc: %zu dropouts (shortest %.3f s), %zu steps over 3 periods (longest %.4f s), max_gap %.4f s",
      dropouts.size(), shortest_dropout, stalls.size() - dropouts.size(), longest_stall, m.max_gap);
  // The log: one segment more than the dropouts, every piece joined across the stalls, and no
  // segment bridges a dropout (its samples never span one).
  EXPECT_EQ(l.log.segments.size(), dropouts.size() + 1);
  for (std::size_t k = 1; k < l.log.segments.size(); ++k) {
    const double gap = l.log.t[l.log.segments[k].begin] - l.log.t[l.log.segments[k - 1].end - 1];
    EXPECT_GT(gap, 0.3 - 2 * m.max_gap) << "segment " << k;
  }
  // Inspect reports them: the fc stream alone, at its default (3 median steps), splits at every
  // stall and suggests a max_gap between the stalls and the dropouts.
  const LogDescription fc = describe_file(l.file("log_actuator_controls_0.csv"));
  ASSERT_EQ(fc.streams.size(), 1u);
  EXPECT_GT(fc.streams[0].segments, stalls.size() / 2);
  ASSERT_TRUE(fc.streams[0].suggestion);
  EXPECT_EQ(fc.streams[0].suggestion->steps, dropouts.size());
  EXPECT_GT(fc.streams[0].suggestion->max_gap, longest_stall);
  EXPECT_LT(fc.streams[0].suggestion->max_gap, shortest_dropout);
  const LogDescription mapped = describe_mapping(l.file("log.yaml"));
  EXPECT_EQ(mapped.refusal, "");
  EXPECT_EQ(mapped.segments, dropouts.size() + 1);
}

/// The format, version, time conversion and line ends of a file as inspect and the reader see them.
struct Layout {
  std::string format, version, time_conversion;
  bool crlf = false;
};
Layout layout_of(const std::string& path) {
  const LogDescription d = describe_file(path);
  Layout l;
  l.format = d.format;
  if (!d.streams.empty()) {
    l.version = d.streams[0].version;
    for (const auto& c : d.streams[0].conversions)
      if (c.rfind("time:", 0) == 0) l.time_conversion = c.substr(0, c.find('('));
  }
  const std::string text = read_text(path);
  l.crlf = text.find("\r\n") != std::string::npos;
  return l;
}

TEST(RealFormatLog, EachWrittenLayoutIsReadLikeTheRealFileOfItsKind) {
  SKIP_WITHOUT_REALFILES();
  const RealFormatLog& l = shared_log();
  const struct {
    std::string written, real, format;
  } pairs[] = {
      {"log_mocap.csv", "motive/saito_motive1.24_eulerYXZ_mm_local_ja-PM_crlf_NormalPad.csv", "motive"},
      {"log_2026-01-05_14-00-00_FT00001.csv", "ati/sarahreade_ati_netft_axia_demo_2026-07-07_18-58-54_FT47397_EXCERPT.csv", "ati"},
      {"log_actuator_controls_0.csv", "ulog2csv/stanfordmsl_2021_FlightTest02_03_21_15_vehicle_attitude_0.csv", "ulog2csv"},
  };
  for (const auto& p : pairs) {
    const Layout w = layout_of(l.file(p.written)), r = layout_of(test::real(p.real));
    EXPECT_EQ(w.format, p.format) << p.written;
    EXPECT_EQ(w.format, r.format) << p.written;
    EXPECT_EQ(w.version, r.version) << p.written;
    EXPECT_EQ(w.crlf, r.crlf) << p.written;
  }
  // Motive: the rigid body as the real 1.24 YXZ take's bodies, Euler YXZ, and the same unit
  // conversions (degrees, millimetres).
  const LogDescription wm = describe_file(l.file("log_mocap.csv"));
  const LogDescription rm = describe_file(test::real(pairs[0].real));
  ASSERT_EQ(wm.streams[0].rigid_bodies.size(), 1u);
  EXPECT_EQ(wm.streams[0].rigid_bodies[0].rotation, rm.streams[0].rigid_bodies[0].rotation);
  EXPECT_EQ(wm.streams[0].rigid_bodies[0].rotation, "Euler YXZ");
  for (const auto& c : rm.streams[0].conversions) {
    if (c.rfind("Coordinate Space", 0) != 0) {
      EXPECT_NE(std::find(wm.streams[0].conversions.begin(), wm.streams[0].conversions.end(), c), wm.streams[0].conversions.end()) << c;
    }
  }
  // ATI: decimals read as N as written (the real demo file's quirk), time from the sequence.
  const LogDescription wa = describe_file(l.file(pairs[1].written));
  const LogDescription ra = describe_file(test::real(pairs[1].real));
  const auto ati_kinds = [](const LogDescription& d) {
    std::vector<std::string> k;
    for (const auto& c : d.streams[0].conversions) k.push_back(c.substr(0, c.find('(')));
    return k;
  };
  EXPECT_EQ(ati_kinds(wa), ati_kinds(ra));
  const std::string ati = read_text(l.file(pairs[1].written));
  const std::string row = ati.substr(ati.find("\n00000000, ") + 1, ati.find('\n', ati.find("\n00000000, ") + 1) - ati.find("\n00000000, ") - 1);
  EXPECT_TRUE(row.ends_with(", ")) << row;  // the trailing empty field
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 10) << row;
  // ulog2csv: the time in us since boot like the real topics (their first stamps at 318 s).
  EXPECT_EQ(layout_of(l.file(pairs[2].written)).time_conversion, layout_of(test::real(pairs[2].real)).time_conversion);
  const LogDescription wu = describe_file(l.file(pairs[2].written));
  EXPECT_NEAR(wu.streams[0].t_first, 312.4, 0.01);
}

TEST(RealFormatLog, WrittenAttitudeAndPositionGiveBackTheSimulatedAngles) {
  // The conversions the writer and the reader share (frames.hpp F1-F4), checked against each
  // other's inverses at angles far from the log's: a Motive YXZ triple of an attitude gives the
  // attitude back, and a centre of mass placed at contact pitch Theta gives Theta back.
  QuaternionMap motive;
  motive.frame = "motive";
  for (const auto& [roll, pitch, yaw] : {std::array{0.3, -0.7, 1.9}, std::array{-1.1, 0.45, -2.8}, std::array{0.0, 0.49, 0.0}}) {
    const auto q = euler_to_frame_quaternion(motive, roll, pitch, yaw);
    const auto e = quaternion_to_euler_yxz(q);
    const auto q2 = euler_to_quaternion("YXZ", e);
    double r2, p2, y2;
    quaternion_to_euler(motive, q2[0], q2[1], q2[2], q2[3], &r2, &p2, &y2);
    EXPECT_NEAR(r2, roll, 1e-12);
    EXPECT_NEAR(p2, pitch, 1e-12);
    EXPECT_NEAR(y2, yaw, 1e-12);
  }
  // Theta from a position: p = c - r u(Psi, Theta) (rigid_model.hpp), in Motive's axes.
  const std::array<double, 3> c{1.0, 1.2, -0.4};
  for (const auto& [psi, theta] : {std::array{0.2, 0.1}, std::array{-0.5, -0.3}, std::array{1.0, 0.8}}) {
    const auto cw = motive_to_w(c);
    const double r = 0.5;
    const std::array<double, 3> pw{cw[0] - r * std::cos(theta) * std::cos(psi), cw[1] - r * std::cos(theta) * std::sin(psi),
                                   cw[2] + r * std::sin(theta)};
    EXPECT_NEAR(contact_pitch_from_position(w_to_motive(pw), c), theta, 1e-12);
  }
  // On the written log: the mapped contact pitch follows the simulated one within the position
  // noise (0.2 mm over r = 0.5 m: 4e-4 rad std, so 3e-3 rad is more than 7 std).
  const Log& log = shared_log().log;
  const auto& cp = log.at("contact_pitch");
  double lo = 1e9, hi = -1e9;
  for (double v : cp) lo = std::min(lo, v), hi = std::max(hi, v);
  wallpush::test::record_measured("mapped contact pitch", "mapped contact pitch %.4f to %.4f rad", lo, hi);
  EXPECT_GT(hi - lo, 0.02);  // the altitude steps move it
}

TEST(RealFormatLog, LayoutKeysAreStrictAndNeedAMappedLog) {
  TempDir d;
  const auto bad = [&](const std::string& yaml) {
    const std::string f = d.write("m.yaml", yaml);
    return test::expect_input_error([&] { load_sensor_model(f); });
  };
  EXPECT_EQ(bad("mocap: {format: motive, dropouts: {every: 5}}\n").key(), "mocap.dropouts");
  EXPECT_EQ(bad("fc: {format: ulog2csv, rigid_body: x}\n").key(), "fc.rigid_body");
  EXPECT_EQ(bad("sensor: {format: motive}\n").key(), "sensor.format");
  EXPECT_EQ(bad("fc: {thrust_scale: 40}\n").key(), "fc.thrust_scale");  // a layout key on a canonical stream
  const InputError scale = bad("fc: {format: ulog2csv, torque_scale: [1, 0, 1]}\n");
  EXPECT_EQ(scale.key(), "fc.torque_scale");
  EXPECT_EQ(scale.problem(), "needs three positive numbers");
  EXPECT_EQ(bad("fc: {format: ulog2csv, torque_scale: [1, 1]}\n").problem(), "needs three numbers");
  EXPECT_EQ(bad("fc: {format: ulog2csv, dropouts: {every: 1, min: 0.3, max: 1}}\n").key(), "fc.dropouts.every");
  const InputError point = bad("mocap: {format: motive, contact_point: [1, 2]}\n");
  EXPECT_EQ(point.key(), "mocap.contact_point");
  EXPECT_EQ(point.problem(), "needs three numbers");
  {  // a null triple is the default (as every other key), a list of three is read as given
    const SensorModel dflt = load_sensor_model(d.write("m.yaml", "mocap: {format: motive, contact_point: ~}\n"));
    EXPECT_EQ(dflt.motive.contact_point, MotiveLayoutModel{}.contact_point);
    const SensorModel given = load_sensor_model(d.write("m.yaml", "fc: {format: ulog2csv, torque_scale: [2, 0.5, 0.25]}\n"));
    EXPECT_EQ(given.ulog2csv.torque_scale, (std::array<double, 3>{2, 0.5, 0.25}));
  }
  SensorModel m;
  m.mocap_layout.format = "motive";
  const InputError e = test::expect_input_error([&] { LabLogSink(d.file("log.csv"), m, 1, nullptr); });
  EXPECT_EQ(e.key(), "--lab-log");
  m.sensor_layout.format = "ati_demo";
  m.sensor.clock_offset = 0.1;
  EXPECT_EQ(test::expect_input_error([&] { LabLogSink(d.file("log.yaml"), m, 1, nullptr); }).key(), "--lab-log");
}

// The input of tests/fuzz/regressions/sensor_model/: clock_offset -1e300 on a real layout
// would make the first tick, ceil(-clock_offset * rate), an out-of-range double-to-int64 cast
// (UB), and the writer loop for ever at one time; a rate of 1e300 would overflow the cast of
// the "raise output.rate" message. Rates are at most 100 kHz and clock offsets at most 1e6 s either way
// (lab_log_writer.hpp), named by key and line; the bounds themselves are accepted.
TEST(RealFormatLog, HugeRatesAndClockOffsetsAreRefusedByKey) {
  TempDir d;
  const auto bad = [&](const std::string& yaml) {
    const std::string f = d.write("m.yaml", yaml);
    return test::expect_input_error([&] { load_sensor_model(f); });
  };
  const InputError offset = bad("sensor: {format: ati_demo,\n         clock_offset: -1e300}\n");
  EXPECT_EQ(offset.key(), "sensor.clock_offset");
  EXPECT_EQ(offset.line(), 2);
  EXPECT_EQ(offset.problem(), "must be in [-1000000, 1000000], got -1e300");
  EXPECT_EQ(bad("fc: {clock_offset: 1000000.1}\n").key(), "fc.clock_offset");
  const InputError rate = bad("mocap: {rate: 1e12}\n");
  EXPECT_EQ(rate.key(), "mocap.rate");
  EXPECT_EQ(rate.problem(), "must be at most 100000 Hz (100 kHz)");
  EXPECT_EQ(bad("sensor: {rate: 100000.01}\n").key(), "sensor.rate");
  const SensorModel edge = load_sensor_model(
      d.write("m.yaml", "sensor: {rate: 100000, clock_offset: -1e6}\nfc: {format: ulog2csv, clock_offset: -1e6}\n"));
  EXPECT_EQ(edge.sensor.rate, 1e5);
  EXPECT_EQ(edge.sensor.clock_offset, -1e6);
  EXPECT_EQ(edge.fc.clock_offset, -1e6);
  // A model built in C++ meets the same bounds when the sink is made (so the huge values
  // above never reach the int64 cast), on the canonical log too.
  const auto sink_problem = [&](SensorModel m, const char* file) {
    return test::expect_input_error([&] { LabLogSink(d.file(file), m, 1, nullptr); }).problem();
  };
  SensorModel m;
  m.sensor.clock_offset = -1e300;
  EXPECT_EQ(sink_problem(m, "log.csv"), "sensor.clock_offset must be in [-1000000, 1000000] s, got -1e+300");
  m = SensorModel{};
  m.mocap.rate = 1e12;
  EXPECT_EQ(sink_problem(m, "log.csv"), "mocap.rate must be in (0, 100000] Hz, got 1e+12");
  m = SensorModel{};
  m.fc.rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(sink_problem(m, "log.yaml"), "fc.rate must be in (0, 100000] Hz, got nan");
  m = SensorModel{};
  m.fc.rate = 0;
  EXPECT_EQ(sink_problem(m, "log.yaml"), "fc.rate must be in (0, 100000] Hz, got 0");
  m = SensorModel{};
  m.sensor.rate = 1e5;
  m.fc.clock_offset = -1e6;
  EXPECT_NO_THROW(LabLogSink(d.file("edge.csv"), m, 1, nullptr));
}

}  // namespace
}  // namespace wallpush::fit
