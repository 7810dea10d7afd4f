#include "tracked_planner/terrain/scan_simulator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/column_runs.h"
#include "tracked_planner/terrain/world_spec.h"

namespace tracked_planner::terrain {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGroundBelowReach = 5.0;  // a downward face is seen only over ground this near

[[noreturn]] void fail(const std::string& why) {
  throw Error(Status::kInvalidInput, "scan: " + why);
}

// Draws from the raw engine output: std distributions differ between standard libraries, the
// engine's sequence does not, so a seed gives the same cloud everywhere.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double gaussian() {                  // Box-Muller, one of the pair
    const double u = 1.0 - uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * uniform());
  }

 private:
  std::mt19937_64 rng_;
};

// True if some occupied cell lies in column (x, y) at most `reach` cells below z.
bool groundBelow(const ColumnRuns& columns, int x, int y, int z, int reach) {
  for (const auto& [lo, hi] : columns.runs(x, y)) {
    if (hi < z && z - hi <= reach) return true;
  }
  return false;
}

// Sensor visibility of a free cell: octomap's ray keys (its DDA) from the sensor, each looked
// up in the columns. Keys beyond the octree's range cannot be reached from a sensor inside it.
class LineOfSight {
 public:
  LineOfSight(const octomap::OcTree& tree, const ColumnRuns& columns, const Eigen::Vector3d& sensor)
      : tree_(tree), columns_(columns), sensor_(sensor.x(), sensor.y(), sensor.z()) {}

  bool clear(const Eigen::Vector3d& target) {
    if (!tree_.computeRayKeys(sensor_, octomap::point3d(target.x(), target.y(), target.z()),
                              ray_)) {
      return false;
    }
    for (const octomap::OcTreeKey& k : ray_) {
      if (columns_.occupied(k[0], k[1], k[2])) return false;
    }
    return true;
  }

 private:
  const octomap::OcTree& tree_;
  const ColumnRuns& columns_;
  octomap::point3d sensor_;
  octomap::KeyRay ray_;
};

}  // namespace

void validateScanSettings(const ScanSettings& s) {
  auto finite_in = [](double v, double lo, double hi) {
    return std::isfinite(v) && v >= lo && v <= hi;
  };
  if (!finite_in(s.spacing, 1e-3, 1.0)) fail("spacing must lie in [0.001, 1] m");
  if (!finite_in(s.jitter, 0.0, 1.0)) fail("jitter must lie in [0, 1]");
  if (!finite_in(s.noise, 0.0, 1.0)) fail("noise must lie in [0, 1] m");
  if (!finite_in(s.dropout, 0.0, 1.0)) fail("dropout must lie in [0, 1]");
  if (!finite_in(s.stray, 0.0, 1.0)) fail("stray must lie in [0, 1]");
  if (!finite_in(s.stray_height, 0.1, 100.0)) fail("stray_height must lie in [0.1, 100] m");
  if (!s.sensor.allFinite()) fail("the sensor position must be finite");
  if (!finite_in(s.dz, -100.0, 100.0)) fail("dz must lie in [-100, 100] m");
  if (!finite_in(s.range, 0.0, 1e6)) fail("range must be finite and >= 0 (0: unlimited)");
}

ScanSettings parseScanSettings(const std::string& params) {
  WorldSpec spec(params.empty() ? "scan" : "scan:" + params, "scan");
  ScanSettings s;
  s.spacing = spec.get("spacing", s.spacing);
  s.jitter = spec.get("jitter", s.jitter);
  s.noise = spec.get("noise", s.noise);
  s.dropout = spec.get("dropout", s.dropout);
  s.stray = spec.get("stray", s.stray);
  s.stray_height = spec.get("stray_height", s.stray_height);
  const double occlusion = spec.get("occlusion", s.occlusion ? 1.0 : 0.0);
  if (occlusion != 0.0 && occlusion != 1.0) fail("occlusion must be 0 or 1");
  s.occlusion = occlusion == 1.0;
  s.sensor = Eigen::Vector3d(spec.get("sensor_x", s.sensor.x()), spec.get("sensor_y", s.sensor.y()),
                             spec.get("sensor_z", s.sensor.z()));
  s.range = spec.get("range", s.range);
  s.dz = spec.get("dz", s.dz);
  const double seed = spec.get("seed", static_cast<double>(s.seed));
  if (!(seed >= 0.0 && seed <= 9007199254740992.0 && seed == std::floor(seed))) {
    fail("seed must be a whole number in [0, 2^53]");
  }
  s.seed = static_cast<std::uint64_t>(seed);
  spec.rejectUnknown();
  validateScanSettings(s);
  return s;
}

