// tests/fit/test_bad_files.cpp: every reader of `wallpush fit` (and of `run --lab-log`) given
// damaged files through the program: the canonical CSV, the mapping YAML, ATI, Motive, ulog2csv
// and plain CSV streams, the sensor-model, parameter and vehicle YAML. A truncated file (CSV only:
// YAML needs no final line break), random bytes, one byte, a lone line break
// and a header-only file each end with exit code 2, one line naming the file, and nothing
// written. Plus an ATI status word that is not hex (an input fault, not a crash).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_util.hpp"
#include "fit_test_util.hpp"

namespace wallpush::fit {
namespace {

using test::TempDir;
using wallpush::test::CliResult;
using wallpush::test::concat;
using wallpush::test::damaged_versions;
using wallpush::test::yaml_damaged_versions;
using wallpush::test::read_file;
using wallpush::test::refusal_problem;
using wallpush::test::run_cli;
namespace fs = std::filesystem;

const std::string kHeader =
    "t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,force_lateral,"
    "force_vertical\n";

/// A canonical log of n rows at 1 kHz with numbers of lab-log length.
std::string canonical(int n) {
  std::ostringstream o;
  o.precision(17);
  o << kHeader;
  for (int k = 0; k < n; ++k) {
    const double t = k * 1e-3, s = std::sin(7 * t);
    o << t << "," << 0.01 * s << "," << 0.48 + 0.02 * s << "," << 0.1 * s << "," << 0.003 * s << "," << 15.5 + s
      << "," << 0.02 * s << "," << 0.01 * s << ",0.001," << 7.2 + s << "," << 0.1 * s << "," << 0.05 * s << "\n";
  }
  return o.str();
}

/// An ATI demo-software export: metadata rows, the header row, counts per unit.
std::string ati(int n, bool rows = true) {
  std::ostringstream o;
  o << "Start Time,03/29/2023 06:23:40 PM\nRDT Sample Rate,1000\nForce Units,N\nCounts per Unit Force,1000000\n"
    << "Torque Units,N-m\nCounts per Unit Torque,1000000\nStatus (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz\n";
  for (int seq = 1; rows && seq <= n; ++seq)
    o << "0x00000000," << seq << "," << 1000 + seq << ",500000,100000," << -7000000 - seq << ",0,0,10000\n";
  return o.str();
}

/// An OptiTrack Motive export: seven header rows, then frames.
std::string motive(int n, bool rows = true) {
  std::ostringstream o;
  o << "Format Version,1.23,Take Name,push,Capture Frame Rate,120.000000,Rotation Type,Quaternion,Length Units,"
       "Millimeters\n\n"
    << ",Type,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body\n"
    << ",Name,Box,Box,Box,Box,Box,Box,Box\n,ID,1,1,1,1,1,1,1\n"
    << ",,Rotation,Rotation,Rotation,Rotation,Position,Position,Position\n"
    << "Frame,Time (Seconds),X,Y,Z,W,X,Y,Z\n";
  for (int f = 0; rows && f < n; ++f) o << f << "," << f / 120.0 << ",0.01,0.2,0.02,0.98,-500.0,100.0,20.0\n";
  return o.str();
}

/// A PX4 ulog2csv topic: timestamp in us.
std::string ulog(int n, bool rows = true) {
  std::string s = "timestamp,rollspeed,q[0],q[1],q[2],q[3]\n";
  for (int k = 0; rows && k < n; ++k) s += std::to_string(1000000 + k * 4000) + ",0.01,0.99,0.0,0.14,0.0\n";
  return s;
}

class FitBadFiles : public ::testing::Test {
 protected:
  TempDir d;
  fs::path out() const { return d.path() / "out"; }

