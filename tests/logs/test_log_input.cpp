// tests/fit/test_log_input.cpp: the canonical CSV, the mapping, the instrument formats (built
// from their documented layouts, see shared notes lab-formats.md), resampling, gaps, clock
// offsets and the bad-log errors (file, row, column).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "fit_test_util.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/logs/streams.hpp"

namespace wallpush::fit {
namespace {

using test::expect_input_error;
using test::TempDir;

const char* kHeader =
    "t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,"
    "force_lateral,force_vertical,battery\n";

std::string canonical_rows(int n, double dt, double t0 = 0) {
  std::ostringstream o;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * dt;
    o << t << "," << 0.01 * std::sin(t) << ",0.48," << 0.1 * std::cos(t) << ",0,15.5,0.01,0,0.02,7.2,0.1,0,16.1\n";
  }
  return o.str();
}

TEST(CanonicalLog, ReadsColumnsListsIgnoredAndSplitsAtGaps) {
  TempDir d;
  const std::string f = d.write("log.csv", kHeader + canonical_rows(100, 0.01) + canonical_rows(100, 0.01, 5.0));
  const Log log = read_canonical_log(f);
  EXPECT_EQ(log.size(), 200u);
  ASSERT_EQ(log.segments.size(), 2u);
  EXPECT_EQ(log.segments[0].end, 100u);
  EXPECT_EQ(log.segments[1].begin, 100u);
  ASSERT_EQ(log.ignored.size(), 1u);
  EXPECT_EQ(log.ignored[0], "battery");
  EXPECT_NEAR(log.at("pitch")[3], 0.48, 1e-12);
  EXPECT_FALSE(log.has("roll_rate"));
}

TEST(CanonicalLog, MissingRequiredColumnNamesFileAndColumn) {
  TempDir d;
  const std::string f = d.write("log.csv", "t,roll,pitch,contact_yaw,contact_pitch,thrust\n0,0,0,0,0,1\n");
  const InputError e = expect_input_error([&] { read_canonical_log(f); });
  EXPECT_EQ(e.file(), f);
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "torque_roll");
}

TEST(CanonicalLog, NonMonotonicTimeNamesTheRow) {
  TempDir d;
  std::string rows = canonical_rows(10, 0.01);
  rows += "0.05,0,0.48,0,0,15.5,0,0,0,7,0,0,16\n";  // row 12 of the file (line 1 is the header)
  const std::string f = d.write("log.csv", kHeader + rows);
  const InputError e = expect_input_error([&] { read_canonical_log(f); });
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "t");
}

