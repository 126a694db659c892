// wallpush/logs/formats/ulog.hpp: the raw PX4 ULog reader (`format: ulog`, one .ulg file; a
// stream names a topic as ulog2csv names its files, `<topic>_<multi_id>`, and its fields as
// ulog2csv names its columns: `timestamp`, `q[0]`, `parent.child`; time in us).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "wallpush/logs/formats/raw_table.hpp"

namespace wallpush::logs::detail {

/// One subscription of a ULog file (an 'A' message): a topic instance and, when decoded, its data.
struct UlogTopic {
  std::string name;                     ///< the format (message) name, e.g. vehicle_attitude
  int multi_id = 0;                     ///< the instance
  std::vector<std::string> columns;     ///< flattened field names, ulog2csv style (no padding)
  std::vector<std::vector<double>> cols;///< per column, one value per data message (decoded topics only)
  std::size_t samples = 0;              ///< data messages read (decoded or not)
  std::uint64_t first_us = 0, last_us = 0;  ///< timestamp field of the first and last sample, us
  /// The key a mapping uses, as ulog2csv names the topic's file: "vehicle_attitude_0".
  std::string key() const { return name + "_" + std::to_string(multi_id); }
};

/// A logged string ('L', or 'C' without its tag): level (ASCII '0'..'7'), time in us and text.
struct UlogString {
  int level = 0;
  std::uint64_t timestamp_us = 0;
  std::string text;
};

/// What a ULog file holds: header, flags, info, parameters, topics and the data section's counts.
struct UlogFile {
  int version = 0;
  std::uint64_t start_us = 0;                  ///< header timestamp: start of logging, us
  bool appended = false;                       ///< incompat flag "data appended" set
  std::vector<std::uint64_t> appended_offsets; ///< the non-zero appended-data offsets, bytes
  std::map<std::string, std::string> info;     ///< 'I' messages: field name -> value (numbers as text)
  std::map<std::string, std::vector<std::string>> multi_info;  ///< 'M' messages, continuations joined
  std::map<std::string, double> parameters;    ///< 'P' messages (last value wins)
  std::vector<std::string> formats;            ///< names of the 'F' definitions, file order
  std::vector<UlogTopic> topics;               ///< every subscription, file order
  std::vector<UlogString> logged;              ///< 'L' and 'C' messages, file order
  std::size_t dropouts = 0, syncs = 0, unknown_messages = 0;
  double dropout_s = 0;                        ///< sum of the dropout durations, s
  std::vector<std::string> notes;              ///< remarks (a cut-off last message, skipped types)

  /// The topic with that key ("vehicle_attitude_0"), or nullptr.
  const UlogTopic* topic(const std::string& key) const;
};

/// Reads a ULog file; only the topics whose key is in `decode` ("*" alone: every topic) keep
/// their values (others are counted). Throws InputError naming the file and byte offset of
/// anything malformed, truncated, inconsistent or over the reader's limits.
UlogFile read_ulog(const std::string& file, const std::vector<std::string>& decode = {"*"});

/// A decoded topic of `u` as a RawTable (its columns moved out of `topic`; time key
/// `timestamp`, in us; the file's ULog version and notes).
RawTable ulog_topic_table(const UlogFile& u, UlogTopic&& topic);

/// One topic of a ULog file as a RawTable for the stream mapping (time key `timestamp`, in us).
RawTable read_ulog_topic(const std::string& file, const std::string& topic);

}  // namespace wallpush::logs::detail
