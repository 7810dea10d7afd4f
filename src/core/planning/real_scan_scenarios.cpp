#include "tracked_planner/planning/real_scan_scenarios.h"

#include <fstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::planning {
namespace {

struct Pair {
  const char* name;
  double start[4];  // x, y, ground z, yaw
  double goal[3];
};

// Ground the graph calls flat or sloped and the scan covers densely (not the scanning robot's
// own blind spot at the origin: "no ground under the start pose"). The first is the pair the
// heuristic benchmark uses: 9.4 m over the gently falling open part of the site, turning right
// by about 30 degrees on the way; the others go farther (14 m), back the other way, and
// along the eastern edge of the open ground past the trees.
constexpr Pair kPairs[] = {
    {"real-scan", {2.0, 0.0, 0.1, 0.0}, {10.0, -5.0, -0.3}},
    {"real-scan-far", {2.0, 0.0, 0.1, 0.0}, {12.0, -9.0, -0.4}},
    {"real-scan-back", {13.0, -11.0, -0.4, 2.36}, {4.0, -2.0, 0.0}},
    {"real-scan-east", {7.0, -1.0, 0.6, -1.2}, {13.0, -11.0, -0.4}},
};

const Pair* find(const std::string& name) {
  for (const auto& p : kPairs) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> realScanScenarioNames() {
  std::vector<std::string> names;
  for (const auto& p : kPairs)
    names.emplace_back(p.name);
  return names;
}

bool isRealScanScenario(const std::string& name) {
  return find(name) != nullptr;
}

LoadedScenario loadRealScanScenario(const std::string& name, const std::string& scan_path) {
  const Pair* pair = find(name);
  if (pair == nullptr) {
    throw Error(Status::kInvalidInput, "unknown real-scan scenario '" + name + "'");
  }
  if (!std::ifstream(scan_path).good()) {
    throw Error(Status::kInvalidInput, "scenario '" + name + "': no scan at " + scan_path);
  }
  LoadedScenario loaded;
  Scenario& s = loaded.scenario;
  s.name = name;
  s.map = scan_path;
  // The scan is downsampled at 0.1 m: finer voxels would only leave holes between points.
  s.resolution = 0.1;
  // Start z near the ground: the planner places the start on the nearest surface.
  s.start = Eigen::Vector4d(pair->start[0], pair->start[1], pair->start[2], pair->start[3]);
  s.goal = Eigen::Vector3d(pair->goal[0], pair->goal[1], pair->goal[2]);
  s.goal_radius = 0.5;
  terrain::MapLoadOptions options;
  options.resolution = s.resolution;
  options.condition = true;  // as the planner's commands load sensor maps
  loaded.map = terrain::loadMap(scan_path, options);
  return loaded;
}

}  // namespace tracked_planner::planning