TEST(CanonicalLog, NanRowNamesTheRowAndColumn) {
  TempDir d;
  std::string rows = canonical_rows(5, 0.01);
  rows += "0.05,0,nan,0,0,15.5,0,0,0,7,0,0,16\n";
  rows += "0.06,0,0.48,0,0,,0,0,0,7,0,0,16\n";
  const std::string f = d.write("log.csv", kHeader + rows);
  const InputError e = expect_input_error([&] { read_canonical_log(f); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "pitch");
}

TEST(CanonicalLog, EmptyFileAndHeaderOnly) {
  TempDir d;
  const std::string f = d.write("empty.csv", "");
  EXPECT_NE(std::string(expect_input_error([&] { read_canonical_log(f); }).what()).find("empty"), std::string::npos);
  const std::string g = d.write("header.csv", kHeader);
  EXPECT_EQ(expect_input_error([&] { read_canonical_log(g); }).file(), g);
  EXPECT_EQ(expect_input_error([&] { read_canonical_log(d.file("absent.csv")); }).file(), d.file("absent.csv"));
}

TEST(CanonicalLog, QuotedCellsAndCrLfLineEnds) {
  TempDir d;
  std::string text = "\"t\",roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,"
                     "force_normal,force_lateral,force_vertical,\"note, with comma\"\r\n";
  for (int k = 0; k < 60; ++k) text += std::to_string(k * 0.01) + ",0,0.4,0,0,15,0,0,0,7,0,0,\"a,b\"\r\n";
  const Log log = read_canonical_log(d.write("crlf.csv", text));
  EXPECT_EQ(log.size(), 60u);
  EXPECT_EQ(log.ignored.at(0), "note, with comma");
}

// ---- instrument formats ---------------------------------------------------------------------

/// An ATI demo-software export (rows 1-6 metadata, row 7 header, counts per unit), at 1 kHz.
/// Sequence numbers 201-205 are missing (lost packets); row with sequence 50 has a fault status.
std::string ati_file(double counts_force, double counts_torque) {
  std::ostringstream o;
  o << "Start Time,03/29/2023 06:23:40 PM\n"
    << "RDT Sample Rate,1000\n"
    << "Force Units,N\n"
    << "Counts per Unit Force," << counts_force << "\n"
    << "Torque Units,N-m\n"
    << "Counts per Unit Torque," << counts_torque << "\n"
    << "Status (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz,Time\n";
  for (int seq = 1; seq <= 600; ++seq) {
    if (seq > 200 && seq <= 205) continue;
    const double t = seq / 1000.0;
    const double fz = -(7.0 + std::sin(2 * std::numbers::pi * t));  // sensor z points out of the wall
    o << (seq == 50 ? "0x00020000" : "0x00000000") << "," << seq << "," << 1000 + seq << "," << std::llround(0.5 * counts_force)
      << "," << std::llround(0.1 * counts_force) << "," << std::llround(fz * counts_force) << ",0,0,"
      << std::llround(0.01 * counts_torque) << ",06:23:40." << seq << "\n";
  }
  return o.str();
}

TEST(Formats, AtiCountsStatusAndLostPackets) {
  TempDir d;
  d.write("ft.csv", ati_file(1000000, 1000000));
  const std::string map = d.write("map.yaml", R"(rate: 1000
min_segment: 0.05
streams:
  sensor:
    file: ft.csv
    format: ati
    columns:
      force_normal: {column: Fz, scale: -1}
      force_lateral: Fy
      force_vertical: Fx
)");
  const Mapping m = load_mapping(map);
  const StreamData s = read_stream(m, m.streams[0]);
  EXPECT_EQ(s.t.size(), 594u);  // 600 - 5 lost - 1 fault
  EXPECT_NEAR(s.values[0][0], 7.0 + std::sin(2 * std::numbers::pi * 0.001), 1e-6);
  EXPECT_NEAR(s.values[1][0], 0.1, 1e-6);
  EXPECT_NEAR(s.t[0], 0.001, 1e-12);
  bool lost = false, fault = false;
  for (const auto& w : s.warnings) {
    lost = lost || w.find("5 lost packet") != std::string::npos;
    fault = fault || w.find("non-zero status") != std::string::npos;
  }
  EXPECT_TRUE(lost);
  EXPECT_TRUE(fault);
}

/// A Motive export (Format Version 1.23 layout): rigid body "Box" (quaternion, position in mm)
/// with one marker; the same marker name appears as a rigid-body marker and a plain marker.
std::string motive_file(double roll, double pitch, double yaw, int occluded_from, int occluded_to) {
  std::ostringstream o;
  o << "Format Version,1.23,Take Name,push_03,Capture Frame Rate,120.000000,Export Frame Rate,120.000000,"
    << "Capture Start Time,2023-03-29 06.23.40.520 \xe4\xb8\x8b\xe5\x8d\x88,Capture Start Frame,87471,Total Frames in Take,240,"
    << "Total Exported Frames,240,Rotation Type,Quaternion,Length Units,Millimeters,Coordinate Space,Global\n"
    << "\n"
    << ",Type,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body Marker,Rigid Body Marker,Rigid Body Marker,Marker,Marker,Marker\n"
    << ",Name,Box,Box,Box,Box,Box,Box,Box,Box:Marker1,Box:Marker1,Box:Marker1,Box:Marker1,Box:Marker1,Box:Marker1\n"
    << ",ID,1,1,1,1,1,1,1,\"1\",\"1\",\"1\",9A1F,9A1F,9A1F\n"
    << ",,Rotation,Rotation,Rotation,Rotation,Position,Position,Position,Position,Position,Position,Position,Position,Position\n"
    << "Frame,Time (Seconds),X,Y,Z,W,X,Y,Z,X,Y,Z,X,Y,Z\n";
  // Body attitude in W (z up): R = Rz(yaw) Ry(pitch) Rx(roll); in Motive coordinates (Y up):
  // x_m = x, y_m = z, z_m = -y.
  const auto q = [&] {
    const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2),
                 cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
    const double w = cr * cp * cy + sr * sp * sy, x = sr * cp * cy - cr * sp * sy, y = cr * sp * cy + sr * cp * sy,
                 z = cr * cp * sy - sr * sp * cy;
    return std::array<double, 4>{w, x, z, -y};  // vector part mapped like coordinates
  }();
  double t = 0;
  for (int f = 0; f < 240; ++f) {
    o << f << "," << t;
    if (f >= occluded_from && f < occluded_to) o << ",,,,,,,,,,,,,";
    else
      o << "," << q[1] << "," << q[2] << "," << q[3] << "," << q[0] << ",-500.0,100.0,20.0,-480,120,22,-480,120,22";
    o << "\n";
    t += (f % 2 == 0) ? 0.008 : 0.009;  // 120 Hz rounded to ms
  }
  return o.str();
}

