// tests/logs/test_ros_bags.cpp: rosbag2 sqlite3 bags (sqlite_bag.hpp) on the real recordings of
// the real files folder: the quadrotor flying into a wall (contact/mav_contact_lcs, bag format
// version 5) checked against its metadata.yaml and against the PlotJuggler CSVs its authors
// exported from the same bag, and the TU Delft aerial manipulator's bag with PX4 types; damaged
// and foreign files refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "real_files.hpp"
#include "cli_util.hpp"
#include "wallpush/error.hpp"
#include "wallpush/logs/ros/cdr.hpp"
#include "wallpush/logs/ros/sqlite_bag.hpp"

namespace {

using namespace wallpush::logs::ros;
using wallpush::InputError;
using wallpush::fit::test::real;

/// The numbers of one decoded message by path.
struct Message : CdrVisitor {
  std::map<std::string, double> numbers;
  void number(std::string_view p, double v) override { numbers[std::string(p)] = v; }
};

/// Every message of `topic` decoded with the built-in definitions, with its receive time (ns).
std::vector<std::pair<std::int64_t, Message>> messages(const SqliteBag& bag, const std::string& topic) {
  const MessageDef* def = builtin_definitions().find(bag.info().topic(topic)->type);
  EXPECT_NE(def, nullptr);
  std::vector<std::pair<std::int64_t, Message>> out;
  bag.for_each(topic, [&](std::int64_t t, std::span<const std::uint8_t> bytes) {
    Message m;
    decode_cdr(bytes, *def, builtin_definitions(), m);
    out.emplace_back(t, std::move(m));
  });
  return out;
}

/// The rows of a CSV file as text cells.
std::vector<std::vector<std::string>> csv_rows(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

const char* const kRuns[] = {"run02", "run12", "run15", "run24"};

// Topics, types and counts of every run's bag as metadata.yaml lists them, counted in the
// database; the bag's start is its first message.
TEST(RosBagReal, MavContactBagsAgreeWithTheirMetadata) {
  SKIP_WITHOUT_REALFILES();
  for (const char* run : kRuns) {
    SCOPED_TRACE(run);
    const SqliteBag bag(real(std::string("contact/mav_contact_lcs/") + run));
    const BagInfo& b = bag.info();
    EXPECT_EQ(b.version, 5);
    EXPECT_EQ(b.storage, "sqlite3");
    ASSERT_GE(b.topics.size(), 5u);  // 6 in run02, 5 in the others, as their metadata.yaml lists
    std::int64_t first = INT64_MAX, last = INT64_MIN;
    for (const BagTopic& t : b.topics) {
      EXPECT_NE(t.metadata_messages, -1) << t.name << " is not in metadata.yaml";
      EXPECT_EQ(static_cast<std::int64_t>(t.messages), t.metadata_messages) << t.name;
      EXPECT_EQ(t.serialization_format, "cdr");
      if (t.messages) first = std::min(first, t.first_ns), last = std::max(last, t.last_ns);
    }
    EXPECT_EQ(first, b.start_ns);
    EXPECT_EQ(last - first, b.duration_ns);
    EXPECT_EQ(b.topic("/bota_serial/wrench_stamped")->type, "geometry_msgs/msg/WrenchStamped");
    EXPECT_EQ(b.topic("/vrpn_mocap/RigidBody1/pose")->type, "geometry_msgs/msg/PoseStamped");
    ASSERT_EQ(b.notes.size(), 1u);  // metadata.yaml names the .db3 by its original name
    EXPECT_NE(b.notes[0].find("bag.db3"), std::string::npos);
  }
}

// The F/T sensor stamps its messages on its own clock: 100,227 to 100,229 s behind the
// recording computer's receive times; the motion capture's stamps are the computer's.
TEST(RosBagReal, TheWrenchClockLagsTheReceiveClockBy100228Seconds) {
  SKIP_WITHOUT_REALFILES();
  for (const char* run : kRuns) {
    SCOPED_TRACE(run);
    const SqliteBag bag(real(std::string("contact/mav_contact_lcs/") + run));
    const auto lag = [&](const std::string& topic) {
      std::vector<double> d;
      for (const auto& [t, m] : messages(bag, topic))
        d.push_back(1e-9 * static_cast<double>(t - std::llround(m.numbers.at("header/stamp/sec")) * 1000000000 -
                                               std::llround(m.numbers.at("header/stamp/nanosec"))));
      std::sort(d.begin(), d.end());
      return d[d.size() / 2];
    };
    const double wrench = lag("/bota_serial/wrench_stamped"), pose = lag("/vrpn_mocap/RigidBody1/pose");
    EXPECT_GT(wrench, 100227.0);
    EXPECT_LT(wrench, 100229.0);
    EXPECT_LT(std::abs(pose), 0.05);
  }
}

// The authors' PlotJuggler export of the same bag: each of its rows is one of the bag's
// messages (found by its header stamp, exactly), every field equal to the printed 9 decimals.
TEST(RosBagReal, DecodedMessagesEqualThePlotJugglerExportOfTheSameBag) {
  SKIP_WITHOUT_REALFILES();
  const SqliteBag bag(real("contact/mav_contact_lcs/run02"));
  std::map<std::pair<std::int64_t, std::int64_t>, Message> by_stamp;
  for (auto& [t, m] : messages(bag, "/bota_serial/wrench_stamped"))
    by_stamp[{std::llround(m.numbers.at("header/stamp/sec")), std::llround(m.numbers.at("header/stamp/nanosec"))}] = m;
  const auto rows = csv_rows(real("contact/mav_contact_lcs/run02/wrench.csv"));
  ASSERT_GT(rows.size(), 1000u);
  const std::string prefix = "/bota_serial/wrench_stamped/";
  std::size_t matched = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> cell;
    for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) cell[rows[0][c]] = rows[r][c];
    const std::int64_t sec = std::llround(std::stod(cell.at(prefix + "header/stamp/sec")));
    const std::int64_t nsec = std::llround(std::stod(cell.at(prefix + "header/stamp/nanosec")));
    const auto it = by_stamp.find({sec, nsec});
    if (it == by_stamp.end()) continue;
    ++matched;
    for (const char* f : {"wrench/force/x", "wrench/force/y", "wrench/force/z", "wrench/torque/x", "wrench/torque/y",
                          "wrench/torque/z"})
      EXPECT_NEAR(it->second.numbers.at(f), std::stod(cell.at(prefix + f)), 5.1e-10) << "row " << r << " " << f;
  }
  EXPECT_EQ(matched, rows.size() - 1) << "rows of the export with no message of that stamp in the bag";
  EXPECT_EQ(by_stamp.size(), 1894u);
}

