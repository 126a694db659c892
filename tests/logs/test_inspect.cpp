// tests/fit/test_inspect.cpp: `wallpush log inspect` and logs/inspect.hpp.
// On logs the tests write themselves, with rows, rates and gaps put in by construction (the lab
// log writer's three streams, rows then cut out of its files; a canonical CSV; an ATI demo file
// with lost packets): the rows, span, median step, rate, gaps (count, longest, where), segments
// and suggested max_gap follow from what was put in. On the real files (the folder beside the
// checkout, WALLPUSH_REALFILES): what the folder's SOURCES.md says of them. The program: exit
// 2 with one line for a missing file, an unknown --format and a bad mapping; --json carries
// the text's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "fit_test_util.hpp"
#include "real_files.hpp"
#include "wallpush/logs/inspect.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"

namespace wallpush::fit {
namespace {

using test::expect_input_error;
using test::real;
using test::TempDir;

/// The stream of that name (the test fails when there is none).
const StreamDescription& stream(const LogDescription& d, const std::string& name) {
  for (const auto& s : d.streams)
    if (s.name == name) return s;
  ADD_FAILURE() << "no stream " << name;
  static const StreamDescription none;
  return none;
}

bool has_line(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

/// Expects a stream's median step and rate (1 / step), its gap count, its longest step and the
/// time that step starts at (s, within tol).
void expect_timing(const StreamDescription& s, double step, std::size_t gaps, double longest, double at, double tol) {
  EXPECT_NEAR(s.median_step, step, tol) << s.name;
  EXPECT_NEAR(s.rate * step, 1, 1e-6) << s.name;
  EXPECT_NEAR(s.gaps.threshold, 3 * s.median_step, 1e-15) << s.name;  // 3 median steps
  EXPECT_EQ(s.gaps.count, gaps) << s.name;
  EXPECT_NEAR(s.gaps.longest, longest, tol) << s.name;
  EXPECT_NEAR(s.gaps.longest_at, at, tol) << s.name;
}

/// Removes data rows (0-based, after the header line) of a CSV file.
void cut_rows(const std::string& file, const std::set<std::size_t>& rows) {
  const std::vector<std::string> lines = wallpush::test::read_lines(file);
  std::ofstream out(file, std::ios::binary);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (i == 0 || !rows.count(i - 1)) out << lines[i] << "\n";
}

/// The rows [first, first + n) as a set.
std::set<std::size_t> row_range(std::size_t first, std::size_t n, std::set<std::size_t> into = {}) {
  for (std::size_t r = first; r < first + n; ++r) into.insert(r);
  return into;
}

/// A three-stream lab log (lab_log_writer: sensor 1000 Hz, mocap 200 Hz with a clock 0.02 s
/// behind, fc 100 Hz) of 20 s, fed 1 kHz rows, then gaps cut into its files:
///   fc:    10 short gaps of 0.05 s (4 rows cut) starting at t = 1, 2, 3, 4, 6, 7, 10, 11, 12,
///          16 s, and two dropouts: 0.80 s from t = 8 s (79 rows), 0.50 s from t = 14 s (49 rows)
///   mocap: one dropout of 0.305 s (60 rows at 200 Hz) from t = 18 s
/// Returns the mapping's path.
std::string gapped_lab_log(const TempDir& d) {
  SensorModel model;
  model.sensor = {1000, 0};
  model.mocap = {200, 0.02};
  model.fc = {100, 0};
  {
    LabLogSink lab(d.file("lab.yaml"), model, 7, nullptr);
    std::vector<std::string> names{"t"};
    names.insert(names.end(), required_columns().begin(), required_columns().end());
    lab.columns(names);
    std::vector<double> row(names.size(), 0.0);
    for (int i = 0; i <= 20000; ++i) {
      row[0] = i * 0.001;
      for (std::size_t c = 1; c < row.size(); ++c) row[c] = std::sin(row[0] + static_cast<double>(c));
      lab.row(row);
    }
    lab.commit();
  }
  std::set<std::size_t> fc;
  for (int j : {1, 2, 3, 4, 6, 7, 10, 11, 12, 16}) fc = row_range(100 * j + 1, 4, fc);
  fc = row_range(801, 79, fc);
  fc = row_range(1401, 49, fc);
  cut_rows(d.file("lab_fc.csv"), fc);
  cut_rows(d.file("lab_mocap.csv"), row_range(3601, 60));
  return d.file("lab.yaml");
}

TEST(Inspect, MappedLabLogStreamsRatesGapsSegmentsAndTheSuggestedMaxGap) {
  TempDir d;
  const LogDescription log = describe_mapping(gapped_lab_log(d));
  EXPECT_EQ(log.format, "mapping");
  ASSERT_EQ(log.streams.size(), 3u);
  EXPECT_EQ(log.refusal, "");
  const StreamDescription& fc = stream(log, "fc");
  EXPECT_EQ(fc.rows, 2001u - 40 - 79 - 49);
  EXPECT_EQ(fc.samples, fc.rows);
  EXPECT_NEAR(fc.t_first, 0, 1e-12);
  EXPECT_NEAR(fc.t_last, 20, 1e-9);
  EXPECT_NEAR(fc.span, 20, 1e-9);
  expect_timing(fc, 0.01, 12, 0.80, 8.00, 1e-9);
  EXPECT_EQ(fc.segments, 13u);  // every piece is longer than min_segment 0.2 s
  // Alone, the fc stream's steps over its max_gap are 0.80, 0.50 and ten of 0.05 s: the largest
  // ratio falls after the two dropouts; 1.1 x 0.05 s rounded up to 2 digits is 0.055 or 0.056 s
  // (the 0.05 s steps are written in binary fractions of a little over or under 0.05).
  ASSERT_TRUE(fc.suggestion.has_value());
  EXPECT_EQ(fc.suggestion->steps, 2u);
  EXPECT_NEAR(fc.suggestion->shortest, 0.50, 1e-9);
  EXPECT_NEAR(fc.suggestion->longest, 0.80, 1e-9);
  EXPECT_NEAR(fc.suggestion->next, 0.05, 1e-9);
  EXPECT_GE(fc.suggestion->max_gap, 0.055 - 1e-12);
  EXPECT_LE(fc.suggestion->max_gap, 0.056 + 1e-12);
  // mocap: 200 Hz on its own clock 0.02 s behind, the offset applied (the dropout starts at 18 s).
  const StreamDescription& mocap = stream(log, "mocap");
  EXPECT_EQ(mocap.rows, 4001u - 60);
  EXPECT_NEAR(mocap.t_first, 0, 1e-12);
  expect_timing(mocap, 0.005, 1, 0.305, 18.0, 1e-9);
  EXPECT_EQ(mocap.segments, 2u);
  EXPECT_FALSE(mocap.suggestion.has_value());
  EXPECT_TRUE(has_line(mocap.conversions, "clock offset: 0.02 s added"));
  const StreamDescription& sensor = stream(log, "sensor");
  EXPECT_EQ(sensor.rows, 20001u);
  EXPECT_NEAR(sensor.rate, 1000, 1e-6);
  EXPECT_EQ(sensor.gaps.count, 0u);
  EXPECT_EQ(sensor.segments, 1u);
  // Every column is the canonical one of its name, in its unit, time 't' in s.
  for (const auto& s : log.streams) {
    EXPECT_EQ(s.columns[0].key, "time");
    EXPECT_EQ(s.columns[0].canonical, "t");
    for (std::size_t c = 1; c < s.columns.size(); ++c) EXPECT_EQ(s.columns[c].canonical, s.columns[c].key);
  }
  // The fit's log at the mapping's 1000 Hz: split at the 13 gaps of fc and mocap, 14 segments;
  // its suggestion over all streams adds mocap's 0.305 s step to the dropouts (3 steps).
  EXPECT_EQ(log.segments, 14u);
  EXPECT_NEAR(log.rate, 1000, 1e-6);
  EXPECT_NEAR(log.span, 20, 1e-6);
  ASSERT_TRUE(log.suggestion.has_value());
  EXPECT_EQ(log.suggestion->steps, 3u);
  EXPECT_NEAR(log.suggestion->shortest, 0.305, 1e-9);
  EXPECT_GE(log.suggestion->max_gap, 0.055 - 1e-12);
  EXPECT_LE(log.suggestion->max_gap, 0.056 + 1e-12);
  EXPECT_TRUE(has_line(log.warnings, "the log splits into 14 segments; with `max_gap: "));  // the fit's own warning
  // A mapping with that max_gap splits only at the three dropouts: 4 segments.
  std::ifstream in(d.file("lab.yaml"));
  std::stringstream text;
  text << "max_gap: " << log.suggestion->max_gap << "\n" << in.rdbuf();
  const LogDescription joined = describe_mapping(d.write("joined.yaml", text.str()));
  EXPECT_EQ(joined.segments, 4u);
  EXPECT_FALSE(joined.suggestion.has_value());
}

TEST(Inspect, OneStreamFileIsDetectedAndDescribedAsTheFitWouldReadIt) {
  TempDir d;
  gapped_lab_log(d);
  const LogDescription log = describe_file(d.file("lab_fc.csv"));
  EXPECT_EQ(log.format, "csv");
  EXPECT_FALSE(log.fit_log);
  ASSERT_EQ(log.streams.size(), 1u);
  const StreamDescription& fc = log.streams[0];
  EXPECT_EQ(fc.time_column, "time");
  EXPECT_EQ(fc.gaps.count, 12u);
  EXPECT_NEAR(fc.gaps.longest_at, 8.00, 1e-9);
  EXPECT_EQ(fc.segments, 13u);
  ASSERT_TRUE(fc.suggestion.has_value());
  EXPECT_EQ(fc.suggestion->steps, 2u);
  // The mocap file on its own clock: the dropout at 18 - 0.02 s.
  const StreamDescription mocap = describe_file(d.file("lab_mocap.csv")).streams.at(0);
  EXPECT_NEAR(mocap.gaps.longest_at, 17.98, 1e-9);
  EXPECT_NEAR(mocap.t_first, -0.02, 1e-12);
}

TEST(Inspect, CanonicalLogHasTheFitsOwnSegmentsAndColumnUnits) {
  // 600 rows at 100 Hz in three pieces of 300, 200 and 100 rows with steps of 0.5 s (from
  // t = 2.99 s) and 0.2 s (from 5.48 s) between them.
  TempDir d;
  std::ostringstream o;
  o << "t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,"
       "force_lateral,force_vertical,battery\n";
  for (const auto& [t0, n] : {std::pair{0.0, 300}, {3.49, 200}, {5.68, 100}})
    for (int k = 0; k < n; ++k) o << t0 + k * 0.01 << ",0,0.4,0,0,15,0,0,0,7,0,0,16.1\n";
  const LogDescription log = describe_file(d.write("log.csv", o.str()));
  EXPECT_EQ(log.format, "canonical");
  EXPECT_TRUE(log.fit_log);
  const StreamDescription& s = log.streams.at(0);
  EXPECT_EQ(s.rows, 600u);
  EXPECT_NEAR(s.span, 6.67, 1e-9);
  expect_timing(s, 0.01, 2, 0.5, 2.99, 1e-9);
  EXPECT_EQ(s.segments, 3u);
  EXPECT_EQ(log.segments, 3u);
  EXPECT_EQ(log.samples, 600u);
  std::map<std::string, std::string> unit;
  for (const auto& c : s.columns) unit[c.key] = c.unit + "|" + c.canonical;
  EXPECT_EQ(unit["t"], "s|t");
  EXPECT_EQ(unit["roll"], "rad|roll");
  EXPECT_EQ(unit["thrust"], "N|thrust");
  EXPECT_EQ(unit["torque_yaw"], "N m|torque_yaw");
  EXPECT_EQ(unit["battery"], "|");  // not canonical: ignored by the fit
}

TEST(Inspect, AtiIntegerCountsAreDividedAndLostPacketsAreAGapInTheSequenceTime) {
  // 100 packets at an RDT rate of 500 Hz from sequence 1000, 9 lost after 1049: one step of
  // 10 / 500 = 0.02 s from t = 1049 / 500 = 2.098 s; forces in counts of 1e6 per N.
  TempDir d;
  std::ostringstream o;
  o << "RDT Sample Rate: 500\nForce Units: N\nCounts per Unit Force: 1000000\nTorque Units: Nm\n"
       "Counts per Unit Torque: 1000000\nStatus (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz\n";
  for (int k = 0; k < 100; ++k) {
    const int seq = 1000 + k + (k >= 50 ? 9 : 0);
    o << "0x00000000," << seq << "," << seq << ",1000000,-2000000," << 7000000 + k << ",1000,2000,3000\n";
  }
  const LogDescription log = describe_file(d.write("ft.csv", o.str()));
  EXPECT_EQ(log.format, "ati");
  const StreamDescription& s = log.streams.at(0);
  EXPECT_EQ(s.time_column, "sequence");
  EXPECT_EQ(s.rows, 100u);
  EXPECT_NEAR(s.t_first, 2.0, 1e-12);
  expect_timing(s, 0.002, 1, 0.02, 2.098, 1e-12);
  EXPECT_TRUE(has_line(s.conversions, "Fx..Tz: integer counts -> N and N m (divided by the counts per unit force 1e+06"));
  EXPECT_TRUE(has_line(s.warnings, "9 lost packet(s)"));
  for (const auto& c : s.columns) {
    if (c.key == "Fz") {
      EXPECT_EQ(c.unit, "N");
    }
    if (c.key == "Tz") {
      EXPECT_EQ(c.unit, "N m");
    }
    if (c.key == "RDT Sequence") {
      EXPECT_EQ(c.canonical, "t");
    }
  }
}

TEST(Inspect, UnknownFormatAndUnreadableFilesNameWhatWasTried) {
  TempDir d;
  const std::string f = d.write("take.csv", "Format Version,1.24\n\nnot a header\n");
  const InputError e = expect_input_error([&] { describe_file(f); });
  EXPECT_EQ(e.file(), f);
  EXPECT_NE(e.problem().find("(read as format motive, detected: line 1 starts with 'Format Version'"), std::string::npos)
      << e.what();
  const InputError g = expect_input_error([&] { describe_file(f, "ati"); });
  EXPECT_NE(g.problem().find("(read as format ati, --format ati)"), std::string::npos) << g.what();
  const InputError h = expect_input_error([&] { describe_file(f, "xls"); });
  EXPECT_EQ(h.key(), "--format");
  EXPECT_NE(h.problem().find("ulog, motive, ati, ulog2csv, canonical, csv"), std::string::npos) << h.what();
}

TEST(Inspect, AMappingTheFitWouldRefuseIsDescribedWithTheRefusal) {
  // One stream of 50 rows at 100 Hz mapping thrust only: the fit refuses it (no roll), the
  // stream is still described.
  TempDir d;
  std::ostringstream o;
  o << "t,x\n";
  for (int k = 0; k < 50; ++k) o << k * 0.01 << "," << k << "\n";
  d.write("fc.csv", o.str());
  const LogDescription log =
      describe_mapping(d.write("map.yaml", "streams:\n  fc:\n    file: fc.csv\n    columns: {thrust: {column: x, scale: 2}}\n"));
  EXPECT_NE(log.refusal.find("no stream maps the required column 'roll'"), std::string::npos) << log.refusal;
  const StreamDescription& fc = stream(log, "fc");
  EXPECT_EQ(fc.rows, 50u);
  EXPECT_NEAR(fc.median_step, 0.01, 1e-12);
  EXPECT_NEAR(fc.span, 0.49, 1e-12);
  EXPECT_EQ(fc.gaps.count, 0u);
  EXPECT_EQ(fc.segments, 1u);
  ASSERT_EQ(fc.columns.size(), 2u);
  EXPECT_EQ(fc.columns[1].canonical, "thrust");
  EXPECT_EQ(fc.columns[1].scale, 2);
  EXPECT_NE(inspect_text(log).find("x -> thrust = 2 x value + 0 [N]"), std::string::npos) << inspect_text(log);
}

// ---- the real files (SOURCES.md) ----------------------------------------------------------------

TEST(InspectReal, Motive124EulerYxzDegreesMillimetresAndTheTwoRedBodies) {
  SKIP_WITHOUT_REALFILES();
  const LogDescription log = describe_file(real("motive/saito_motive1.24_eulerYXZ_mm_local_ja-PM_crlf_NormalPad.csv"));
  EXPECT_EQ(log.format, "motive");
  const StreamDescription& s = log.streams.at(0);
  EXPECT_EQ(s.version, "1.24");
  EXPECT_EQ(s.rows, 647u);
  EXPECT_EQ(s.columns.size(), 208u);  // 209 columns, the frame number not among them
  EXPECT_NEAR(s.rate, 120, 0.01);  // 1 / 0.008333 s: the times have 6 decimals
  EXPECT_NEAR(s.span, 5.383333, 1e-9);
  EXPECT_EQ(s.gaps.count, 0u);  // frames 0..646 contiguous
  EXPECT_TRUE(has_line(s.conversions, "rotations: Euler angles in the order YXZ (intrinsic; Rotation Type YXZ), degrees -> rad"));
  EXPECT_TRUE(has_line(s.conversions, "lengths: millimetres -> m (Length Units Millimeters)"));
  EXPECT_TRUE(has_line(s.warnings, "Coordinate Space Local"));
  std::vector<const RigidBodyDescription*> red;
  for (const auto& b : s.rigid_bodies) {
    EXPECT_EQ(b.rotation, "Euler YXZ") << b.name;
    if (b.name == "Red_body") red.push_back(&b);
    if (b.name == "small_stone") {
      EXPECT_EQ(b.untracked, 647u);  // exact zeros the whole take
    }
  }
  ASSERT_EQ(red.size(), 2u);
  EXPECT_EQ(red[0]->id, "B65408EF411911F0E78EDBA142A85DBE");
  EXPECT_EQ(red[1]->id, "1D37FD0542B911F0E78EDBA142A85EBE");
  EXPECT_EQ(red[0]->shared_with, std::vector<std::string>{red[1]->id});
  EXPECT_EQ(red[1]->shared_with, std::vector<std::string>{red[0]->id});
  EXPECT_EQ(red[1]->untracked, 0u);
  for (const auto& c : s.columns) {
    if (c.key == "Rigid Body/Red_body/Position/X") {
      EXPECT_EQ(c.unit, "m");
    }
    if (c.key == "Rigid Body/Red_body/Rotation/Y") {
      EXPECT_EQ(c.unit, "rad");
    }
  }
  EXPECT_NE(inspect_text(log).find("'Red_body' ID B65408EF411911F0E78EDBA142A85DBE: Euler YXZ, 647 of 647 frames tracked; "
                                   "name shared with ID 1D37FD0542B911F0E78EDBA142A85EBE"),
            std::string::npos);
}

TEST(InspectReal, Motive122WithoutUnitsSaysTheInferredMillimetresAndTheAxisRowOrder) {
  SKIP_WITHOUT_REALFILES();
  const StreamDescription s = describe_file(real("motive/rbm_motive1.22_euler_mm_2rb_markers.csv")).streams.at(0);
  EXPECT_EQ(s.version, "1.22");
  EXPECT_NEAR(s.rate, 60, 0.01);  // the export rate (captured at 240 Hz), 1 / 0.016667 s
  EXPECT_TRUE(has_line(s.conversions, "millimetres -> m (inferred from the positions: line 1 has no Length Units)"));
  EXPECT_TRUE(has_line(s.conversions, "order XYZ (intrinsic; from the axis row, line 1 has no Rotation Type)"));
  ASSERT_EQ(s.rigid_bodies.size(), 2u);
  EXPECT_EQ(s.rigid_bodies[1].id, "5CDD43C6912211E942374A447B10D786");
}

TEST(InspectReal, Ulog2csvAttitudeDropoutsAndTheSuggestedMaxGap) {
  // SOURCES.md: a 1.02 s gap at t = 2.9 s and 0.3-0.5 s gaps near 17.3, 17.65 and 30.35 s.
  SKIP_WITHOUT_REALFILES();
  const LogDescription log = describe_file(real("ulog2csv/stanfordmsl_2021_FlightTest02_03_21_15_vehicle_attitude_0.csv"));
  EXPECT_EQ(log.format, "ulog2csv");
  const StreamDescription& s = log.streams.at(0);
  EXPECT_EQ(s.time_unit, 1e-6);
  EXPECT_TRUE(has_line(s.conversions, "time: 'timestamp' in us -> s"));
  EXPECT_NEAR(s.median_step, 1.0 / 200, 0.0005);  // about 200 Hz
  EXPECT_NEAR(s.gaps.longest, 1.02, 0.02);
  EXPECT_NEAR(s.gaps.longest_at - s.t_first, 2.9, 0.15);
  EXPECT_GT(s.segments, kSegmentsBeforeHint);
  // The fit's rule on this topic alone: it still splits at the 4 dropouts (0.31 to 1.02 s) and
  // joins the jitter below them.
  ASSERT_TRUE(s.suggestion.has_value());
  EXPECT_EQ(s.suggestion->steps, 4u);
  EXPECT_NEAR(s.suggestion->shortest, 0.31, 0.01);
  EXPECT_NEAR(s.suggestion->longest, 1.02, 0.02);
  EXPECT_GT(s.suggestion->max_gap, s.suggestion->next);
  EXPECT_LT(s.suggestion->max_gap, s.suggestion->shortest);
}

TEST(InspectReal, AtiDemoDecimalsAreNotCountsAndTheTimeIsTheSequence) {
  SKIP_WITHOUT_REALFILES();
  const LogDescription log =
      describe_file(real("ati/sarahreade_ati_netft_axia_demo_2026-07-07_18-58-54_FT47397_EXCERPT.csv"));
  EXPECT_EQ(log.format, "ati");
  const StreamDescription& s = log.streams.at(0);
  EXPECT_EQ(s.rows, 20u);
  EXPECT_NEAR(s.t_first, 6073.59, 1e-9);
  EXPECT_NEAR(s.rate, 100, 1e-6);
  EXPECT_EQ(s.gaps.count, 0u);  // RDT sequence 607359..607378 contiguous
  EXPECT_TRUE(has_line(s.conversions, "Fx..Tz: N and N m as written (cells with decimals are not counts; the counts per "
                                      "unit force 1e+06 and torque 1e+06 not applied)"));
  EXPECT_TRUE(has_line(s.conversions, "time: RDTSequence / RDT Sample Rate (100 Hz) -> s"));
}

TEST(InspectReal, UlogFileIsOneStreamPerTopic) {
  SKIP_WITHOUT_REALFILES();
  const LogDescription log = describe_file(real("ulog2csv/pyulog_test_sample_log_small.ulg"));
  EXPECT_EQ(log.format, "ulog");
  const StreamDescription& att = stream(log, "vehicle_attitude_0");
  EXPECT_EQ(att.version, "1");
  EXPECT_EQ(att.rows, 1298u);
  EXPECT_DOUBLE_EQ(att.t_first, 20.326716);
  EXPECT_DOUBLE_EQ(att.t_last, 26.822868);
  EXPECT_EQ(stream(log, "actuator_outputs_1").rows, 65u);
  EXPECT_EQ(stream(log, "vehicle_angular_velocity_0").rows, 1812u);
}

// ---- the program --------------------------------------------------------------------------------

TEST(LogInspectCli, BadInputIsExitTwoWithOneLine) {
  TempDir d;
  const std::string missing = d.file("missing.csv");
  auto r = wallpush::test::run_cli({"log", "inspect", missing});
  EXPECT_EQ(wallpush::test::refusal_problem(r, missing + ": cannot open the file", d.path() / "none"), "");
  const std::string f = d.write("log.csv", "t,x\n0,1\n0.01,2\n");
  r = wallpush::test::run_cli({"log", "inspect", f, "--format", "xls"});
  EXPECT_EQ(wallpush::test::refusal_problem(r, "'xls' is not a format (ulog, motive", d.path() / "none"), "");
  const std::string map = d.write("map.yaml", "streams:\n  s:\n    file: log.csv\n    colums: {thrust: x}\n");
  r = wallpush::test::run_cli({"log", "inspect", "--map", map});
  EXPECT_EQ(wallpush::test::refusal_problem(r, map + ":4", d.path() / "none"), "");
  r = wallpush::test::run_cli({"log", "inspect", f, "--map", map});
  EXPECT_EQ(wallpush::test::refusal_problem(r, "not both", d.path() / "none"), "");
}

TEST(LogInspectCli, JsonParsesAndCarriesTheTextsNumbers) {
  TempDir d;
  const std::string map = gapped_lab_log(d);
  const auto text = wallpush::test::run_cli({"log", "inspect", "--map", map});
  const auto json = wallpush::test::run_cli({"log", "inspect", "--map", map, "--json"});
  ASSERT_EQ(text.code, 0) << text.err;
  ASSERT_EQ(json.code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["log"]["segments"], 14);
  const nlohmann::json* fc = nullptr;
  for (const auto& s : j["streams"])
    if (s["name"] == "fc") fc = &s;
  ASSERT_NE(fc, nullptr);
  EXPECT_EQ((*fc)["gaps"]["count"], 12);
  // The text states the same numbers, at 6 significant digits.
  const auto six = [](double v) {
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
  };
  const double rate = (*fc)["rate"], longest = (*fc)["gaps"]["longest"], at = (*fc)["gaps"]["longest_at"];
  EXPECT_NE(text.out.find("fit: " + std::to_string(j["log"]["samples"].get<std::size_t>()) + " samples at 1000 Hz over 20 s, 14 segment(s)"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("rate " + six(rate) + " Hz"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("12 step(s) > 3 median steps (0.03 s); longest step " + six(longest) + " s at t = " + six(at) + " s"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("segments    13 (split where a step > max_gap 0.03 s)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("suggested   max_gap: " + six((*fc)["suggestion"]["max_gap"]) + " s would split only at the 2 step(s)"),
            std::string::npos)
      << text.out;
}

}  // namespace
}  // namespace wallpush::fit