TEST(Formats, MotiveHeaderRowsOcclusionsAndYUp) {
  TempDir d;
  d.write("take.csv", motive_file(0.05, 0.3, -0.2, 100, 110));
  const std::string map = d.write("map.yaml", R"(min_segment: 0.1
streams:
  mocap:
    file: take.csv
    format: motive
    quaternion: {w: Box/Rotation/W, x: Box/Rotation/X, y: Box/Rotation/Y, z: Box/Rotation/Z, frame: motive}
    columns:
      ee_y: {column: "Rigid Body/Box/Position/Z", scale: -1}
)");
  const Mapping m = load_mapping(map);
  const StreamData s = read_stream(m, m.streams[0]);
  EXPECT_EQ(s.t.size(), 230u);
  ASSERT_EQ(s.names.size(), 4u);  // ee_y, roll, pitch, contact_yaw
  EXPECT_NEAR(s.values[0][0], -0.020, 1e-12);  // mm -> m, Motive z = -y
  EXPECT_NEAR(s.values[1][0], 0.05, 1e-5);  // the file holds 6 significant digits
  EXPECT_NEAR(s.values[2][0], 0.3, 1e-5);
  EXPECT_NEAR(s.values[3][0], -0.2, 1e-5);
  // "Box:Marker1/Position/X" exists twice (rigid-body marker and marker): ambiguous without type.
  const std::string amb = d.write("amb.yaml", R"(streams:
  mocap:
    file: take.csv
    format: motive
    columns:
      ee_y: "Box:Marker1/Position/X"
)");
  const Mapping ma = load_mapping(amb);
  const InputError e = expect_input_error([&] { read_stream(ma, ma.streams[0]); });
  EXPECT_NE(std::string(e.what()).find("ambiguous"), std::string::npos);
  // The occlusion is a dropout: the stream splits there (not interpolated across).
  EXPECT_EQ(split_at_gaps(s.t, s.max_gap, 10, nullptr).size(), 2u);
}

TEST(Formats, Ulog2csvTimestampInMicrosecondsAndFrdQuaternion) {
  TempDir d;
  std::ostringstream o;
  o << "timestamp,rollspeed,q[0],q[1],q[2],q[3],delta_q_reset[0]\n";
  // NED/FRD: a pitch of +0.2 rad (nose up) is pitch -0.2 rad in wallpush's FLU convention.
  for (int k = 0; k < 300; ++k)
    o << 1000000 + k * 4000 << ",0," << std::cos(0.1) << ",0," << std::sin(0.1) << ",0,0\n";
  d.write("log_vehicle_attitude_0.csv", o.str());
  const std::string map = d.write("map.yaml", R"(streams:
  att:
    file: log_vehicle_attitude_0.csv
    format: ulog2csv
    quaternion: {w: "q[0]", x: "q[1]", y: "q[2]", z: "q[3]", frame: frd}
)");
  const Mapping m = load_mapping(map);
  const StreamData s = read_stream(m, m.streams[0]);
  EXPECT_NEAR(s.t[1] - s.t[0], 0.004, 1e-12);
  EXPECT_NEAR(s.t[0], 1.0, 1e-12);
  EXPECT_NEAR(s.values[1][5], -0.2, 1e-9);
  EXPECT_NEAR(s.values[0][5], 0.0, 1e-9);
}

