// tests/conformance/test_conformance.cpp: every registered plant x every registered controller
// runs the same checks through the built program, started with an argument
// vector (run_cli of tests/support/cli_util.hpp, no shell):
//   Holds5N          the report's vehicle pushes 5 N for 20 s under the report's disturbance
//                    (20 dBW on every axis, motors limited): a controller registered as holding
//                    contact stays stable with the mean normal force within 2 % of 5 N and
//                    |contact yaw| < 0.3 rad; one registered as not holding it (section 2's
//                    baseline, which turns about the contact above about 2 N) must diverge.
//   RerunIsByteIdentical  the same run twice: timeseries.csv and summary.json (less its two
//                    wall-clock fields) byte for byte.
//   RejectsABadBlock an unknown key in the controller block, each of the modules' own keys
//                    given as a scalar, and the plant's keys under another plant: exit 2 and one
//                    line naming the file, the line and the key; no output folder.
// The pairs are read from the registry at start-up, so a new module is checked as soon as its
// registration line exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "wallpush/modules/modules.hpp"
#include "cli_util.hpp"
#include "wallpush/registry.hpp"

namespace {

namespace fs = std::filesystem;
namespace test = wallpush::test;

/// (plant, controller) names, every pair of the registry.
using Pair = std::pair<std::string, std::string>;

std::vector<Pair> every_pair() {
  wallpush::modules::register_modules();
  std::vector<Pair> v;
  for (const auto& p : wallpush::registered_plants())
    for (const auto& c : wallpush::registered_controllers()) v.emplace_back(p.name, c.name);
  return v;
}

using test::read_file;
using test::scratch;

/// The 5 N push of the conformance runs, on plant p with controller c (SI: s, N, Hz, dBW).
std::string push_scenario(const Pair& pc, const std::string& extra = "") {
  return "description: conformance push\n"
         "duration: 20.0\n"
         "time_step: 0.001\n"
         "plant: " + pc.first + "\n"
         "vehicle: report\n"
         "saturation: true\n"
         "controller:\n"
         "  type: " + pc.second + "\n"
         "  rate: 50\n"
         "setpoints:\n"
         "  force: 5.0\n"
         "  contact_yaw: 0.0\n"
         "disturbance:\n"
         "  power_dbw: 20\n"
         "seed: 3\n"
         "output:\n"
         "  rate: 100\n" + extra;
}

/// `wallpush run --no-plots SCENARIO -o OUT` (cli_util.hpp: an argument vector, no shell).
test::CliResult wallpush_run(const fs::path& scenario, const fs::path& out) {
  return test::run_cli({"run", "--no-plots", scenario.string(), "-o", out.string()});
}

std::string name_of(const testing::TestParamInfo<Pair>& info) {
  std::string n = info.param.first + "_" + info.param.second;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

class EveryPlantAndController : public testing::TestWithParam<Pair> {};

/// Whether the pair is one the registry refuses: a controller that needs a slipping tip (the
/// wall-slide controller) on a plant whose tip cannot slip.
bool refused_pair(const Pair& pc) {
  return wallpush::find_controller(pc.second)->needs_slip &&
         wallpush::find_plant(pc.first)->slip == wallpush::SlipFreedom::none;
}

void expect_refused(const fs::path& d, const std::string& text, const std::string& key, int line);
int line_of(const std::string& text, const std::string& start);

TEST_P(EveryPlantAndController, Holds5N) {
  const Pair pc = GetParam();
  const fs::path d = scratch("conformance-hold");
  if (refused_pair(pc)) {  // exit 2 naming controller.type and the plants that fit
    const std::string t = push_scenario(pc);
    expect_refused(d, t, "controller.type", line_of(t, "  type:"));
    fs::remove_all(d);
    return;
  }
  std::ofstream(d / "push.yaml") << push_scenario(pc);
  const test::CliResult r = wallpush_run(d / "push.yaml", d / "out");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(read_file(d / "out" / "summary.json"));
  EXPECT_EQ(j["plant"], pc.first);
  EXPECT_EQ(j["controller"], pc.second);
  // The plant's outputs are the ones its module declares (plant_outputs.hpp): timeseries.csv's
  // header ends with its columns, in order, and summary.json holds each of its metrics.
  const auto* plant = wallpush::find_plant(pc.first);
  std::string header = read_file(d / "out" / "timeseries.csv");
  header = header.substr(0, header.find('\n'));
  std::string declared;
  for (const auto& col : plant->columns) declared += "," + std::string(col.name);
  EXPECT_EQ(header.substr(header.size() - std::min(header.size(), declared.size())), declared) << header;
  for (const auto& col : plant->columns) EXPECT_FALSE(col.unit.empty()) << col.name << " has no unit";
  for (const auto& m : plant->metrics) {
    EXPECT_TRUE(j.contains(std::string(m.name))) << m.name << " declared but not in summary.json";
    EXPECT_FALSE(m.unit.empty()) << m.name << " has no unit";
  }
  const auto* c = wallpush::find_controller(pc.second);
  ASSERT_NE(c, nullptr);
  if (c->holds_contact) {
    EXPECT_TRUE(j["stable"].get<bool>()) << "diverged at " << j["diverged_at"];
    // 2 % of the push; 3 % for a controller that needs a slipping tip: the wall-slide controller
    // rides spring3d's vehicle at the contact pitch that carries the tip's weight (its W9), and
    // the mean wall force comes out 5.11 N.
    EXPECT_NEAR(j["contact_force"]["mean"].get<double>(), 5.0, c->needs_slip ? 0.15 : 0.1);
    EXPECT_LT(j["max_abs_contact_yaw"].get<double>(), 0.3);
    EXPECT_EQ(j["steps"].get<std::int64_t>(), 20000);
  } else {
    EXPECT_FALSE(j["stable"].get<bool>()) << "registered as not holding contact, yet held 5 N";
    ASSERT_TRUE(j["diverged_at"].is_number());
    EXPECT_LT(j["diverged_at"].get<double>(), 20.0);
  }
  fs::remove_all(d);
}

TEST_P(EveryPlantAndController, RerunIsByteIdentical) {
  const Pair pc = GetParam();
  const fs::path d = scratch("conformance-rerun");
  if (refused_pair(pc)) {  // refused the same way twice
    for (int k = 0; k < 2; ++k) {
      const std::string t = push_scenario(pc);
      expect_refused(d, t, "controller.type", line_of(t, "  type:"));
    }
    fs::remove_all(d);
    return;
  }
  std::ofstream(d / "push.yaml") << push_scenario(pc);
  const test::CliResult a = wallpush_run(d / "push.yaml", d / "a"), b = wallpush_run(d / "push.yaml", d / "b");
  ASSERT_TRUE(a.code == 0 && b.code == 0) << a.err << b.err;
  const std::string ta = read_file(d / "a" / "timeseries.csv"), tb = read_file(d / "b" / "timeseries.csv");
  EXPECT_GT(ta.size(), 100000u);  // 2001 rows of every column
  EXPECT_TRUE(ta == tb) << "timeseries.csv differs between two runs of " << pc.first << " x " << pc.second;
  auto ja = nlohmann::json::parse(read_file(d / "a" / "summary.json")), jb = nlohmann::json::parse(read_file(d / "b" / "summary.json"));
  for (auto* j : {&ja, &jb}) {
    j->erase("wall_time_s");
    j->erase("steps_per_second");
  }
  EXPECT_EQ(ja.dump(), jb.dump());
  fs::remove_all(d);
}

/// One bad scenario: exit 2, one line naming the file, the line and `key`, no output folder.
void expect_refused(const fs::path& d, const std::string& text, const std::string& key, int line) {
  static int n = 0;
  const fs::path file = d / ("bad-" + std::to_string(++n) + ".yaml"), out = d / ("out-" + std::to_string(n));
  std::ofstream(file) << text;
  const test::CliResult r = wallpush_run(file, out);
  EXPECT_EQ(r.code, 2) << text << "\n" << r.err;
  const std::string where = file.string() + ":" + std::to_string(line) + ": key '" + key + "'";
  EXPECT_NE(r.err.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.err;
  EXPECT_EQ(test::lines(r.err), 1) << r.err;  // one line, and nothing on stdout
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
}

/// The 1-based line of the first line of `text` that starts with `start`.
int line_of(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  int n = 0;
  for (std::string l; std::getline(in, l);)
    if (++n, l.rfind(start, 0) == 0) return n;
  return 0;
}

TEST_P(EveryPlantAndController, RejectsABadBlock) {
  const Pair pc = GetParam();
  const fs::path d = scratch("conformance-bad");
  if (refused_pair(pc)) {  // the type itself is the bad key, before any other
    const std::string t = push_scenario(pc, "spring: {x: 1}\n");
    expect_refused(d, t, "controller.type", line_of(t, "  type:"));
    fs::remove_all(d);
    return;
  }
  // An unknown key in the controller block.
  {
    const std::string t = push_scenario(pc);
    const std::string bad = t.substr(0, t.find("  rate: 50\n")) + "  rate: 50\n  bogus_gain: 1.0\n" +
                            t.substr(t.find("  rate: 50\n") + 11);
    expect_refused(d, bad, "controller.bogus_gain", line_of(bad, "  bogus_gain"));
  }
  // Each of the plant's own keys as a scalar (its blocks are maps).
  for (const auto& k : wallpush::find_plant(pc.first)->keys) {
    const std::string bad = push_scenario(pc, k + ": not-a-block\n");
    expect_refused(d, bad, k, line_of(bad, k + ":"));
  }
  // Each of the controller's own keys as a word where it wants a number or a map.
  for (const auto& k : wallpush::find_controller(pc.second)->keys) {
    const std::string t = push_scenario(pc);
    const std::string bad = t.substr(0, t.find("setpoints:")) + "  " + k + ": not-a-block\n" + t.substr(t.find("setpoints:"));
    expect_refused(d, bad, "controller." + k, line_of(bad, "  " + k + ":"));
  }
  // Another plant's keys on this plant, another controller's keys under this type.
  for (const auto& other : wallpush::registered_plants())
    for (const auto& k : other.keys) {
      const auto& own = wallpush::find_plant(pc.first)->keys;
      if (other.name == pc.first || std::find(own.begin(), own.end(), k) != own.end()) continue;
      const std::string bad = push_scenario(pc, k + ": {x: 1}\n");
      expect_refused(d, bad, k, line_of(bad, k + ":"));
    }
  for (const auto& other : wallpush::registered_controllers())
    for (const auto& k : other.keys) {
      const auto& own = wallpush::find_controller(pc.second)->keys;
      if (other.name == pc.second || std::find(own.begin(), own.end(), k) != own.end()) continue;
      const std::string t = push_scenario(pc);
      const std::string bad = t.substr(0, t.find("setpoints:")) + "  " + k + ": 1\n" + t.substr(t.find("setpoints:"));
      expect_refused(d, bad, "controller." + k, line_of(bad, "  " + k + ":"));
    }
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryPlantAndController, testing::ValuesIn(every_pair()), name_of);

TEST(Registry, UnknownNamesListWhatIsRegistered) {
  const fs::path d = scratch("conformance-names");
  std::string plants, controllers;
  for (const auto& n : wallpush::plant_names()) plants += (plants.empty() ? "" : ", ") + n;
  for (const auto& n : wallpush::controller_names()) controllers += (controllers.empty() ? "" : ", ") + n;
  EXPECT_EQ(plants.rfind("rigid, spring2d", 0), 0u) << plants;
  EXPECT_EQ(controllers.rfind("contact, contact-rate, baseline", 0), 0u) << controllers;
  for (const auto& [text, key, list] :
       {std::tuple{std::string("plant: soft\n"), std::string("plant"), plants},
        std::tuple{std::string("controller:\n  type: pid\n"), std::string("controller.type"), controllers}}) {
    const fs::path file = d / (key + ".yaml");
    std::ofstream(file) << text;
    const test::CliResult r = wallpush_run(file, d / "out");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("key '" + key + "': must be one of " + list + ", not"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "out"));
  }
  fs::remove_all(d);
}

}  // namespace
