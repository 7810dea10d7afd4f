#include "cli/bench_scenarios.h"

#include <fstream>

#include "tracked_planner/planning/real_scan_scenarios.h"

namespace tracked_planner::cli {

std::string defaultRealScanPath() {
  return std::string(TP_SOURCE_DIR) + "/../shared/data/" + planning::kRealScanFile;
}

planning::LoadedScenario loadBenchScenario(const std::string& name,
                                           const std::string& real_scan_path) {
  if (planning::isRealScanScenario(name)) {
    return planning::loadRealScanScenario(name, real_scan_path);
  }
  return planning::loadScenario(name);
}

std::vector<std::string> allBenchScenarios(const std::string& real_scan_path) {
  std::vector<std::string> names = planning::scenarioNames();
  if (std::ifstream(real_scan_path).good()) {
    const std::vector<std::string> real = planning::realScanScenarioNames();
    names.insert(names.end(), real.begin(), real.end());
  }
  return names;
}

}  // namespace tracked_planner::cli