/// ATI rows with one cell replaced (hexadecimal cells must be InputErrors, never std::stoull's
/// std::invalid_argument / std::out_of_range past the InputError contract, and "0x1g" is not 1).
std::string ati_rows_with(int row, int col, const std::string& cell) {
  std::ostringstream o;
  o << "RDT Sample Rate,1000\nStatus (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz,Time\n";
  for (int seq = 1; seq <= 5; ++seq) {
    std::vector<std::string> c{"0x00000000", std::to_string(seq), std::to_string(seq), "0", "0", "-7", "0", "0", "0", "0"};
    if (seq == row) c[static_cast<std::size_t>(col)] = cell;
    for (std::size_t i = 0; i < c.size(); ++i) o << (i ? "," : "") << c[i];
    o << "\n";
  }
  return o.str();
}

TEST(Formats, AtiHexadecimalCellsAreWholeWordsOfAtMost64Bits) {
  TempDir d;
  const std::string map = d.write("map.yaml", "streams:\n  ft:\n    file: ft.csv\n    format: ati\n"
                                              "    columns: {force_normal: {column: Fz, scale: -1}}\n");
  const Mapping m = load_mapping(map);
  const auto error_for = [&](int row, int col, const std::string& cell) {
    d.write("ft.csv", ati_rows_with(row, col, cell));
    return expect_input_error([&] { read_stream(m, m.streams[0]); });
  };
  // A status word that is not a number is an error (not a sensor fault), naming its row.
  for (const char* bad : {"0xZZ", "0x", "0x1g", "0xFFFFFFFFFFFFFFFFF"}) {
    const InputError e = error_for(3, 0, bad);
    EXPECT_EQ(e.file(), d.file("ft.csv")) << bad;
    EXPECT_EQ(e.line(), 5) << bad;  // line 1 metadata, line 2 header, row 3 on line 5
    EXPECT_EQ(e.key(), "Status (hex)") << bad;
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  // A mapped column holding a word beyond 64 bits or with trailing garbage.
  for (const char* bad : {"0xFFFFFFFFFFFFFFFFFFFF", "0x10q"}) {
    const InputError e = error_for(2, 5, bad);
    EXPECT_EQ(e.line(), 4) << bad;
    EXPECT_EQ(e.key(), "Fz") << bad;
  }
  // Well-formed words are numbers; a non-zero status is a fault, left out with a warning.
  d.write("ft.csv", ati_rows_with(2, 5, "0xA"));
  StreamData s = read_stream(m, m.streams[0]);
  ASSERT_EQ(s.t.size(), 5u);
  EXPECT_DOUBLE_EQ(s.values[0][1], -10.0);
  d.write("ft.csv", ati_rows_with(2, 0, "0X00020000"));
  s = read_stream(m, m.streams[0]);
  EXPECT_EQ(s.t.size(), 4u);
}

TEST(Formats, AtiSequenceJumpBeyondAnyIntegerIsCountedNotCast) {
  // A gap in RDT Sequence beyond size_t is counted, never cast (UBSan float-cast-overflow).
  TempDir d;
  d.write("ft.csv", "RDT Sample Rate,1000\nStatus (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz,Time\n"
                    "0x0,1,1,0,0,-7,0,0,0,0\n0x0,2,2,0,0,-7,0,0,0,0\n0x0,1e69,3,0,0,-7,0,0,0,0\n");
  const std::string map = d.write("map.yaml", "streams:\n  ft:\n    file: ft.csv\n    format: ati\n"
                                              "    columns: {force_normal: {column: Fz, scale: -1}}\n");
  const Mapping m = load_mapping(map);
  const StreamData s = read_stream(m, m.streams[0]);
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0], "1e+69 lost packet(s) (gaps in RDT Sequence)");
  EXPECT_EQ(s.warnings[1], "time from RDT Sequence / RDT Sample Rate (1000 Hz); the host-clock Time column is not used");
}

