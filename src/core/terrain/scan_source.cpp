#include "tracked_planner/terrain/scan_source.h"

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/scan_simulator.h"

namespace tracked_planner::terrain {

bool isScanSource(const std::string& source) {
  return source.rfind(kScanPrefix, 0) == 0;
}

pcl::PointCloud<pcl::PointXYZ> loadScanCloud(const std::string& source) {
  if (!isScanSource(source)) {
    throw Error(Status::kInvalidInput, "'" + source + "' is not a scan: source");
  }
  std::string rest = source.substr(std::string(kScanPrefix).size());
  std::string params;
  // The settings segment is the first one when it holds a key=value pair.
  const auto colon = rest.find(':');
  const std::string first = rest.substr(0, colon);
  if (first.find('=') != std::string::npos) {
    if (colon == std::string::npos) {
      throw Error(Status::kInvalidInput, "scan: settings '" + first + "' name no map after them");
    }
    params = first;
    rest = rest.substr(colon + 1);
  }
  if (rest.empty()) throw Error(Status::kInvalidInput, "scan: names no map");
  if (isScanSource(rest)) throw Error(Status::kInvalidInput, "scan: of a scan is not supported");
  const ScanSettings settings = parseScanSettings(params);
  MapLoadOptions world;
  world.resolution = settings.spacing;
  world.condition = false;  // the scan is of the map as recorded
  return simulateScan(*loadMap(rest, world), settings);
}

}  // namespace tracked_planner::terrain
