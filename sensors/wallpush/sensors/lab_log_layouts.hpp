// wallpush/sensors/lab_log_layouts.hpp: the lab-log writer's real instrument layouts, one
// piece per layout, each mirroring the quirks of real exports of its kind (the instrument
// versions below) and read back by that format's reader through the mapping the writer writes:
//   motive    OptiTrack Motive 1.24 CSV: line 1 key/value pairs (Rotation Type YXZ, Length
//             Units Millimeters, an empty Take Notes), an empty line 2, the Type/Name/ID/quantity
//             rows labelled in column 1, the axis row with the rotation in rotation order Y,X,Z,
//             Euler angles in degrees, positions in mm, the rigid body's markers, CRLF, 6 decimals.
//   ati_demo  ATI Net F/T demo-software CSV: six `Key: value` preamble rows, the header
//             `Status (hex), RDTSequence, F/T Sequence, Fx , ...`, `, ` separators and a trailing
//             empty field, 8-digit hex status, the sequence counters, values in N and N m with
//             decimals (beside counts per unit 1000000), the host clock hh:mm:ss.mmm in 15.625 ms ticks.
//   ulog2csv  pyulog's ulog2csv of PX4 v1.11/1.12: one CSV per topic, `<stem>_<topic>_<instance>.csv`,
//             integer-microsecond `timestamp` since boot; the commands as actuator_controls_0
//             (`timestamp,timestamp_sample,control[0]..control[7]`, float32 values, FRD body axes,
//             normalised: roll, pitch, yaw torque and thrust over their scales), LF.
// The sink (lab_log_writer.hpp) decides when a stream samples (its rate, clock, jitter and
// dropouts) and hands each sample's canonical values (SI, rad) to its layout.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "wallpush/noise.hpp"

namespace wallpush::sensors {

/// Motive layout options (sensor model `mocap: {format: motive, ...}`).
struct MotiveLayoutModel {
  std::string rigid_body = "vehicle";             ///< the rigid body's name in the take
  std::array<double, 3> contact_point{1.0, 1.2, 0.0};  ///< m, Motive's frame (Y up): where the tip touches the wall
  double contact_distance = 0.5;                  ///< m, r: the body's origin (centre of mass) to the contact point
};

/// ulog2csv layout options (sensor model `fc: {format: ulog2csv, ...}`).
struct Ulog2csvLayoutModel {
  double thrust_scale = 40.0;                    ///< N per unit of control[3]
  std::array<double, 3> torque_scale{1.0, 1.0, 0.5};  ///< N m per unit of control[0..2] (roll, pitch, yaw)
};

/// One stream's writer in a real layout.
class LayoutWriter {
 public:
  virtual ~LayoutWriter() = default;
  /// The canonical columns each sample carries, in order.
  virtual std::vector<std::string> inputs() const = 0;
  /// One sample at the stream's clock reading `clock` (s) with the canonical values `v` (inputs()
  /// order, SI and rad); the instrument's noise is drawn from `rng` here.
  virtual void sample(double clock, std::span<const double> v, SampleStream& rng) = 0;
  /// The files it writes, (name relative to the log's folder, whole text).
  virtual std::vector<std::pair<std::string, std::string>> files() const = 0;
  /// The mapping's lines for this stream after `clock_offset` (file, format, columns or rigid
  /// body), indented by four spaces.
  virtual std::string mapping() const = 0;
  /// Samples written.
  virtual std::size_t samples() const = 0;
};

/// Noise of the motion capture: angle_noise rad on each Euler angle, position_noise m on each
/// coordinate of the body and its markers.
std::unique_ptr<LayoutWriter> motive_layout(const std::string& stem, double rate, const MotiveLayoutModel& m,
                                            double angle_noise, double position_noise);
/// Noise of the force sensor: force_noise N on Fx, Fy, Fz and 0.02 m * force_noise N m on the
/// torques; outliers of +-outlier_size N on force_normal and force_lateral in outlier_fraction
/// of the samples.
std::unique_ptr<LayoutWriter> ati_demo_layout(const std::string& stem, double rate, double force_noise,
                                              double outlier_fraction, double outlier_size);
/// Noise of the logged commands: command_noise N (thrust), N m (torques).
std::unique_ptr<LayoutWriter> ulog2csv_layout(const std::string& stem, const Ulog2csvLayoutModel& m, double command_noise);

}  // namespace wallpush::sensors