pcl::PointCloud<pcl::PointXYZ> simulateScan(const octomap::OcTree& world,
                                            const ScanSettings& settings) {
  validateScanSettings(settings);
  const double res = world.getResolution();
  const double centre_key = static_cast<double>(1u << (world.getTreeDepth() - 1));
  const int per_side = std::max(1, static_cast<int>(std::ceil(res / settings.spacing - 1e-9)));
  const double cell = res / per_side;
  const int below_reach = static_cast<int>(std::ceil(kGroundBelowReach / res));
  const ColumnRuns columns(world);
  LineOfSight sight(world, columns, settings.sensor);
  Draw draw(settings.seed);

  pcl::PointCloud<pcl::PointXYZ> cloud;
  auto coord = [&](int key) { return (key - centre_key + 0.5) * res; };
  // The six faces: axis and outward sign.
  const int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const unsigned max_depth = world.getTreeDepth();
  for (auto it = world.begin_leafs(), end = world.end_leafs(); it != end; ++it) {
    if (!world.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey lo = it.getIndexKey();
    const int cells = 1 << (max_depth - it.getDepth());
    for (const auto& d : dirs) {
      const int axis = d[0] != 0 ? 0 : d[1] != 0 ? 1 : 2;
      const int sign = d[axis];
      const int u_axis = axis == 0 ? 1 : 0;
      const int v_axis = axis == 2 ? 1 : 2;
      // The leaf's boundary layer of cells facing this way.
      const int layer = lo[axis] + (sign > 0 ? cells - 1 : 0);
      for (int a = 0; a < cells; ++a) {
        for (int b = 0; b < cells; ++b) {
          int key[3];
          key[axis] = layer;
          key[u_axis] = lo[u_axis] + a;
          key[v_axis] = lo[v_axis] + b;
          int next[3] = {key[0] + d[0], key[1] + d[1], key[2] + d[2]};
          if (columns.occupied(next[0], next[1], next[2])) continue;
          if (sign < 0 && axis == 2 &&
              !groundBelow(columns, key[0], key[1], key[2] - 1, below_reach)) {
            continue;
          }
          const Eigen::Vector3d normal(d[0], d[1], d[2]);
          const Eigen::Vector3d centre(coord(key[0]), coord(key[1]), coord(key[2]));
          const Eigen::Vector3d face = centre + 0.5 * res * normal;
          if (settings.occlusion) {
            if (normal.dot(settings.sensor - face) <= 0.0) continue;  // faces away
            if (!sight.clear(face + 0.5 * res * normal)) continue;    // the free cell in front
          }
          for (int su = 0; su < per_side; ++su) {
            for (int sv = 0; sv < per_side; ++sv) {
              Eigen::Vector3d p = face;
              p[u_axis] +=
                  -0.5 * res + cell * (su + 0.5 + settings.jitter * (draw.uniform() - 0.5));
              p[v_axis] +=
                  -0.5 * res + cell * (sv + 0.5 + settings.jitter * (draw.uniform() - 0.5));
              if (settings.range > 0.0 && (p - settings.sensor).norm() > settings.range) continue;
              const double error = settings.noise * draw.gaussian();
              if (draw.uniform() < settings.dropout) continue;
              p += error * normal;
              p.z() += settings.dz;
              cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                            static_cast<float>(p.z())));
            }
          }
        }
      }
    }
  }
  const std::size_t kept = cloud.size();
  const auto strays = static_cast<std::size_t>(std::llround(settings.stray * kept));
  for (std::size_t n = 0; n < strays && kept > 0; ++n) {
    const auto from = std::min(kept - 1, static_cast<std::size_t>(draw.uniform() * kept));
    pcl::PointXYZ p = cloud[from];
    p.z += static_cast<float>(0.1 + (settings.stray_height - 0.1) * draw.uniform());
    cloud.push_back(p);
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

}  // namespace tracked_planner::terrain
