#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::traversability {
namespace {

TEST(TraversabilitySettings, DefaultsAreValid) {
  EXPECT_NO_THROW(validate(TraversabilitySettings{}));
}

TEST(TraversabilitySettings, ConfigFileMatchesDefaults) {
  const auto s =
      loadTraversabilitySettings(std::string(TP_SOURCE_DIR) + "/config/traversability.yaml");
  const TraversabilitySettings d;
  EXPECT_EQ(s.normal_radius, d.normal_radius);
  EXPECT_EQ(s.unknown_is_free, d.unknown_is_free);
  EXPECT_EQ(s.edge_radius_voxels, d.edge_radius_voxels);
  EXPECT_EQ(s.lookup_max_distance, d.lookup_max_distance);
  EXPECT_EQ(s.min_support, d.min_support);
  EXPECT_EQ(s.min_obstacle_voxels, d.min_obstacle_voxels);
  EXPECT_EQ(s.max_gap, d.max_gap);
}

TEST(TraversabilitySettings, YamlOverridesAndRejects) {
  auto parse = [](const std::string& text) {
    return traversabilitySettingsFromYaml(YAML::Load(text));
  };
  const auto s = parse("gap_weight: 0.3\nunknown_is_free: false\nmin_normal_neighbours: 6");
  EXPECT_EQ(s.gap_weight, 0.3);
  EXPECT_FALSE(s.unknown_is_free);
  EXPECT_EQ(s.min_normal_neighbours, 6);
  EXPECT_THROW(parse("gap_weight: -1"), Error);
  EXPECT_THROW(parse("gap_weight: .nan"), Error);
  EXPECT_THROW(parse("flat_slope_deg: 95"), Error);
  EXPECT_THROW(parse("no_such_key: 1"), Error);
  EXPECT_THROW(parse("gap_weight: abc"), Error);
  EXPECT_THROW(parse("preferred_clearance: 0.3"), Error);  // below min_clearance
  EXPECT_THROW(parse("max_step: 0.1"), Error);             // a robot limit
  EXPECT_THROW(parse("max_gap: 0.3"), Error);              // a robot limit
  EXPECT_THROW(parse("[1, 2]"), Error);
  try {
    parse("normal_radius: 0");
    FAIL() << "expected a throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("normal_radius"), std::string::npos);
  }
  EXPECT_THROW(loadTraversabilitySettings("/nonexistent/traversability.yaml"), Error);
}

}  // namespace
}  // namespace tracked_planner::traversability