  /// `wallpush fit ARGS -o out`: refused, naming `file`.
  void expect_fit_refused(const std::vector<std::string>& args, const std::string& file, const std::string& what) {
    const CliResult r = run_cli(concat(concat({"fit"}, args), {"-o", out().string(), "--no-plots", "-q"}));
    EXPECT_EQ(refusal_problem(r, file, out()), "") << what;
  }
  /// Each damaged version of `valid` (and its header-only form) as stream file `name` of a
  /// mapping with `stream` (the YAML of one stream), through `fit --map`.
  void expect_stream_refused(const std::string& name, const std::string& valid, const std::string& header_only,
                             const std::string& stream) {
    d.write("map.yaml", "streams:\n  s:\n    file: " + name + "\n" + stream);
    for (const auto& dmg : damaged_versions(valid, header_only)) {
      d.write(name, dmg.bytes);
      expect_fit_refused({"--map", d.file("map.yaml")}, d.file(name), name + " " + dmg.kind);
    }
  }
};

TEST_F(FitBadFiles, CanonicalLogDamagedFourWays) {
  for (const auto& dmg : damaged_versions(canonical(2000), kHeader)) {
    d.write("log.csv", dmg.bytes);
    expect_fit_refused({d.file("log.csv")}, d.file("log.csv"), dmg.kind);
  }
}

TEST_F(FitBadFiles, CanonicalLogCutAtAnyByteOfItsLastLinesIsRefusedWithTheLine) {
  // A cut inside the last number (e.g. 7.2345 -> 7.2) must not be read as a sample.
  const std::string valid = canonical(1000);
  const std::size_t last = valid.rfind('\n', valid.size() - 2) + 1;  // start of the last row
  int cuts = 0;
  for (std::size_t cut = last - 300; cut < valid.size() - 1; cut += 7) {
    if (valid[cut - 1] == '\n') continue;
    d.write("log.csv", valid.substr(0, cut));
    const CliResult r = run_cli({"fit", d.file("log.csv"), "-o", out().string(), "--no-plots", "-q"});
    const std::string line = std::to_string(wallpush::test::lines(valid.substr(0, cut)) + 1);
    EXPECT_EQ(refusal_problem(r, d.file("log.csv") + ":" + line + ": the last line has no line break", out()), "")
        << "cut at " << cut;
    ++cuts;
  }
  EXPECT_GT(cuts, 20);
}

TEST_F(FitBadFiles, MappingDamagedFourWays) {
  const std::string shipped = std::string(WALLPUSH_SCENARIOS) + "/identification-log/";
  std::string valid = read_file(shipped + "log.yaml");
  for (std::size_t p; (p = valid.find("file: log_")) != std::string::npos;) valid.replace(p, 6, "file: " + shipped);
  for (const auto& dmg : yaml_damaged_versions(valid, "# mapping of the lab's instruments\n---\n")) {
    d.write("map.yaml", dmg.bytes);
    expect_fit_refused({"--map", d.file("map.yaml")}, d.file("map.yaml"), dmg.kind);
  }
}

TEST_F(FitBadFiles, AtiExportDamagedFourWays) {
  expect_stream_refused("ft.csv", ati(500), ati(0, false), "    format: ati\n    columns: {force_normal: Fz}\n");
}

TEST_F(FitBadFiles, MotiveExportDamagedFourWays) {
  expect_stream_refused("take.csv", motive(300), motive(0, false),
                        "    format: motive\n    quaternion: {w: Box/Rotation/W, x: Box/Rotation/X, y: Box/Rotation/Y, "
                        "z: Box/Rotation/Z, frame: motive}\n");
}

TEST_F(FitBadFiles, Ulog2csvTopicDamagedFourWays) {
  expect_stream_refused("att.csv", ulog(300), ulog(0, false),
                        "    format: ulog2csv\n    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", "
                        "frame: frd}\n");
}

TEST_F(FitBadFiles, PlainCsvStreamDamagedFourWays) {
  const std::string sensor = read_file(std::string(WALLPUSH_SCENARIOS) + "/identification-log/log_sensor.csv");
  expect_stream_refused("sensor.csv", sensor, sensor.substr(0, sensor.find('\n') + 1),
                        "    time: {column: time, unit: s}\n    columns: {force_normal: force_normal}\n");
}

TEST_F(FitBadFiles, SensorModelParameterAndVehicleFilesDamagedFourWays) {
  const std::string yaml_header = "# written by hand\n---\n";
  d.write("log.csv", canonical(2000));
  for (const auto& dmg : yaml_damaged_versions("sensor: {rate: 1000, force_noise: 0.05}\nmocap: {angle_noise: 0.002}\n",
                                          yaml_header)) {
    d.write("sensors.yaml", dmg.bytes);
    const CliResult r = run_cli({"run", test::identification_scenario(), "--set", "duration=1", "-o", out().string(), "-q",
                                 "--no-plots", "--lab-log", d.file("lab.csv"), d.file("sensors.yaml")});
    EXPECT_EQ(refusal_problem(r, d.file("sensors.yaml"), out()), "") << "sensor model " << dmg.kind;
    EXPECT_FALSE(fs::exists(d.path() / "lab.csv"));
  }
  for (const auto& dmg : yaml_damaged_versions("inertia_roll: {initial: 0.03}\ninertia_contact_pitch: {fixed: 0.378}\n",
                                          yaml_header)) {
    d.write("params.yaml", dmg.bytes);
    expect_fit_refused({d.file("log.csv"), "--params", d.file("params.yaml")}, d.file("params.yaml"),
                       "parameters " + dmg.kind);
  }
  const std::string vehicle = read_file(std::string(WALLPUSH_SCENARIOS) + "/vehicles/report-quadrotor.yaml");
  for (const auto& dmg : yaml_damaged_versions(vehicle, yaml_header)) {
    d.write("vehicle.yaml", dmg.bytes);
    expect_fit_refused({d.file("log.csv"), "--vehicle", d.file("vehicle.yaml")}, d.file("vehicle.yaml"),
                       "vehicle " + dmg.kind);
  }
}

TEST_F(FitBadFiles, AtiStatusWordThatIsNotHexIsAFaultNotACrash) {
  // "0xZZ" and a 21-digit status word: input faults (exit 2), not a failure of the number
  // conversion ("stoull", exit 1).
  std::string text = ati(300);
  text.replace(text.find("0x00000000"), 10, "0xZZ");
  text.replace(text.find("0x00000000"), 10, "0x0123456789abcdef0123");
  d.write("ft.csv", text);
  d.write("map.yaml", "streams:\n  s:\n    file: ft.csv\n    format: ati\n    columns: {force_normal: Fz}\n");
  const CliResult r = run_cli({"fit", "--map", d.file("map.yaml"), "-o", out().string(), "-q"});
  // A status word that is not a number is an error naming the file, its line and the key.
  EXPECT_EQ(refusal_problem(r, "'0xZZ' is not a number", out()), "");
  EXPECT_NE(r.err.find("ft.csv:8: key 'Status (hex)'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace wallpush::fit
