#include "tracked_planner/planning/scenarios.h"

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {

struct Definition {
  const char* name;
  const char* world;  // builtin spec without the prefix
  double goal_x;      // goal at (goal_x, 0) on the world's surface
};

// The worlds' own conventional goals (x = 5 m) except flat-far, 10 m down the flat.
constexpr Definition kSuite[] = {
    {"flat-far", "flat", 10.0},        {"step", "step", 5.0},     {"stairs", "stairs", 5.0},
    {"ramp-to-platform", "ramp", 5.0}, {"rubble", "rubble", 5.0}, {"two-level", "two_level", 5.0},
};

}  // namespace

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  for (const auto& d : kSuite)
    names.emplace_back(d.name);
  return names;
}

LoadedScenario loadScenario(const std::string& name) {
  for (const auto& d : kSuite) {
    if (name != d.name) continue;
    LoadedScenario loaded;
    Scenario& s = loaded.scenario;
    s.name = d.name;
    s.map = std::string("builtin:") + d.world;
    const terrain::BuiltinWorld world = terrain::makeBuiltinWorld(d.world, s.resolution);
    loaded.map = world.tree;
    s.start = world.start;
    s.goal = world.goal;
    s.goal.x() = d.goal_x;
    return loaded;
  }
  std::string known;
  for (const auto& n : scenarioNames())
    known += (known.empty() ? "" : ", ") + n;
  throw Error(Status::kInvalidInput, "unknown scenario '" + name + "' (known: " + known + ")");
}

}  // namespace tracked_planner::planning
