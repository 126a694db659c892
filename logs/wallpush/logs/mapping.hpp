// wallpush/logs/mapping.hpp: the mapping YAML (`--map FILE`) that names a lab log's streams,
// their files, formats, clocks and columns:
//
//   rate: 1000            # Hz, common time base (default: the fastest stream's rate)
//   max_gap: 0.05         # s, a longer step in any stream splits the log (default 3 median steps)
//   min_segment: 0.2      # s, shorter gap-free pieces are left out
//   streams:
//     sensor:                                 # any name
//       file: ft.csv                          # relative to the mapping file
//       format: ati                           # csv | ulog2csv | ulog | ati | motive
//       topic: vehicle_attitude_0             # ulog only: <topic>_<multi_id>, as ulog2csv names its files
//       time: {column: sequence, unit: s}     # unit s|ms|us|ns; ati's "sequence" = RDT Sequence / rate
//       clock_offset: 0.012                   # s added to the stream's clock, or `estimate`
//       max_offset: 1.0                       # s, search range of an estimated offset
//       columns:
//         force_normal: {column: Fz, scale: -1, offset: 0}   # canonical = scale * cell + offset
//         force_lateral: Fx                                  # short form, scale 1
//       quaternion: {w: "q[0]", x: "q[1]", y: "q[2]", z: "q[3]", frame: frd, wall_yaw: 0}
//                                             # -> roll, pitch, contact_yaw (frame flu|frd|motive)
//       rigid_body: Box                       # motive only, instead of quaternion: a rigid body
//                                             # by name or ID, or {name: Box} | {id: 1D37FD05...},
//                                             # with wall_yaw; quaternion or Euler, any order
//                                             # -> roll, pitch, contact_yaw (Motive's Y-up frame)
//       rigid_body: {name: Box, contact_point: [1.2, 0.9, 0.0]}
//                                             # m, Motive's frame: the body's position also gives
//                                             # contact_pitch (the body's origin being the centre
//                                             # of mass; frames.hpp F4)
//
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace wallpush::logs {

/// One mapped column: canonical = scale * value + offset.
struct ColumnMap {
  std::string canonical, column;
  double scale = 1.0, offset = 0.0;
  int line = 0;  ///< line in the mapping file
};

/// Attitude given as a quaternion: columns and the frame convention.
struct QuaternionMap {
  std::string w, x, y, z;
  std::string frame = "flu";  ///< flu (z up, x forward), frd (NED/FRD, PX4), motive (Y up)
  double wall_yaw = 0.0;      ///< heading of the wall normal in that frame, rad
  int line = 0;
};

/// Attitude from a Motive rigid body (quaternion or Euler columns), chosen by name or by ID.
struct RigidBodyMap {
  std::string name, id;     ///< one of them is given; both equal for the short form (name or ID)
  double wall_yaw = 0.0;    ///< heading of the wall normal in Motive's frame, rad
  std::optional<std::array<double, 3>> contact_point;  ///< m, Motive's frame: contact_pitch from the position
  int line = 0;
};

/// One stream of the mapping.
struct StreamSpec {
  std::string name, file, format = "csv";
  std::string topic;               ///< ulog: the topic instance, "vehicle_attitude_0"
  std::string time_column = "t";  ///< "" = the format's own (Motive: "Time (Seconds)" or "Time")
  double time_unit = 1.0;          ///< s per unit of the time column
  double clock_offset = 0.0;       ///< s
  bool estimate_offset = false;
  double max_offset = 1.0;         ///< s
  std::vector<ColumnMap> columns;
  std::optional<QuaternionMap> quaternion;
  std::optional<RigidBodyMap> rigid_body;
  int line = 0;                    ///< line of the stream's key in the mapping
};

/// A mapping file.
struct Mapping {
  std::string file;
  double rate = 0;          ///< Hz, 0 = fastest stream's
  double max_gap = 0;       ///< s, 0 = 3 median steps per stream
  double min_segment = 0.2; ///< s
  std::vector<StreamSpec> streams;
};

/// Parses a mapping file strictly (unknown keys rejected with their line).
Mapping load_mapping(const std::string& path);

}  // namespace wallpush::logs
