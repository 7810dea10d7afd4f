#include <gtest/gtest.h>

#include <cmath>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/scan_simulator.h"
#include "tracked_planner/terrain/scan_source.h"

namespace tracked_planner::terrain {
namespace {

pcl::PointCloud<pcl::PointXYZ> scanOf(const std::string& world, const ScanSettings& s) {
  return simulateScan(*makeBuiltinWorld(world, s.spacing).tree, s);
}

// Points whose (x, y) lie in the box, counted with their mean and spread of z.
struct ZStats {
  std::size_t n = 0;
  double mean = 0.0, stddev = 0.0, min = HUGE_VAL, max = -HUGE_VAL;
};
ZStats zIn(const pcl::PointCloud<pcl::PointXYZ>& cloud, double x0, double x1, double y0,
           double y1) {
  ZStats s;
  double sum = 0.0, sq = 0.0;
  for (const auto& p : cloud.points) {
    if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) continue;
    ++s.n;
    sum += p.z;
    sq += static_cast<double>(p.z) * p.z;
    s.min = std::min<double>(s.min, p.z);
    s.max = std::max<double>(s.max, p.z);
  }
  if (s.n > 0) {
    s.mean = sum / s.n;
    s.stddev = std::sqrt(std::max(0.0, sq / s.n - s.mean * s.mean));
  }
  return s;
}

TEST(ScanSimulator, CleanFloorIsOneSamplePerCellOnTheTopFaceOnly) {
  ScanSettings s;
  const auto cloud = scanOf("flat", s);
  // 2 m x 2 m in the middle: (2 / 0.025)^2 samples, all on z = 0; the plate's underside unseen.
  const ZStats mid = zIn(cloud, -1.0, 1.0, -1.0, 1.0);
  EXPECT_NEAR(static_cast<double>(mid.n), 6400.0, 200.0);
  EXPECT_NEAR(mid.min, 0.0, 1e-6);
  EXPECT_NEAR(mid.max, 0.0, 1e-6);
}

TEST(ScanSimulator, NoiseDropoutAndStraysHaveTheirRates) {
  ScanSettings s;
  s.noise = 0.01;
  s.dropout = 0.25;
  s.stray = 0.02;
  s.seed = 5;
  const auto cloud = scanOf("flat", s);
  const ZStats floor = zIn(cloud, -1.0, 1.0, -1.0, 1.0);
  std::size_t strays = 0, near = 0;
  double sq = 0.0;
  for (const auto& p : cloud.points) {
    if (std::abs(p.x) > 1.0 || std::abs(p.y) > 1.0) continue;
    if (p.z > 0.09) {
      ++strays;
    } else {
      ++near;
      sq += static_cast<double>(p.z) * p.z;
    }
  }
  EXPECT_NEAR(std::sqrt(sq / near), 0.01, 0.0005);
  EXPECT_NEAR(static_cast<double>(near), 0.75 * 6400.0, 200.0);  // dropout
  EXPECT_NEAR(static_cast<double>(strays), 0.02 * near, 0.01 * near);
  EXPECT_GT(floor.max, 0.1);
}

TEST(ScanSimulator, SameSeedSameCloudOtherSeedOtherCloud) {
  ScanSettings s;
  s.noise = 0.005;
  s.dropout = 0.1;
  s.seed = 3;
  const auto a = scanOf("step", s);
  const auto b = scanOf("step", s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x);
    ASSERT_EQ(a[i].z, b[i].z);
  }
  s.seed = 4;
  const auto c = scanOf("step", s);
  bool differs = c.size() != a.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i)
    differs = a[i].z != c[i].z;
  EXPECT_TRUE(differs);
}

TEST(ScanSimulator, OcclusionLeavesAShadowBehindARiserAndSamplesItsFace) {
  ScanSettings s;
  s.occlusion = true;
  s.sensor = Eigen::Vector3d(0.0, 0.0, 0.3);
  const auto cloud = scanOf("step:h=0.5", s);
  // The top of a 0.5 m step cannot be seen from 0.3 m; its riser (x = 2) can.
  EXPECT_EQ(zIn(cloud, 2.05, 5.0, -1.0, 1.0).n, 0u);
  const ZStats riser = zIn(cloud, 1.99, 2.01, -1.0, 1.0);
  EXPECT_GT(riser.n, 1000u);
  EXPECT_GT(riser.max, 0.45);
  // Without occlusion the top is there.
  s.occlusion = false;
  EXPECT_GT(zIn(scanOf("step:h=0.5", s), 2.05, 5.0, -1.0, 1.0).n, 9000u);  // 2.95 m x 2 m
}

TEST(ScanSimulator, ScanSourceLoadsAsAMapAndRejectsBadSettings) {
  MapLoadOptions options;
  options.resolution = 0.05;
  const auto tree = loadMap("scan:noise=0.005,seed=2:builtin:flat", options);
  // The floor's points straddle z = 0: voxels on both sides of it in the middle of the floor,
  // none a voxel further away.
  int below = 0, above = 0;
  for (double x = -1.0; x < 1.0; x += 0.05) {
    for (double y = -1.0; y < 1.0; y += 0.05) {
      auto occupied = [&](double z) {
        const auto* node = tree->search(x + 0.025, y + 0.025, z);
        return node != nullptr && tree->isNodeOccupied(node);
      };
      below += occupied(-0.025);
      above += occupied(0.025);
      EXPECT_FALSE(occupied(-0.075) || occupied(0.075)) << x << ", " << y;
    }
  }
  EXPECT_GT(below, 1000);
  EXPECT_GT(above, 1000);
  EXPECT_NO_THROW(loadMap("scan:builtin:step", options));
  for (const char* bad : {"scan:noise=-1:builtin:flat", "scan:colour=1:builtin:flat",
                          "scan:noise=0.01", "scan:", "scan:scan:builtin:flat",
                          "scan:occlusion=2:builtin:flat", "scan:builtin:nowhere"}) {
    try {
      loadMap(bad, options);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput) << bad;
    }
  }
}

}  // namespace
}  // namespace tracked_planner::terrain