// A bag of a PX4 vehicle with its own types: listed with counts, the standard types decoded.
TEST(RosBagReal, TheTuDelftBagListsItsPx4Topics) {
  SKIP_WITHOUT_REALFILES();
  const SqliteBag bag(real("ros2/ats_killed_on_contact"));
  const BagInfo& b = bag.info();
  EXPECT_EQ(b.version, 5);
  EXPECT_EQ(b.messages, 8971u);
  std::uint64_t from_meta = 0;
  for (const BagTopic& t : b.topics) {
    EXPECT_EQ(static_cast<std::int64_t>(t.messages), t.metadata_messages) << t.name;
    from_meta += static_cast<std::uint64_t>(std::max<std::int64_t>(t.metadata_messages, 0));
  }
  EXPECT_EQ(from_meta, 8971u);
  EXPECT_TRUE(b.notes.empty());  // metadata.yaml names the file that is there
}

TEST(RosBag, DamagedAndForeignFilesAreRefusedInOneLine) {
  const auto dir = wallpush::test::scratch("ros-bag-damaged");
  const auto refused = [](const std::string& path) -> std::string {
    try {
      SqliteBag b(path);
    } catch (const InputError& e) {
      return std::string(e.what()) + " [key " + e.key() + "]";
    }
    return "accepted";
  };
  std::ofstream(dir / "not.db3") << "this is not a database, only text\n";
  EXPECT_NE(refused((dir / "not.db3").string()).find("not.db3"), std::string::npos);
  EXPECT_NE(refused((dir / "absent.db3").string()).find("does not exist"), std::string::npos);
  std::filesystem::create_directories(dir / "mcapbag");
  std::ofstream(dir / "mcapbag" / "metadata.yaml") << "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n";
  const std::string mcap = refused((dir / "mcapbag").string());
  EXPECT_NE(mcap.find("storage_identifier"), std::string::npos) << mcap;
  std::filesystem::create_directories(dir / "future");
  std::ofstream(dir / "future" / "metadata.yaml") << "rosbag2_bagfile_information:\n  version: 12\n";
  const std::string future = refused((dir / "future").string());
  EXPECT_NE(future.find("version 12"), std::string::npos) << future;
  std::filesystem::create_directories(dir / "empty");
  EXPECT_NE(refused((dir / "empty").string()).find("no .db3"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
