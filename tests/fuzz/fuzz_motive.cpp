// tests/fuzz/fuzz_motive.cpp: libFuzzer target for the OptiTrack Motive CSV reader (key/value
// row, Type/Name/ID/quantity header rows, the Frame component row, blank cells for occlusions,
// length units, Euler angles): the input is the take file, read through fixed mappings (a
// rigid-body quaternion in Motive's Y-up frame, a rigid body by name (quaternion or Euler), a
// position with and without its type prefix).
#include "fuzz_logs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wallpush::fuzz::fuzz_stream_file("take.csv", R"(min_segment: 0.1
streams:
  body:
    file: take.csv
    format: motive
    quaternion: {w: Box/Rotation/W, x: Box/Rotation/X, y: Box/Rotation/Y, z: Box/Rotation/Z, frame: motive}
    columns:
      ee_y: {column: "Rigid Body/Box/Position/Z", scale: -1}
  rigid:
    file: take.csv
    format: motive
    rigid_body: Box
  marker:
    file: take.csv
    format: motive
    columns:
      ee_y: "Box:Marker1/Position/X"
)", data, size);
}
