// wallpush/sensors/lab_log_layouts.cpp: the Motive 1.24, ATI demo and ulog2csv layouts of the
// lab-log writer.
#include "wallpush/sensors/lab_log_layouts.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Geometry>

#include "wallpush/logs/frames.hpp"
#include "wallpush/logs/mapping.hpp"
#include "wallpush/rigid_model.hpp"

namespace wallpush::sensors {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// printf into a std::string.
template <class... A>
std::string fmt(const char* f, A... a) {
  char b[128];
  std::snprintf(b, sizeof b, f, a...);
  return b;
}

/// A number as the mapping YAML gets it (shortest round trip).
std::string yaml_num(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

/// One fixed name's 32-hex-digit ID (FNV-1a), as Motive gives each asset a 128-bit ID.
std::string asset_id(const std::string& name) {
  std::uint64_t h = 1469598103934665603ULL, g = 1099511628211ULL;
  for (unsigned char c : name) {
    h = (h ^ c) * 1099511628211ULL;
    g = (g ^ c) * 1469598103934665603ULL + 1;
  }
  return fmt("%016llX%016llX", static_cast<unsigned long long>(h), static_cast<unsigned long long>(g));
}

// --- Motive 1.24 -------------------------------------------------------------------------

/// Marker offsets in the body frame (x forward, y left, z up), m: three markers on the frame.
constexpr std::array<std::array<double, 3>, 3> kMarkers{{{0.18, 0.0, 0.04}, {-0.12, 0.16, 0.05}, {-0.12, -0.16, 0.03}}};

class MotiveLayout final : public LayoutWriter {
 public:
  MotiveLayout(const std::string& stem, double rate, const MotiveLayoutModel& m, double angle_noise, double position_noise)
      : file_(stem + "_mocap.csv"), take_(stem), rate_(rate), m_(m), angle_noise_(angle_noise), position_noise_(position_noise) {}
  std::vector<std::string> inputs() const override { return {"roll", "pitch", "contact_yaw", "contact_pitch"}; }

  void sample(double clock, std::span<const double> v, SampleStream& rng) override {
    const double roll = v[0], pitch = v[1], psi = v[2], theta = v[3];
    logs::QuaternionMap motive;
    motive.frame = "motive";
    const auto q = logs::euler_to_frame_quaternion(motive, roll, pitch, psi);
    std::array<double, 3> e = logs::quaternion_to_euler_yxz(q);  // Y, X, Z: the axis row's order
    // The centre of mass on the rigid model's sphere about the contact point (frames.hpp F4):
    // p = c + (-r u(Psi, Theta)), the rigid model's own (rigid_com_state, rates unused).
    std::array<double, kRigidStateSize> x{};
    x[kContactYaw] = psi;
    x[kContactPitch] = theta;
    double com[3], com_rate[3];
    rigid_com_state(x, m_.contact_distance, com, com_rate);
    const auto c = logs::motive_to_w(m_.contact_point);
    std::string row = std::to_string(frames_) + fmt(",%.6f", clock);
    for (double& a : e) a += angle_noise_ * rng.normal();
    for (double a : e) row += fmt(",%.6f", a * kDeg);
    const auto pm = logs::w_to_motive({c[0] + com[0], c[1] + com[1], c[2] + com[2]});
    const Eigen::Vector3d p(pm[0], pm[1], pm[2]);
    for (double k : p) row += fmt(",%.6f", (k + position_noise_ * rng.normal()) * 1e3);
    // The markers, in the global frame (Coordinate Space Global): p + R m_i.
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    for (const auto& mk : kMarkers) {
      const auto mm = logs::w_to_motive(mk);  // the body frame written in Motive's axes (the body at rest)
      const Eigen::Vector3d at = p + R * Eigen::Vector3d(mm[0], mm[1], mm[2]);
      for (double k : at) row += fmt(",%.6f", (k + position_noise_ * rng.normal()) * 1e3);
    }
    body_ += row + "\r\n";
    ++frames_;
  }

  std::vector<std::pair<std::string, std::string>> files() const override {
    const std::string rate = fmt("%.6f", rate_), id = asset_id(m_.rigid_body);
    std::string h = "Format Version,1.24,Take Name," + take_ + ",Take Notes,,Capture Frame Rate," + rate +
                    ",Export Frame Rate," + rate + ",Capture Start Time,2026-01-05 02.00.00.000 PM,Capture Start Frame,0" +
                    ",Total Frames in Take," + std::to_string(frames_) + ",Total Exported Frames," + std::to_string(frames_) +
                    ",Rotation Type,YXZ,Length Units,Millimeters,Coordinate Space,Global\r\n\r\n";
    std::string type = ",Type", name = ",Name", ids = ",ID", quantity = ",", axes = "Frame,Time (Seconds)";
    for (int i = 0; i < 6; ++i) {
      type += ",Rigid Body";
      name += "," + m_.rigid_body;
      ids += "," + id;
      quantity += i < 3 ? ",Rotation" : ",Position";
    }
    axes += ",Y,X,Z,X,Y,Z";  // the rotation in rotation order (YXZ), the position X, Y, Z
    for (std::size_t k = 0; k < kMarkers.size(); ++k)
      for (const char* a : {"X", "Y", "Z"}) {
        type += ",Rigid Body Marker";
        name += "," + m_.rigid_body + fmt(":Marker %03zu", k + 1);
        ids += "," + id;
        quantity += ",Position";
        axes += std::string(",") + a;
      }
    return {{file_, h + type + "\r\n" + name + "\r\n" + ids + "\r\n" + quantity + "\r\n" + axes + "\r\n" + body_}};
  }

  std::string mapping() const override {
    return "    file: " + file_ + "\n    format: motive\n    rigid_body: {name: " + m_.rigid_body + ", contact_point: [" +
           yaml_num(m_.contact_point[0]) + ", " + yaml_num(m_.contact_point[1]) + ", " + yaml_num(m_.contact_point[2]) +
           "]}   # m, Motive's frame: roll, pitch, contact_yaw from the attitude, contact_pitch from the position\n";
  }
  std::size_t samples() const override { return frames_; }

 private:
  std::string file_, take_;
  double rate_;
  MotiveLayoutModel m_;
  double angle_noise_, position_noise_;
  std::size_t frames_ = 0;
  std::string body_;
};

// --- ATI demo CSV ------------------------------------------------------------------------

class AtiDemoLayout final : public LayoutWriter {
 public:
  AtiDemoLayout(const std::string& stem, double rate, double force_noise, double outlier_fraction, double outlier_size)
      : file_(stem + "_2026-01-05_14-00-00_FT00001.csv"), rate_(rate), noise_(force_noise), outlier_fraction_(outlier_fraction),
        outlier_size_(outlier_size) {}
  std::vector<std::string> inputs() const override { return {"force_normal", "force_lateral", "force_vertical"}; }

  void sample(double clock, std::span<const double> v, SampleStream& rng) override {
    const double u_spike = rng.uniform(), u_sign = rng.uniform();
    const double spike = u_spike < outlier_fraction_ ? (u_sign < 0.5 ? -outlier_size_ : outlier_size_) : 0.0;
    // The sensor's axes: z along the arm (pushing is negative Fz), x lateral, y vertical.
    const double fx = v[1] + spike + noise_ * rng.normal(), fy = v[2] + noise_ * rng.normal(), fz = -(v[0] + spike) + noise_ * rng.normal();
    const double tn = 0.02 * noise_;
    const double tx = tn * rng.normal(), ty = tn * rng.normal(), tz = tn * rng.normal();
    // The sequence counts the sensor's samples (clock * rate); the host clock ticks at 15.625 ms.
    const auto seq = static_cast<long long>(std::llround(clock * rate_));
    if (samples_ == 0) first_ = clock;
    const double host = 14 * 3600.0 + std::floor((clock - first_) / 0.015625) * 0.015625;
    const auto ms = static_cast<long long>(std::floor(host * 1000 + 1e-6));
    body_ += fmt("00000000, %lld, %lld, %.6f, %.6f, %.6f, %.6f, %.6f, %.6f, ", seq, seq, fx, fy, fz, tx, ty, tz) +
             fmt("%02lld:%02lld:%02lld.%03lld, \n", ms / 3600000 % 24, ms / 60000 % 60, ms / 1000 % 60, ms % 1000);
    ++samples_;
  }

  std::vector<std::pair<std::string, std::string>> files() const override {
    const std::string h = "Start Time: 01/05/2026 14:00:00\nRDT Sample Rate: " + yaml_num(rate_) +
                          "\nForce Units: N\nCounts per Unit Force: 1000000\nTorque Units: Nm\nCounts per Unit Torque: "
                          "1000000\nStatus (hex), RDTSequence, F/T Sequence, Fx , Fy , Fz , Tx , Ty , Tz , Time \n";
    return {{file_, h + body_}};
  }
  std::string mapping() const override {
    return "    file: " + file_ + "\n    format: ati          # time: RDTSequence / RDT Sample Rate\n    columns:\n"
           "      force_normal: {column: Fz, scale: -1}   # N, the sensor's z along the arm\n"
           "      force_lateral: Fx\n      force_vertical: Fy\n";
  }
  std::size_t samples() const override { return samples_; }

 private:
  std::string file_;
  double rate_, noise_, outlier_fraction_, outlier_size_;
  double first_ = 0;
  std::size_t samples_ = 0;
  std::string body_;
};

// --- ulog2csv ----------------------------------------------------------------------------

/// A float32 field as pyulog's ulog2csv prints it: the shortest repr, "0.0" for zero.
std::string float32_repr(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, static_cast<float>(v));
  std::string s(b, r.ptr);
  if (s.find_first_of(".enai") == std::string::npos) s += ".0";
  return s;
}

class Ulog2csvLayout final : public LayoutWriter {
 public:
  Ulog2csvLayout(const std::string& stem, const Ulog2csvLayoutModel& m, double command_noise)
      : file_(stem + "_actuator_controls_0.csv"), m_(m), noise_(command_noise) {}
  std::vector<std::string> inputs() const override { return {"thrust", "torque_roll", "torque_pitch", "torque_yaw"}; }

