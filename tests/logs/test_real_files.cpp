// tests/fit/test_real_files.cpp: the readers on real instrument exports: the files in the real
// files folder beside the checkout (WALLPUSH_REALFILES; never copied into the project; the
// folder's SOURCES.md lists their origin and layout quirks). Each test asserts numbers read
// from its file (rows, first and last time, known cells, attitudes), or the one-line refusal
// of a file that cannot be read.
// Skipped, with a message, when the folder is absent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include "cli_util.hpp"
#include "fit_test_util.hpp"
#include "real_files.hpp"
#include "wallpush/logs/formats/motive.hpp"
#include "wallpush/logs/formats/ulog.hpp"
#include "wallpush/logs/formats/ulog2csv.hpp"
#include "wallpush/logs/streams.hpp"

namespace wallpush::fit {
namespace {

namespace fs = std::filesystem;
using test::expect_input_error;
using test::real;
using test::TempDir;

constexpr double kDeg = std::numbers::pi / 180;

const char* kHmv = "motive/hmv_motive1.21_quat_m_crlf_rbmarkers.csv";
const char* kRbm = "motive/rbm_motive1.22_euler_mm_2rb_markers.csv";
const char* kPad = "motive/saito_motive1.24_eulerYXZ_mm_local_ja-PM_crlf_NormalPad.csv";
const char* kHop = "motive/saito_motive1.24_eulerYXZ_mm_local_ja-PM_crlf_WshipHopping.csv";
const char* kOlin = "motive/olin_legacy_format1.1_rowtyped_crlf.csv";

/// One stream of `file` (absolute) with the YAML lines `spec` (indented four spaces), its
/// mapping in a folder of its own (several may live in one test).
struct OneStream {
  fs::path dir;
  Mapping m;
  OneStream(const std::string& file, const std::string& format, const std::string& spec) {
    static int made = 0;
    dir = fs::temp_directory_path() / ("wallpush-real-" + std::to_string(::getpid()) + "-" + std::to_string(++made));
    fs::create_directories(dir);
    std::ofstream(dir / "map.yaml") << "streams:\n  s:\n    file: " + file + "\n    format: " + format + "\n" + spec;
    m = load_mapping((dir / "map.yaml").string());
  }
  ~OneStream() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  OneStream(const OneStream&) = delete;
  OneStream& operator=(const OneStream&) = delete;
  StreamData read() const { return read_stream(m, m.streams[0]); }
};

/// A column of a RawTable by key (the test fails when it is absent or ambiguous).
const std::vector<double>& col(const detail::RawTable& t, const std::string& key) {
  const int i = detail::find_key(t, key);
  EXPECT_GE(i, 0) << key;
  static const std::vector<double> none;
  return i >= 0 ? t.cols[static_cast<std::size_t>(i)] : none;
}

bool has_note(const std::vector<std::string>& notes, const std::string& part) {
  for (const auto& n : notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

// ---- OptiTrack Motive -------------------------------------------------------------------------

TEST(RealMotive, Format121QuaternionMetresUnlabelledRowsQuotedIdsAndExtraColumns) {
  SKIP_WITHOUT_REALFILES();
  const detail::RawTable t = detail::read_motive(real(kHmv));
  EXPECT_EQ(t.time_key, "Time");  // 1.21 writes "Time", not "Time (Seconds)"
  ASSERT_EQ(t.lines.size(), 250u);
  EXPECT_EQ(t.cols[0].front(), 0.0);
  EXPECT_DOUBLE_EQ(t.cols[0].back(), 2.075);
  ASSERT_EQ(t.bodies.size(), 1u);
  EXPECT_EQ(t.bodies[0].name, "Rigid Body 1");
  EXPECT_EQ(t.bodies[0].id, "CF5107FCB3ED11E565670A50E6808782");  // quoted in the file
  EXPECT_EQ(t.bodies[0].axes, "XYZW");
  // Metres (Length Units): no scaling; the per-body extras with a blank axis cell are columns.
  EXPECT_DOUBLE_EQ(col(t, "Rigid Body 1/Position/X")[0], 0.060002);
  EXPECT_DOUBLE_EQ(col(t, "Rigid Body/CF5107FCB3ED11E565670A50E6808782/Position/Z")[249], 0.076408);
  EXPECT_DOUBLE_EQ(col(t, "Rigid Body 1/Error Per Marker")[0], 0.000004);
  EXPECT_DOUBLE_EQ(col(t, "Rigid Body 1_1/Marker Quality")[0], 0.998795);
  EXPECT_DOUBLE_EQ(col(t, "Rigid Body 1/Rotation/W")[0], -1.0);
  // W = -1: the sign-flipped identity. Rotation vector about -2 (x, y, z) of frame 0's
  // (0.000035, 0.000016, -0.000030) in Motive's axes, i.e. roll -7.0e-5, pitch -6.0e-5, yaw
  // -3.2e-5 rad in wallpush's (x = X, y = -Z, z = Y), by name, by ID and as a quaternion.
  for (const std::string spec : {"    rigid_body: Rigid Body 1\n", "    rigid_body: {id: CF5107FCB3ED11E565670A50E6808782}\n",
                                 "    quaternion: {w: Rigid Body 1/Rotation/W, x: Rigid Body 1/Rotation/X, y: Rigid Body "
                                 "1/Rotation/Y, z: Rigid Body 1/Rotation/Z, frame: motive}\n"}) {
    const StreamData s = OneStream(real(kHmv), "motive", spec).read();
    ASSERT_EQ(s.t.size(), 250u) << spec;
    EXPECT_NEAR(s.t[1], 0.008333, 1e-12);
    ASSERT_EQ(s.names.size(), 3u);
    EXPECT_NEAR(s.values[0][0], -7.0e-5, 3e-6) << spec;
    EXPECT_NEAR(s.values[1][0], -6.0e-5, 3e-6) << spec;
    EXPECT_NEAR(s.values[2][0], -3.2e-5, 3e-6) << spec;
  }
}

TEST(RealMotive, Format122EulerWithoutUnitsOrRotationTypeAndARowOfCommas) {
  SKIP_WITHOUT_REALFILES();
  const detail::RawTable t = detail::read_motive(real(kRbm));
  EXPECT_EQ(t.time_key, "Time (Seconds)");
  ASSERT_EQ(t.lines.size(), 227u);
  EXPECT_EQ(t.cols[0].front(), 0.0);
  EXPECT_DOUBLE_EQ(t.cols[0].back(), 3.766667);
  ASSERT_EQ(t.bodies.size(), 2u);
  EXPECT_EQ(t.bodies[1].name, "RigidBody 02");
  EXPECT_EQ(t.bodies[1].id, "5CDD43C6912211E942374A447B10D786");
  EXPECT_EQ(t.bodies[0].axes, "XYZ");
  // No Length Units: millimetres inferred (positions of ~155) and said; degrees to rad.
  EXPECT_TRUE(has_note(t.notes, "no Length Units: millimetres inferred")) << t.notes.size();
  EXPECT_TRUE(has_note(t.notes, "Euler angles in the order XYZ"));
  EXPECT_NEAR(col(t, "RigidBody 01/Position/X")[0], -0.010650912, 1e-15);
  EXPECT_NEAR(col(t, "RigidBody 02/Position/Z")[0], 0.174712875, 1e-15);
  EXPECT_NEAR(col(t, "RigidBody 01/Rotation/Y")[0], 29.923708 * kDeg, 1e-15);
  // Intrinsic XYZ (the axis row's order) through Motive's Y-up frame.
  const StreamData s = OneStream(real(kRbm), "motive", "    rigid_body: RigidBody 01\n").read();
  ASSERT_EQ(s.t.size(), 227u);
  EXPECT_NEAR(median_step(s.t), 1.0 / 60, 1e-6);  // the export rate (the capture was 240 Hz)
  EXPECT_NEAR(s.values[0][0], -0.0893882060, 1e-8);
  EXPECT_NEAR(s.values[1][0], 0.0111075447, 1e-8);
  EXPECT_NEAR(s.values[2][0], 0.5235801427, 1e-8);
}

TEST(RealMotive, Format124EulerYxzAttitudesPutTheBodysMarkersWhereTheyWereMeasured) {
  // The convention check on measured data: with Coordinate Space Local the rigid-body marker
  // columns hold each marker in its body's frame, the Marker columns where the cameras saw it.
  // The attitude read (Euler YXZ, intrinsic) must carry the first into the second, over a take
  // that turns the body upside down, for 5 of the 6 markers (the 4th sits 17 mm off its model):
  // median miss 2.3 mm, 650 of the 652 checks within 10 mm (two at 13 and 30 mm, mid-flip).
  // Read in another order the same cells miss by a median of 17 mm (XYZ) or 11 mm (ZXY), 471
  // and 353 of the checks beyond 10 mm, up to 146 mm.
  SKIP_WITHOUT_REALFILES();
  const detail::RawTable t = detail::read_motive(real(kHop));
  ASSERT_EQ(t.lines.size(), 666u);
  EXPECT_DOUBLE_EQ(t.cols[0].back(), 5.541667);
  EXPECT_EQ(t.bodies[0].axes, "YXZ");
  EXPECT_TRUE(has_note(t.notes, "Coordinate Space Local"));
  const StreamData s = OneStream(real(kHop), "motive", "    rigid_body: RED_WShip\n").read();
  ASSERT_EQ(s.t.size(), 666u);
  EXPECT_NEAR(s.values[0][0], -0.9353691873, 1e-8);
  EXPECT_NEAR(s.values[1][0], -0.0940956000, 1e-8);
  EXPECT_NEAR(s.values[2][0], -0.0719004213, 1e-8);
  Eigen::Matrix3d A;  // wallpush from Motive axes: x = X, y = -Z, z = Y
  A << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const std::string body = "Rigid Body/RED_WShip/Position/";
  std::vector<double> misses;
  for (std::size_t r = 0; r < 666; r += 5) {
    const Eigen::Matrix3d Rw = (Eigen::AngleAxisd(s.values[2][r], Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(s.values[1][r], Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(s.values[0][r], Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
    const Eigen::Matrix3d Rm = A.transpose() * Rw * A;
    const Eigen::Vector3d p(col(t, body + "X")[r], col(t, body + "Y")[r], col(t, body + "Z")[r]);
    for (const char* m : {"001", "002", "003", "005", "006"}) {
      const std::string local = std::string("Rigid Body Marker/RED_WShip:Marker ") + m + "/Position/";
      const std::string seen = std::string("Marker/RED_WShip:Marker ") + m + "/Position/";
      const Eigen::Vector3d l(col(t, local + "X")[r], col(t, local + "Y")[r], col(t, local + "Z")[r]);
      const Eigen::Vector3d g(col(t, seen + "X")[r], col(t, seen + "Y")[r], col(t, seen + "Z")[r]);
      if (!g.allFinite()) continue;  // occluded
      misses.push_back((p + Rm * l - g).cwiseAbs().maxCoeff());
    }
  }
  ASSERT_EQ(misses.size(), 652u);
  std::sort(misses.begin(), misses.end());
  EXPECT_LT(misses[misses.size() / 2], 0.003);
  EXPECT_GT(misses[misses.size() / 2], 0.001);  // real measurement error, not a copy of the body's pose
  EXPECT_LT(misses[misses.size() - 3], 0.010);  // all but the two mid-flip outliers
}

TEST(RealMotive, Format124SharedNameIsAnErrorListingTheIdsAndAnIdSelectsTheBody) {
  SKIP_WITHOUT_REALFILES();
  // Two rigid bodies named Red_body (cols 101-106 and 143-148).
  OneStream by_name(real(kPad), "motive", "    rigid_body: Red_body\n");
  const InputError e = expect_input_error([&] { by_name.read(); });
  EXPECT_EQ(e.file(), by_name.m.file);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "streams.s.rigid_body");
  const std::string what = e.what();
  EXPECT_NE(what.find("B65408EF411911F0E78EDBA142A85DBE"), std::string::npos) << what;
  EXPECT_NE(what.find("1D37FD0542B911F0E78EDBA142A85EBE"), std::string::npos) << what;
  const StreamData s =
      OneStream(real(kPad), "motive", "    rigid_body: {id: 1D37FD0542B911F0E78EDBA142A85EBE}\n").read();
  ASSERT_EQ(s.t.size(), 647u);
  EXPECT_DOUBLE_EQ(s.t.back(), 5.383333);
  EXPECT_NEAR(s.values[0][0], -0.8710808269, 1e-8);
  EXPECT_NEAR(s.values[1][0], -0.0837994021, 1e-8);
  EXPECT_NEAR(s.values[2][0], -0.0737812207, 1e-8);
  // A column named through the shared name is ambiguous, with the ID keys to choose from; the
  // ID key reads the body's column (mm to m).
  OneStream amb(real(kPad), "motive", "    columns: {ee_y: Red_body/Position/X}\n");
  const InputError ea = expect_input_error([&] { amb.read(); });
  EXPECT_NE(std::string(ea.what()).find("Rigid Body/B65408EF411911F0E78EDBA142A85DBE/Position/X"), std::string::npos)
      << ea.what();
  const StreamData x =
      OneStream(real(kPad), "motive", "    columns: {ee_y: Rigid Body/1D37FD0542B911F0E78EDBA142A85EBE/Position/X}\n").read();
  EXPECT_NEAR(x.values[0][0], -0.126323326, 1e-15);
}

TEST(RealMotive, Format124UntrackedBodyWrittenAsZerosIsDropoutsNotAnAttitude) {
  SKIP_WITHOUT_REALFILES();
  // small_stone is all exact zeros for the whole take: every frame a dropout, so nothing to read.
  OneStream s(real(kPad), "motive", "    rigid_body: small_stone\n");
  const InputError e = expect_input_error([&] { s.read(); });
  EXPECT_EQ(e.file(), real(kPad));
  EXPECT_NE(std::string(e.what()).find("untracked (exact zeros) in 647 of 647 frames"), std::string::npos) << e.what();
  // The same through a quaternion-less column mapping is still the exact zeros the file holds.
  const detail::RawTable t = detail::read_motive(real(kPad));
  EXPECT_EQ(col(t, "Rigid Body/CA440411D8B011EFE78EDBA142A854BE/Rotation/Y")[100], 0.0);
}

TEST(RealMotive, EulerExportMappedAsAQuaternionIsRefusedWithTheWayToMapIt) {
  SKIP_WITHOUT_REALFILES();
  OneStream s(real(kHop), "motive",
              "    quaternion: {w: RED_WShip/Rotation/W, x: RED_WShip/Rotation/X, y: RED_WShip/Rotation/Y, "
              "z: RED_WShip/Rotation/Z, frame: motive}\n");
  const InputError e = expect_input_error([&] { s.read(); });
  EXPECT_NE(std::string(e.what()).find("Euler angles (YXZ)"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("rigid_body: RED_WShip"), std::string::npos) << e.what();
}

TEST(RealMotive, LegacyRowTypedFormat11IsRefusedInOneLine) {
  SKIP_WITHOUT_REALFILES();
  TempDir d;
  d.write("map.yaml", "streams:\n  s:\n    file: " + real(kOlin) + "\n    format: motive\n    rigid_body: Rigid Body 1\n");
  const auto r = wallpush::test::run_cli({"fit", "--map", d.file("map.yaml"), "-o", d.file("out"), "-q"});
  EXPECT_EQ(wallpush::test::refusal_problem(r, real(kOlin) + ":1:", d.path() / "out"), "");
  EXPECT_NE(r.err.find("legacy row-typed Motive export (format 1.1"), std::string::npos) << r.err;
}

// ---- force/torque ------------------------------------------------------------------------------

const char* kAxia = "ati/sarahreade_ati_netft_axia_demo_2026-07-07_18-58-54_FT47397_EXCERPT.csv";
const char* kRros = "ati/rros_ati_netft_pylogger_ft_113_dupts.csv";
const char* kRrosEmpty = "ati/rros_ati_netft_pylogger_ft_156_headeronly.csv";
const char* kNidaq = "ati/navidfeizi_ati_nidaq_Output_badheader_truncated.csv";
const char* kNano = "ati/duyipai_ati_daq_measurement_1row_noheader.txt";
const char* kJr3 = "ati/timbuko_jr3_6axis_Single_Motor_2021_03_15_03_FT.csv";

TEST(RealForceTorque, AtiDemoCsvSeparatorsTrailingFieldHexStatusUnitsAndSequenceTime) {
  SKIP_WITHOUT_REALFILES();
  // Every row ends in ", ": the trailing empty field is not an 11th cell against the header's 10.
  const StreamData s =
      OneStream(real(kAxia), "ati", "    columns: {force_normal: {column: Fz, scale: -1}, force_lateral: Fy, torque_yaw: Tz}\n")
          .read();
  ASSERT_EQ(s.t.size(), 20u);
  // Time from RDTSequence / 100 Hz (607359 .. 607378), not the host clock's repeated ticks.
  EXPECT_NEAR(s.t.front(), 6073.59, 1e-9);
  EXPECT_NEAR(s.t.back(), 6073.78, 1e-9);
  EXPECT_NEAR(median_step(s.t), 0.01, 1e-9);
  // Values as written (N, N m): the counts per unit 1000000 of the metadata is not applied.
  EXPECT_DOUBLE_EQ(s.values[0][0], 17.06591);
  EXPECT_DOUBLE_EQ(s.values[0][19], 17.00284);
  EXPECT_DOUBLE_EQ(s.values[1][0], -17.46591);
  EXPECT_DOUBLE_EQ(s.values[2][19], 0.050218);
  EXPECT_TRUE(has_note(s.warnings, "have decimals, so they are not counts")) << s.warnings.size();
  EXPECT_TRUE(has_note(s.warnings, "time from RDTSequence / RDT Sample Rate (100 Hz)"));
  // Both spellings of the sequence name the column; the status (hex, no "0x") is all zero.
  for (const char* seq : {"RDTSequence", "RDT Sequence"}) {
    const StreamData q = OneStream(real(kAxia), "ati", std::string("    columns: {force_normal: \"") + seq + "\"}\n").read();
    EXPECT_DOUBLE_EQ(q.values[0][19], 607378) << seq;
  }
  const StreamData st = OneStream(real(kAxia), "ati", "    columns: {force_normal: \"Status (hex)\"}\n").read();
  EXPECT_EQ(st.values[0][5], 0.0);
}

TEST(RealForceTorque, PythonLoggerUnitsInNamesCrLfAndADuplicatedRow) {
  SKIP_WITHOUT_REALFILES();
  const StreamData s = OneStream(real(kRros), "csv",
                                 "    time: {column: Time Elapsed (s), unit: s}\n"
                                 "    columns: {force_normal: {column: Fz (N), scale: -1}, torque_yaw: Tz (Nm)}\n")
                           .read();
  ASSERT_EQ(s.t.size(), 5309u);  // 5310 rows, line 1963 repeats line 1962
  EXPECT_DOUBLE_EQ(s.t.front(), 0.005000114440917969);
  EXPECT_DOUBLE_EQ(s.t.back(), 22.134000062942505);
  EXPECT_DOUBLE_EQ(s.values[0][0], 13.097618);
  EXPECT_DOUBLE_EQ(s.values[0].back(), 12.111856);
  EXPECT_DOUBLE_EQ(s.values[1][0], 0.083122);
  EXPECT_TRUE(has_note(s.warnings, "1 duplicated row(s)"));
}

TEST(RealForceTorque, HeaderOnlyShortHeaderAndHeaderlessLogsAreRefusedInOneLineEach) {
  SKIP_WITHOUT_REALFILES();
  TempDir d;
  const auto refusal = [&](const char* file, const std::string& stream) {
    d.write("map.yaml", "streams:\n  s:\n    file: " + real(file) + "\n" + stream);
    return wallpush::test::run_cli({"fit", "--map", d.file("map.yaml"), "-o", d.file("out"), "-q"});
  };
  auto r = refusal(kRrosEmpty, "    time: {column: Time Elapsed (s), unit: s}\n    columns: {force_normal: Fz (N)}\n");
  EXPECT_EQ(wallpush::test::refusal_problem(r, real(kRrosEmpty) + ": the file has no data rows", d.path() / "out"), "");
  // The NI-DAQ writer's header "Fx,Fy,FzTx,Ty,Tz" (a comma missing) over rows of 6 values: the
  // first row says so (the truncated last row is never reached).
  r = refusal(kNidaq, "    time: Fx\n    columns: {force_normal: Fy}\n");
  EXPECT_EQ(wallpush::test::refusal_problem(
                r, real(kNidaq) + ":2: row has 6 cells, the header has 5 names (Fx, Fy, FzTx, Ty, Tz)", d.path() / "out"),
            "");
  // The Nano17 writer's one space-separated row without a header or a final line break: a CSV
  // whose last line has no line break is refused as truncated (it keeps that check).
  r = refusal(kNano, "    time: t\n    columns: {force_normal: Fz}\n");
  EXPECT_EQ(wallpush::test::refusal_problem(r, real(kNano) + ":1: the last line has no line break", d.path() / "out"), "");
}

TEST(RealForceTorque, Jr3UnnamedTimeColumnIsReadAndItsRepeatedZeroTimesRefused) {
  SKIP_WITHOUT_REALFILES();
  // ",fx,fy,...": the unnamed first column is "column 1"; its first three times are all 0.0
  // with different forces, which no reader can order: refused, naming the row.
  OneStream s(real(kJr3), "csv", "    time: {column: column 1, unit: s}\n    columns: {force_normal: fz}\n");
  const InputError e = expect_input_error([&] { s.read(); });
  EXPECT_EQ(e.file(), real(kJr3));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "column 1");
  EXPECT_NE(std::string(e.what()).find("time does not increase"), std::string::npos) << e.what();
  const detail::RawTable t = detail::read_plain(real(kJr3));
  ASSERT_EQ(t.lines.size(), 465u);
  EXPECT_EQ(t.keys[0], "column 1");
  EXPECT_DOUBLE_EQ(t.cols[0].back(), 55.787450537026565);
  EXPECT_DOUBLE_EQ(col(t, "fz")[0], 0.396728515625);
}

// ---- PX4 ulog2csv -------------------------------------------------------------------------------

const char* kStanford = "ulog2csv/stanfordmsl_2021_FlightTest02_03_21_15_";
const char* kInsFusion = "ulog2csv/insfusion_2018_09_26_14_";

TEST(RealUlog2csv, OldLayoutCrLfRatesInTheAttitudeTopicAndFloatSecondFields) {
  SKIP_WITHOUT_REALFILES();
  const std::string att = real(std::string(kInsFusion) + "vehicle_attitude_0.csv");
  const StreamData a = OneStream(att, "ulog2csv",
                                 "    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", frame: frd}\n"
                                 "    columns: {roll_rate: rollspeed}\n")
                           .read();
  ASSERT_EQ(a.t.size(), 3685u);
  EXPECT_DOUBLE_EQ(a.t.front(), 38.428105);  // integer us since boot
  EXPECT_DOUBLE_EQ(a.t.back(), 85.56556);
  EXPECT_NEAR(median_step(a.t), 0.011626, 0.0005);  // the attitude topic's own rate, about 86 Hz
  EXPECT_DOUBLE_EQ(a.values[0][0], -0.000929156);
  // q = (0.999374, -0.00496929, -0.021949, 0.0272891), w first, FRD: ZYX angles of A R A with
  // A = diag(1, -1, -1) (wallpush's FLU: pitch and yaw change sign).
  EXPECT_NEAR(a.values[1][0], -0.0111411249, 1e-9);
  EXPECT_NEAR(a.values[2][0], 0.0436131499, 1e-9);
  EXPECT_NEAR(a.values[3][0], -0.0548418107, 1e-9);
  const StreamData s = OneStream(real(std::string(kInsFusion) + "sensor_combined_0.csv"), "ulog2csv",
                                 "    columns: {force_normal: gyro_integral_dt, force_lateral: magnetometer_timestamp_relative}\n")
                           .read();
  ASSERT_EQ(s.t.size(), 10427u);
  EXPECT_NEAR(median_step(s.t), 0.004, 1e-6);  // 250 Hz
  EXPECT_DOUBLE_EQ(s.values[0][0], 0.004001);  // float seconds in this PX4 generation
  EXPECT_DOUBLE_EQ(s.values[1][0], -4741);     // negative relative timestamps are numbers
}

TEST(RealUlog2csv, NewLayoutIntegerMicrosecondFieldsAndInfTokensInUnusedColumns) {
  SKIP_WITHOUT_REALFILES();
  const StreamData s = OneStream(real(std::string(kStanford) + "sensor_combined_0.csv"), "ulog2csv",
                                 "    columns: {force_normal: {column: gyro_integral_dt, scale: 1e-6}}\n")
                           .read();
  ASSERT_EQ(s.t.size(), 5243u);
  EXPECT_DOUBLE_EQ(s.t.front(), 317.88843);
  EXPECT_DOUBLE_EQ(s.t.back(), 351.695871);
  EXPECT_NEAR(s.values[0][0], 0.005075, 1e-15);  // integer us in this PX4 generation
  // vxy_max, vz_max, hagl_min, hagl_max hold "inf" in every row: unused, they do not matter;
  // mapped, they are refused with the row and column.
  const std::string pos = real(std::string(kStanford) + "vehicle_local_position_0.csv");
  const StreamData p = OneStream(pos, "ulog2csv", "    columns: {ee_y: y}\n").read();
  ASSERT_EQ(p.t.size(), 248u);
  EXPECT_DOUBLE_EQ(p.values[0][0], 0.013152827);
  EXPECT_NEAR(median_step(p.t), 0.1015, 0.001);  // about 10 Hz
  const InputError e = expect_input_error([&] { OneStream(pos, "ulog2csv", "    columns: {ee_y: vxy_max}\n").read(); });
  EXPECT_EQ(e.file(), pos);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "vxy_max");
}

TEST(RealUlog2csv, DropoutsSplitTheFlightIntoManySegmentsAndTheSuggestedMaxGapJoinsThem) {
  // The topics stand in for the canonical columns (this is a
  // hover flight, not a push): what is tested is where the log splits.
  SKIP_WITHOUT_REALFILES();
  const auto mapping = [](const std::string& max_gap) {
    const std::string f = real(kStanford);
    return max_gap + "streams:\n"
           "  att:\n    file: " + f + "vehicle_attitude_0.csv\n    format: ulog2csv\n"
           "    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", frame: frd}\n"
           "  act:\n    file: " + f + "actuator_outputs_0.csv\n    format: ulog2csv\n"
           "    columns: {thrust: \"output[0]\", torque_roll: \"output[1]\", torque_pitch: \"output[2]\", "
           "torque_yaw: \"output[3]\", contact_pitch: {column: \"output[4]\", scale: 0}}\n"
           "  sens:\n    file: " + f + "sensor_combined_0.csv\n    format: ulog2csv\n"
           "    columns: {force_normal: \"accelerometer_m_s2[0]\", force_lateral: \"accelerometer_m_s2[1]\", "
           "force_vertical: \"accelerometer_m_s2[2]\"}\n";
  };
  TempDir d;
  const Log split = read_mapped_log(load_mapping(d.write("map.yaml", mapping(""))));
  EXPECT_GT(split.segments.size(), 20u);
  std::string hint;
  for (const auto& w : split.warnings)
    if (w.find("`max_gap: ") != std::string::npos) hint = w;
  // The 4 dropouts (1.02, 0.49, 0.47, 0.31 s) in each of the 3 topics: 12 steps; the next
  // longest is 0.142 s, so 1.1 times it: 0.16 s.
  EXPECT_NE(hint.find("with `max_gap: 0.16` (s) it would split only at the 12 stream step(s) of 0.31"), std::string::npos)
      << hint;
  const Log joined = read_mapped_log(load_mapping(d.write("map2.yaml", mapping("max_gap: 0.16\n"))));
  EXPECT_GE(joined.segments.size(), 3u);
  EXPECT_LE(joined.segments.size(), 5u);
  EXPECT_GT(joined.size(), 0.9 * split.size());
}

// ---- PX4 raw ULog -------------------------------------------------------------------------------
// No CSV in realfiles comes from the same flight as a .ulg (SOURCES.md), so the values below were
// checked with an independent struct-unpacking script (message counts, first and last timestamps,
// field values), and each topic's columns against the ulog2csv header of the same PX4 generation.

const char* kSmall = "ulog2csv/pyulog_test_sample_log_small.ulg";
const char* kAppended = "ulog2csv/pyulog_test_sample_appended_multiple.ulg";

/// The header of a ulog2csv CSV: its column names.
std::vector<std::string> csv_header(const std::string& name) { return detail::read_plain(real(name)).keys; }

/// A real log's header and identity: ULog version 1, its start time, the appended-data flag and
/// the `ver_hw` and `ver_sw_branch` info values.
void expect_log(const detail::UlogFile& u, std::uint64_t start_us, bool appended, const std::string& hw,
                const std::string& branch) {
  EXPECT_EQ(u.version, 1);
  EXPECT_EQ(u.start_us, start_us);
  EXPECT_EQ(u.appended, appended);
  EXPECT_EQ(u.info.at("sys_name"), "PX4");
  EXPECT_EQ(u.info.at("ver_hw"), hw);
  EXPECT_EQ(u.info.at("ver_sw_branch"), branch);
}

TEST(RealUlog, SmallLogHeaderInfoParametersStringsAndTopics) {
  SKIP_WITHOUT_REALFILES();
  const detail::UlogFile u = detail::read_ulog(real(kSmall));
  expect_log(u, 20309082, false, "CUBEPILOT_CUBEORANGE", "v1.11.2_w_rc_sysid");
  EXPECT_EQ(u.info.at("ver_sw_release"), "17498624");  // a uint32_t info value
  EXPECT_EQ(u.info.size(), 14u);
  EXPECT_EQ(u.formats.size(), 82u);
  EXPECT_EQ(u.topics.size(), 72u);
  EXPECT_EQ(u.parameters.size(), 980u);
  EXPECT_EQ(u.parameters.at("SYS_AUTOSTART"), 13014);            // int32_t
  EXPECT_DOUBLE_EQ(u.parameters.at("MC_ROLLRATE_P"), 0.15f);     // float
  EXPECT_EQ(u.multi_info.at("perf_top_preflight").size(), 1u);
  ASSERT_EQ(u.logged.size(), 3u);
  EXPECT_EQ(u.logged[0].text, "[commander] Takeoff detected");
  EXPECT_EQ(u.logged[0].timestamp_us, 22683736u);
  EXPECT_EQ(u.logged[2].text, "[commander] Disarmed by landing");
  EXPECT_EQ(u.dropouts, 1u);
  EXPECT_NEAR(u.dropout_s, 0.030, 1e-12);
  EXPECT_EQ(u.syncs, 12u);
  EXPECT_TRUE(u.notes.empty());
  const auto* att = u.topic("vehicle_attitude_0");
  ASSERT_NE(att, nullptr);
  EXPECT_EQ(att->samples, 1298u);
  EXPECT_EQ(att->first_us, 20326716u);
  EXPECT_EQ(att->last_us, 26822868u);
  EXPECT_DOUBLE_EQ(att->cols[1].front(), 0.9926282167434692);  // q[0], a float
  EXPECT_DOUBLE_EQ(att->cols[4].back(), 0.01728854700922966);  // q[3]
  const auto* act = u.topic("actuator_outputs_1");  // the second instance
  ASSERT_NE(act, nullptr);
  EXPECT_EQ(act->samples, 65u);
  EXPECT_EQ(act->first_us, 20329151u);
  EXPECT_EQ(act->last_us, 26727607u);
  const auto* out0 = u.topic("actuator_outputs_0");
  ASSERT_NE(out0, nullptr);
  EXPECT_EQ(out0->cols[1].front(), 8);     // noutputs, uint32_t
  EXPECT_EQ(out0->cols[2].front(), 1596);  // output[0]
  EXPECT_EQ(out0->cols[6].back(), 900);    // output[4], disarmed
  const auto* lp = u.topic("vehicle_local_position_0");
  ASSERT_NE(lp, nullptr);
  EXPECT_EQ(lp->samples, 636u);
  EXPECT_TRUE(std::isinf(lp->cols[28].front()));  // vxy_max: the CSVs' "inf" tokens are floats here
  EXPECT_EQ(u.topic("sensor_combined_0")->samples, 1298u);
  EXPECT_EQ(u.topic("vehicle_angular_velocity_0")->samples, 1812u);
}

TEST(RealUlog, TopicsHaveTheColumnsUlog2csvWritesForTheSamePx4Generation) {
  SKIP_WITHOUT_REALFILES();
  const detail::UlogFile small = detail::read_ulog(real(kSmall), {});  // nothing decoded: layouts only
  for (const char* topic : {"vehicle_attitude_0", "vehicle_angular_velocity_0", "actuator_outputs_0",
                            "vehicle_local_position_0", "sensor_combined_0"}) {
    ASSERT_NE(small.topic(topic), nullptr) << topic;
    EXPECT_EQ(small.topic(topic)->columns, csv_header(std::string(kStanford) + topic + ".csv")) << topic;
    EXPECT_TRUE(small.topic(topic)->cols.empty());
  }
  const detail::UlogFile old = detail::read_ulog(real(kAppended), {});
  for (const char* topic : {"vehicle_attitude_0", "sensor_combined_0"})
    EXPECT_EQ(old.topic(topic)->columns, csv_header(std::string(kInsFusion) + topic + ".csv")) << topic;
}

TEST(RealUlog, AppendedDataAtTheFlagBitsOffsetsIsRead) {
  SKIP_WITHOUT_REALFILES();
  const detail::UlogFile u = detail::read_ulog(real(kAppended));
  expect_log(u, 12100461, true, "PX4FMU_V4PRO", "ulog_crash_dump");
  EXPECT_EQ(u.appended_offsets, (std::vector<std::uint64_t>{434369, 451825, 469281}));
  EXPECT_EQ(u.info.at("perf_top_preflight-23"), "");  // a char[0] value
  // The three crash dumps, one per appended segment, each a char[17424].
  ASSERT_EQ(u.multi_info.at("hardfault_plain").size(), 3u);
  for (const auto& dump : u.multi_info.at("hardfault_plain")) EXPECT_EQ(dump.size(), 17424u);
  EXPECT_EQ(u.formats.size(), 110u);
  EXPECT_EQ(u.topics.size(), 44u);
  EXPECT_EQ(u.parameters.size(), 750u);
  const auto* s = u.topic("sensor_combined_0");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->samples, 2373u);
  EXPECT_EQ(s->first_us, 12262822u);
  EXPECT_EQ(s->last_us, 21880422u);
  EXPECT_DOUBLE_EQ(s->cols[4].front(), 0.004f);             // gyro_integral_dt, float s in this generation
  EXPECT_DOUBLE_EQ(s->cols[15].front(), 328.78915405273438); // baro_alt_meter
  EXPECT_EQ(s->cols[10].back(), -775);                       // magnetometer_timestamp_relative, int32_t
  EXPECT_EQ(u.topic("vehicle_attitude_0")->samples, 306u);
  EXPECT_EQ(u.topic("telemetry_status_0")->samples, 0u);  // subscribed, never written
}

TEST(RealUlog, MappingAUlog2csvStreamOntoTheUlogFormatChangesOnlyFileFormatAndTopic) {
  SKIP_WITHOUT_REALFILES();
  const StreamData a = OneStream(real(kSmall), "ulog",
                                 "    topic: vehicle_attitude_0\n"
                                 "    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", frame: frd}\n"
                                 "    columns: {thrust: \"q[0]\"}\n")
                           .read();
  ASSERT_EQ(a.t.size(), 1298u);
  EXPECT_DOUBLE_EQ(a.t.front(), 20.326716);  // timestamp in us, converted to s
  EXPECT_DOUBLE_EQ(a.t.back(), 26.822868);
  EXPECT_DOUBLE_EQ(a.values[0][0], 0.9926282167434692);
  // FRD to FLU keeps the roll: atan2(2 (w x + y z), 1 - 2 (x^2 + y^2)) of the first quaternion.
  EXPECT_NEAR(a.values[1][0], 0.018842751836956682, 1e-9);
  const InputError e = expect_input_error([&] { OneStream(real(kSmall), "ulog", "    topic: vehicle_attitude\n    columns: {thrust: \"q[0]\"}\n").read(); });
  EXPECT_NE(e.problem().find("vehicle_attitude_0"), std::string::npos) << e.what();  // lists the topics
}

}  // namespace
}  // namespace wallpush::fit
