// tests/core/test_loaders.cpp: the YAML loaders on inputs the fuzzers found (tests/fuzz/regressions):
// an InputError naming the key, never yaml-cpp's YAML::InvalidNode or a
// std::filesystem::filesystem_error (which the program reports as an I/O failure, exit 1,
// without file or key).
#include <gtest/gtest.h>

#include <string>

#include "wallpush/scenario.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush {
namespace {

TEST(YamlReader, MissingChildMapIsAnInputErrorNamingTheKey) {
  const YAML::Node root = load_yaml_text("a: 1\nb: {c: 2}\n", "text");
  const YamlOrigin origin{"f.yaml", {}};
  const MapReader r(root, origin, "top");
  try {
    r.map("absent");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.yaml");
    EXPECT_EQ(e.key(), "top.absent");
    EXPECT_NE(e.problem().find("missing"), std::string::npos) << e.problem();
  }
  EXPECT_EQ(r.map("b").number("c", 0, 0, 10), 2.0);
}

TEST(YamlReader, ReaderOnAMissingNodeIsAnInputError) {
  const YAML::Node root = load_yaml_text("a: 1\n", "text");
  const YamlOrigin origin{"f.yaml", {}};
  const YAML::Node missing = static_cast<const YAML::Node&>(root)["nothing"];
  ASSERT_FALSE(missing.IsDefined());
  try {
    MapReader r(missing, origin, "nothing");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "nothing");
    EXPECT_EQ(e.problem(), "is missing");
  }
}

TEST(ScenarioLoader, VehicleNameTooLongForTheFileSystemIsNotAFile) {
  // fs::exists() threw filesystem_error (ENAMETOOLONG) for a vehicle name of 300 characters.
  const std::string name(300, 'v');
  const YamlOrigin origin{"s.yaml", {}};
  try {
    parse_scenario(load_yaml_text("duration: 1\nvehicle: " + name + "\n", "text"), origin, "/tmp");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "vehicle");
    EXPECT_NE(e.problem().find("neither a built-in vehicle"), std::string::npos) << e.problem();
  }
}

TEST(VehicleLoader, DerivedInertiaThatUnderflowsIsRejected) {
  // arm_length 2.3e-320 m (positive, so valid) gives roll, pitch and yaw inertias of exactly
  // 0 kg m^2, then 1/I in the model: such a vehicle must be refused.
  const YamlOrigin origin{"v.yaml", {}};
  const auto parse = [&](const std::string& text) {
    return parse_scenario(load_yaml_text("vehicle:\n" + text, "text"), origin, "");
  };
  try {
    parse("  arm_length: 2.3e-320\n");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.inertia");
    EXPECT_NE(e.problem().find("roll inertia derived from the masses and lengths is 0.000000 kg m^2"), std::string::npos)
        << e.problem();
  }
  // Given inertias need no derivation: the same arm is accepted with them.
  const Scenario s = parse("  arm_length: 2.3e-320\n  inertia: {roll: 0.03, pitch: 0.03, yaw: 0.05}\n");
  EXPECT_EQ(inertias(s.vehicle).roll, 0.03);
  EXPECT_TRUE(vehicle_problem(VehicleParams{}).empty());
}

}  // namespace
}  // namespace wallpush