  void sample(double clock, std::span<const double> v, SampleStream& rng) override {
    const auto ts = static_cast<long long>(std::llround(clock * 1e6));
    const auto sample_ts = ts - (150 + rng.below(451));  // us: the gyro sample, 150 to 600 us before the controller's output
    // FRD body axes: roll about x as in W's body frame, pitch and yaw about -y and -z.
    const double c0 = (v[1] + noise_ * rng.normal()) / m_.torque_scale[0];
    const double c1 = -(v[2] + noise_ * rng.normal()) / m_.torque_scale[1];
    const double c2 = -(v[3] + noise_ * rng.normal()) / m_.torque_scale[2];
    const double c3 = (v[0] + noise_ * rng.normal()) / m_.thrust_scale;
    body_ += std::to_string(ts);
    body_ += ',';
    body_ += std::to_string(sample_ts);
    for (double c : {c0, c1, c2, c3, 0.0, 0.0, 0.0, 0.0}) {
      body_ += ',';
      body_ += float32_repr(c);
    }
    body_ += '\n';
    ++samples_;
  }

  std::vector<std::pair<std::string, std::string>> files() const override {
    std::string h = "timestamp,timestamp_sample";
    for (int i = 0; i < 8; ++i) h += fmt(",control[%d]", i);
    return {{file_, h + "\n" + body_}};
  }
  std::string mapping() const override {
    return "    file: " + file_ + "\n    format: ulog2csv     # time: timestamp, us\n    columns:   # normalised FRD commands to N and N m\n"
           "      thrust: {column: \"control[3]\", scale: " + yaml_num(m_.thrust_scale) + "}\n"
           "      torque_roll: {column: \"control[0]\", scale: " + yaml_num(m_.torque_scale[0]) + "}\n"
           "      torque_pitch: {column: \"control[1]\", scale: " + yaml_num(-m_.torque_scale[1]) + "}\n"
           "      torque_yaw: {column: \"control[2]\", scale: " + yaml_num(-m_.torque_scale[2]) + "}\n";
  }
  std::size_t samples() const override { return samples_; }

 private:
  std::string file_;
  Ulog2csvLayoutModel m_;
  double noise_;
  std::size_t samples_ = 0;
  std::string body_;
};

}  // namespace

std::unique_ptr<LayoutWriter> motive_layout(const std::string& stem, double rate, const MotiveLayoutModel& m,
                                            double angle_noise, double position_noise) {
  return std::make_unique<MotiveLayout>(stem, rate, m, angle_noise, position_noise);
}

std::unique_ptr<LayoutWriter> ati_demo_layout(const std::string& stem, double rate, double force_noise,
                                              double outlier_fraction, double outlier_size) {
  return std::make_unique<AtiDemoLayout>(stem, rate, force_noise, outlier_fraction, outlier_size);
}

std::unique_ptr<LayoutWriter> ulog2csv_layout(const std::string& stem, const Ulog2csvLayoutModel& m, double command_noise) {
  return std::make_unique<Ulog2csvLayout>(stem, m, command_noise);
}

}  // namespace wallpush::sensors