TEST(Formats, HeaderRowsWithoutDataAreAnInputError) {
  // With counts per unit (ATI) or millimetres (Motive) and no data row, the unit conversion
  // must not index columns that were never created (UBSan).
  TempDir d;
  d.write("ft.csv", "Counts per Unit Force,1000\nStatus (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz,Time\n");
  d.write("take.csv", "Format Version,1.23,Length Units,Millimeters\n\n,Type,Rigid Body\n,Name,Box\n,,Position\n"
                      "Frame,Time (Seconds),X\n");
  const std::string map = d.write("map.yaml", "streams:\n  ft:\n    file: ft.csv\n    format: ati\n"
                                              "    columns: {force_normal: Fz}\n"
                                              "  mocap:\n    file: take.csv\n    format: motive\n"
                                              "    columns: {ee_y: Box/Position/X}\n");
  const Mapping m = load_mapping(map);
  for (const auto& s : m.streams) {
    const InputError e = expect_input_error([&] { read_stream(m, s); });
    EXPECT_EQ(e.file(), s.file);
    EXPECT_NE(std::string(e.what()).find("no data rows"), std::string::npos) << e.what();
  }
}

TEST(Formats, ScaledValuesThatOverflowAndZeroQuaternionsAreErrors) {
  // "thrust: {column: q[0], scale: 10}" on a cell of 1e308 would put an infinity into the
  // stream (to be dropped later without a word): an error. So is a zero quaternion (not the
  // identity); components of 1e200 must not overflow the norm (which would read as the identity).
  TempDir d;
  const std::string map = d.write("map.yaml", "streams:\n  att:\n    file: att.csv\n    format: ulog2csv\n"
                                              "    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", frame: frd}\n"
                                              "    columns: {thrust: {column: \"q[0]\", scale: 10}}\n");
  const Mapping m = load_mapping(map);
  const auto rows = [](const std::string& third) {
    std::ostringstream o;
    o << "timestamp,q[0],q[1],q[2],q[3]\n";
    for (int k = 0; k < 4; ++k) o << 1000 + 4000 * k << "," << (k == 2 ? third : "0.995004165278,0,0.099833416647,0") << "\n";
    return o.str();
  };
  d.write("att.csv", rows("1e308,0,0,0"));
  InputError e = expect_input_error([&] { read_stream(m, m.streams[0]); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "q[0]");
  EXPECT_NE(std::string(e.what()).find("overflows"), std::string::npos) << e.what();
  d.write("att.csv", rows("0,0,0,0"));
  e = expect_input_error([&] { read_stream(m, m.streams[0]); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("quaternion is zero"), std::string::npos) << e.what();
  // The same attitude (FRD pitch +0.2 rad, wallpush pitch -0.2 rad) with components of 1e200
  // (thrust mapped from a small column instead).
  const std::string map2 = d.write("map2.yaml", "streams:\n  att:\n    file: att.csv\n    format: ulog2csv\n"
                                                "    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", frame: frd}\n");
  const Mapping m2 = load_mapping(map2);
  d.write("att.csv", rows("0.995004165278e200,0,0.099833416647e200,0"));
  const StreamData s = read_stream(m2, m2.streams[0]);
  EXPECT_NEAR(s.values[1][2], -0.2, 1e-9);
  EXPECT_NEAR(s.values[1][1], -0.2, 1e-9);
}

TEST(Formats, MotiveRotationTypeMustAgreeWithTheAxisRow) {
  // Line 1's Rotation Type names the Euler order; the axis row lists the rotation columns in
  // that order: a file where they disagree cannot be read either way.
  TempDir d;
  const auto take = [](const char* type, const char* axes) {
    return std::string("Format Version,1.24,Rotation Type,") + type +
           ",Length Units,Meters\n\n,Type,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body\n"
           ",Name,Box,Box,Box,Box,Box,Box\n,ID,7,7,7,7,7,7\n,,Rotation,Rotation,Rotation,Position,Position,Position\n"
           "Frame,Time (Seconds)," + axes + ",X,Y,Z\n0,0,10,20,30,1,2,3\n1,0.01,10,20,30,1,2,3\n2,0.02,0,0,0,0,0,0\n"
           "3,0.03,10,20,30,1,2,3\n";
  };
  const std::string map = d.write("map.yaml", "streams:\n  m:\n    file: take.csv\n    format: motive\n"
                                              "    rigid_body: {id: \"7\"}\n");
  const Mapping m = load_mapping(map);
  d.write("take.csv", take("YXZ", "X,Y,Z"));
  const InputError e = expect_input_error([&] { read_stream(m, m.streams[0]); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "Rotation Type");
  EXPECT_NE(std::string(e.what()).find("in the order XYZ"), std::string::npos) << e.what();
  // Agreeing: ZXY intrinsic, 10/20/30 degrees about Z, X, Y; frame 2 (exact zeros) untracked.
  d.write("take.csv", take("ZXY", "Z,X,Y"));
  const StreamData s = read_stream(m, m.streams[0]);
  ASSERT_EQ(s.t.size(), 3u);
  EXPECT_NEAR(s.t[2], 0.03, 1e-15);
  const Eigen::Matrix3d Rm = (Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(20 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()) *
                              Eigen::AngleAxisd(30 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()))
                                 .toRotationMatrix();
  Eigen::Matrix3d A;  // wallpush from Motive axes: x = X, y = -Z, z = Y
  A << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Matrix3d Rw = A * Rm * A.transpose();
  EXPECT_NEAR(s.values[0][0], std::atan2(Rw(2, 1), Rw(2, 2)), 1e-12);
  EXPECT_NEAR(s.values[1][0], std::asin(-Rw(2, 0)), 1e-12);
  EXPECT_NEAR(s.values[2][0], std::atan2(Rw(1, 0), Rw(0, 0)), 1e-12);
  EXPECT_GT(std::abs(s.values[0][0]), 0.1);
  bool untracked = false;
  for (const auto& w : s.warnings) untracked = untracked || w.find("1 untracked sample") != std::string::npos;
  EXPECT_TRUE(untracked);
}

TEST(Mapping, AColumnNamedTwiceInAHeaderIsAmbiguousNotTheFirst) {
  // Two "Fz" columns: an error, not the first of them without a word.
  TempDir d;
  d.write("ft.csv", "time,Fz,Fz\n0,1,2\n0.001,1,2\n0.002,1,2\n");
  const Mapping m = load_mapping(
      d.write("map.yaml", "streams:\n  s:\n    file: ft.csv\n    time: time\n    columns: {force_normal: Fz}\n"));
  const InputError e = expect_input_error([&] { read_stream(m, m.streams[0]); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "streams.s.columns.force_normal");
  EXPECT_NE(std::string(e.what()).find("ambiguous in " + d.file("ft.csv") + ": it may be Fz, Fz; write one of these keys in full"),
            std::string::npos)
      << e.what();
}

TEST(Mapping, RigidBodyIsForMotiveStreamsAndNotBesideAQuaternion) {
  TempDir d;
  d.write("a.yaml", "streams:\n  s:\n    file: x.csv\n    format: ulog2csv\n    rigid_body: Box\n");
  InputError e = expect_input_error([&] { load_mapping(d.file("a.yaml")); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("is for `format: motive` streams"), std::string::npos) << e.what();
  d.write("b.yaml", "streams:\n  s:\n    file: x.csv\n    format: motive\n"
                    "    quaternion: {w: a, x: b, y: c, z: d}\n    rigid_body: Box\n");
  e = expect_input_error([&] { load_mapping(d.file("b.yaml")); });
  EXPECT_NE(std::string(e.what()).find("either `quaternion` or `rigid_body`"), std::string::npos) << e.what();
  d.write("c.yaml", "streams:\n  s:\n    file: x.csv\n    format: motive\n    rigid_body: {name: Box, id: \"7\"}\n");
  e = expect_input_error([&] { load_mapping(d.file("c.yaml")); });
  EXPECT_NE(std::string(e.what()).find("either `name` or `id`"), std::string::npos) << e.what();
}

TEST(Mapping, ContactPointIsThreeCoordinatesOrAbsent) {
  TempDir d;
  const auto map = [&](const std::string& point) {
    return d.write("m.yaml", "streams:\n  s:\n    file: x.csv\n    format: motive\n    rigid_body:\n      name: Box\n"
                             "      contact_point: " + point + "\n");
  };
  const InputError e = expect_input_error([&] { load_mapping(map("[1, 2]")); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "streams.s.rigid_body.contact_point");
  EXPECT_EQ(e.problem(), "needs the three coordinates [X, Y, Z] of the contact point, m, in Motive's frame");
  EXPECT_EQ(expect_input_error([&] { load_mapping(map("[1, x, 3]")); }).key(), "streams.s.rigid_body.contact_point");
  const auto point = load_mapping(map("[1.5, -2, 0.25]")).streams.at(0).rigid_body->contact_point;
  ASSERT_TRUE(point.has_value());
  EXPECT_EQ(*point, (std::array<double, 3>{1.5, -2, 0.25}));
  EXPECT_FALSE(load_mapping(map("~")).streams.at(0).rigid_body->contact_point.has_value());
}

// ---- mapping errors ---------------------------------------------------------------------------

TEST(Mapping, NamingAMissingColumnGivesTheMappingLine) {
  TempDir d;
  d.write("ft.csv", "time,Fx,Fy\n0,1,2\n0.001,1,2\n0.002,1,2\n");
  const std::string map = d.write("map.yaml", R"(streams:
  sensor:
    file: ft.csv
    time: {column: time, unit: s}
    columns:
      force_lateral: Fx
      force_normal: {column: Fz, scale: -1}
)");
  const Mapping m = load_mapping(map);
  const InputError e = expect_input_error([&] { read_stream(m, m.streams[0]); });
  EXPECT_EQ(e.file(), map);
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "streams.sensor.columns.force_normal");
  EXPECT_NE(std::string(e.what()).find("Fz"), std::string::npos);
}

TEST(Mapping, UnknownKeysAndBadNamesAreRejected) {
  TempDir d;
  const std::string a = d.write("a.yaml", "streams:\n  s:\n    file: x.csv\n    colums: {roll: r}\n");
  EXPECT_EQ(expect_input_error([&] { load_mapping(a); }).line(), 4);
  const std::string b = d.write("b.yaml", "streams:\n  s:\n    file: x.csv\n    columns: {rol: r}\n");
  EXPECT_EQ(expect_input_error([&] { load_mapping(b); }).key(), "streams.s.columns.rol");
  const std::string c = d.write("c.yaml", "streams:\n  s:\n    file: x.csv\n    time: {column: t, unit: min}\n    columns: {roll: r}\n");
  EXPECT_EQ(expect_input_error([&] { load_mapping(c); }).line(), 4);
}

TEST(Mapping, MissingStreamsKeyIsAnInputError) {
  // A mapping without `streams:`: an InputError, not yaml-cpp's YAML::InvalidNode (exit 1, no
  // file or key).
  TempDir d;
  const std::string a = d.write("a.yaml", "rate: 500\nmin_segment: 0.1\n");
  const InputError e = expect_input_error([&] { load_mapping(a); });
  EXPECT_EQ(e.file(), a);
  EXPECT_EQ(e.key(), "streams");
}

TEST(Mapping, NonMonotonicStreamTimeNamesItsFileAndRow) {
  TempDir d;
  const std::string f = d.write("fc.csv", "timestamp,thrust\n1000,1\n2000,1\n1500,1\n");
  const std::string map = d.write("map.yaml", "streams:\n  fc:\n    file: fc.csv\n    format: ulog2csv\n    columns: {thrust: thrust}\n");
  const Mapping m = load_mapping(map);
  const InputError e = expect_input_error([&] { read_stream(m, m.streams[0]); });
  EXPECT_EQ(e.file(), f);
  EXPECT_EQ(e.line(), 4);
}

// ---- resampling and clock offsets --------------------------------------------------------------

TEST(Resampling, InterpolatesWithinStepsAndNotAcrossGaps) {
  const std::vector<double> t{0, 1, 2, 10, 11}, v{0, 10, 20, 100, 110};
  std::size_t hint = 0;
  EXPECT_NEAR(interpolate(t, v, 0.5, 1.5, &hint), 5, 1e-12);
  EXPECT_NEAR(interpolate(t, v, 1.25, 1.5, &hint), 12.5, 1e-12);
  EXPECT_TRUE(std::isnan(interpolate(t, v, 5, 1.5, &hint)));
  EXPECT_NEAR(interpolate(t, v, 10.5, 1.5, &hint), 105, 1e-12);
  EXPECT_TRUE(std::isnan(interpolate(t, v, 12, 1.5, &hint)));
  EXPECT_NEAR(interpolate(t, v, 0.25, 1.5, &hint), 2.5, 1e-12);  // going back resets the hint
}

TEST(ClockOffset, CrossCorrelationFindsAKnownShift) {
  // A band-limited random-ish signal sampled at 1 kHz, and the same at 200 Hz delayed by 37.4 ms.
  std::vector<double> ta, a, tb, b;
  const auto f = [](double t) { return std::sin(3.1 * t) + 0.5 * std::sin(7.7 * t + 1) + 0.3 * std::sin(17.3 * t + 2); };
  for (int k = 0; k < 20000; ++k) ta.push_back(k * 1e-3), a.push_back(f(k * 1e-3));
  for (int k = 0; k < 4000; ++k) tb.push_back(k * 5e-3), b.push_back(f(k * 5e-3 + 0.0374) * 2.0 + 1.0);
  // sig(tb) = f(tb + 0.0374): its clock is 37.4 ms behind: add 0.0374 s.
  EXPECT_NEAR(estimate_clock_offset(ta, a, tb, b, 0.5, 1e-3), 0.0374, 1e-3);
  // A search range beyond both spans is the spans: the lag grid stays finite (sized from
  // max_offset / step it would be 2e303 lags here: UB in the cast, then std::length_error).
  EXPECT_NEAR(estimate_clock_offset(ta, a, tb, b, 1e300, 1e-3), 0.0374, 1e-3);
}

TEST(Mapping, HugeCommonTimeBaseAndSegmentLengthAreRefusedByName) {
  // A common time base of 1e15 samples (else a std::length_error from reserve()) and a
  // min_segment of 1e300 s (else an overflowing cast to a sample count, UB): InputErrors.
  TempDir d;
  std::ostringstream a, b;
  a << "t,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,force_lateral,force_vertical\n";
  b << "t,roll,pitch,contact_yaw,contact_pitch\n";
  for (int k = 0; k < 4; ++k) {
    a << k * 4e11 << ",15,0,0,0,7,0,0\n";
    b << k * 4e11 << ",0,0.4,0,0\n";
  }
  d.write("a.csv", a.str());
  d.write("b.csv", b.str());
  const std::string streams = "streams:\n  a:\n    file: a.csv\n    columns: {thrust: thrust, torque_roll: torque_roll,"
                              " torque_pitch: torque_pitch, torque_yaw: torque_yaw, force_normal: force_normal,"
                              " force_lateral: force_lateral, force_vertical: force_vertical}\n"
                              "  b:\n    file: b.csv\n    columns: {roll: roll, pitch: pitch, contact_yaw: contact_yaw,"
                              " contact_pitch: contact_pitch}\n";
  const std::string fine = d.write("fine.yaml", "rate: 1000\n" + streams);
  InputError e = expect_input_error([&] { read_mapped_log(load_mapping(fine)); });
  EXPECT_EQ(e.file(), fine);
  EXPECT_EQ(e.key(), "rate");
  EXPECT_NE(std::string(e.what()).find("1.2e+15 samples"), std::string::npos) << e.what();
  const std::string longest = d.write("long.yaml", "rate: 1e-11\nmin_segment: 1e300\n" + streams);
  e = expect_input_error([&] { read_mapped_log(load_mapping(longest)); });
  EXPECT_EQ(e.key(), "streams");
  EXPECT_NE(std::string(e.what()).find("no gap-free segment of at least 1e+300 s"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace wallpush::fit
