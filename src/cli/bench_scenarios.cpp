#include "cli/bench_scenarios.h"

#include <fstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::cli {

std::string defaultRealScanPath() {
  return std::string(TP_SOURCE_DIR) + "/../shared/data/tvs_scan_0000_ds0.1.pcd";
}

planning::LoadedScenario loadBenchScenario(const std::string& name,
                                           const std::string& real_scan_path) {
  if (name != kRealScanScenario) return planning::loadScenario(name);
  if (!std::ifstream(real_scan_path).good()) {
    throw Error(Status::kInvalidInput, "scenario '" + name + "': no scan at " + real_scan_path);
  }
  planning::LoadedScenario loaded;
  planning::Scenario& s = loaded.scenario;
  s.name = name;
  s.map = real_scan_path;
  // The scan is downsampled at 0.1 m: finer voxels would only leave holes between points.
  s.resolution = 0.1;
  // Open flat ground 2 m ahead of the scanning robot (at the origin itself the scan holds
  // the robot's own returns and a blind spot, "no ground under the start pose") to the ground
  // near (10, -5) (z about -0.3), the goal the heuristic benchmark uses: 9.4 m over the open,
  // gently falling part of the site, starting heading +x as in the builtin worlds (so the
  // plan must turn right by about 30 degrees on the way).
  // z 0.1: the tops of the 0.1 m voxels there (a start z of 0 or 0.05 puts the robot inside
  // the terrain).
  s.start = Eigen::Vector4d(2.0, 0.0, 0.1, 0.0);
  s.goal = Eigen::Vector3d(10.0, -5.0, -0.3);
  s.goal_radius = 0.5;
  terrain::MapLoadOptions options;
  options.resolution = s.resolution;
  options.condition = true;  // as the planner's commands load sensor maps
  loaded.map = terrain::loadMap(real_scan_path, options);
  return loaded;
}

std::vector<std::string> allBenchScenarios(const std::string& real_scan_path) {
  std::vector<std::string> names = planning::scenarioNames();
  if (std::ifstream(real_scan_path).good()) names.emplace_back(kRealScanScenario);
  return names;
}

}  // namespace tracked_planner::cli
