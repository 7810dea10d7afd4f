#include "tracked_planner/planning/scenarios.h"

#include <cmath>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::planning {
namespace {

struct Definition {
  const char* name;
  const char* world;  // builtin spec without the prefix
  double goal_x;      // goal at (goal_x, 0) on the world's surface
  bool reverse;       // from the world's goal back to its start, heading -x
};

// The worlds' own conventional goals (x = 5 m) except flat-far, 10 m down the flat. The first
// six are the original suite; the rest are issue 17's features for the flippered robot.
constexpr Definition kSuite[] = {
    {"flat-far", "flat", 10.0, false},
    {"step", "step", 5.0, false},
    {"stairs", "stairs", 5.0, false},
    {"ramp-to-platform", "ramp", 5.0, false},
    {"rubble", "rubble", 5.0, false},
    {"two-level", "two_level", 5.0, false},
    {"stairs-up", "stairs:n=5,rise=0.17,run=0.28", 5.0, false},
    {"stairs-down", "stairs:n=5,rise=0.17,run=0.28", 5.0, true},
    {"step-25cm", "step:h=0.25", 5.0, false},
    {"gap-30cm", "gap:w=0.3", 5.0, false},
    {"rescue", "rescue", 5.0, false},
};

// Scenarios with a scanned twin (`NAME-scanned`): the world as a simulated lidar scan with
// centimetre noise and a tenth of the returns missing, conditioned as the planner's commands
// condition sensor maps.
constexpr const char* kScanned[] = {"flat-far",  "stairs-up", "stairs-down",
                                    "step-25cm", "gap-30cm",  "rescue"};
constexpr const char* kScanSuffix = "-scanned";
constexpr const char* kScanSettings = "noise=0.01,dropout=0.1,seed=1";

const Definition* find(const std::string& name) {
  for (const auto& d : kSuite) {
    if (name == d.name) return &d;
  }
  return nullptr;
}

bool hasScannedTwin(const std::string& name) {
  for (const char* n : kScanned) {
    if (name == n) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  for (const auto& d : kSuite)
    names.emplace_back(d.name);
  for (const char* n : kScanned)
    names.emplace_back(std::string(n) + kScanSuffix);
  return names;
}

LoadedScenario loadScenario(const std::string& name) {
  const std::string suffix = kScanSuffix;
  const bool scanned = name.size() > suffix.size() &&
                       name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                       hasScannedTwin(name.substr(0, name.size() - suffix.size()));
  const Definition* d = find(scanned ? name.substr(0, name.size() - suffix.size()) : name);
  if (!d) {
    std::string known;
    for (const auto& n : scenarioNames())
      known += (known.empty() ? "" : ", ") + n;
    throw Error(Status::kInvalidInput, "unknown scenario '" + name + "' (known: " + known + ")");
  }
  LoadedScenario loaded;
  Scenario& s = loaded.scenario;
  s.name = name;
  s.map = std::string("builtin:") + d->world;
  const terrain::BuiltinWorld world = terrain::makeBuiltinWorld(d->world, s.resolution);
  loaded.map = world.tree;
  s.start = world.start;
  s.goal = world.goal;
  s.goal.x() = d->goal_x;
  if (d->reverse) {  // the world's goal is on its surface: start there, end at its start
    s.start = Eigen::Vector4d(world.goal.x(), world.goal.y(), world.goal.z(), M_PI);
    s.goal = world.start.head<3>();
  }
  if (scanned) {
    s.map = std::string("scan:") + kScanSettings + ":" + s.map;
    terrain::MapLoadOptions options;
    options.resolution = s.resolution;
    options.condition = true;
    loaded.map = terrain::loadMap(s.map, options);
  }
  return loaded;
}

}  // namespace tracked_planner::planning
