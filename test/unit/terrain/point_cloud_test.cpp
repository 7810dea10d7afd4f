#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "test_files.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/point_cloud_loader.h"

namespace tracked_planner::terrain {
namespace {

using Cell = std::tuple<int, int, int>;

std::set<Cell> occupiedCells(const octomap::OcTree& tree) {
  std::set<Cell> cells;
  const double r = tree.getResolution();
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    EXPECT_NEAR(it.getSize(), r, 1e-9);  // sparse points never prune
    cells.emplace(static_cast<int>(std::floor(it.getX() / r)),
                  static_cast<int>(std::floor(it.getY() / r)),
                  static_cast<int>(std::floor(it.getZ() / r)));
  }
  return cells;
}

pcl::PointCloud<pcl::PointXYZ> knownCloud() {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const auto& p : std::vector<pcl::PointXYZ>{{0.05f, 0.05f, 0.05f},
                                                  {0.07f, 0.02f, 0.09f},  // same voxel as above
                                                  {1.05f, -0.25f, 0.35f},
                                                  {-0.15f, 2.05f, -0.05f},
                                                  {nan, 0.0f, 0.0f},
                                                  {0.0f, inf, 0.0f}}) {
    cloud.push_back(p);
  }
  return cloud;
}

const std::set<Cell> kExpected{{0, 0, 0}, {10, -3, 3}, {-2, 20, -1}};

TEST(PointCloudLoader, KnownPointsGiveExactlyTheExpectedVoxels) {
  test::TempDir dir;
  const auto cloud = knownCloud();
  pcl::io::savePCDFileASCII(dir.file("c.pcd"), cloud);
  pcl::io::savePCDFileBinary(dir.file("b.pcd"), cloud);
  pcl::io::savePLYFileASCII(dir.file("c.ply"), cloud);
  MapLoadOptions options;
  options.resolution = 0.1;
  for (const char* name : {"c.pcd", "b.pcd", "c.ply"}) {
    EXPECT_EQ(occupiedCells(*loadMap(dir.file(name), options)), kExpected) << name;
  }
}

// Issue 15's holes: a cloud sparser than the voxels is loaded with a warning naming its
// spacing; at voxels as coarse as the points, none.
TEST(PointCloudLoader, PointsSparserThanTheVoxelsGiveAWarning) {
  pcl::PointCloud<pcl::PointXYZ> floor;  // a 6 x 6 m floor sampled every 0.1 m, and a wall
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 60; ++j)
      floor.push_back({0.1f * i, 0.1f * j, 0.0f});
    for (int k = 1; k < 10; ++k)
      floor.push_back({0.1f * i, 0.0f, 0.1f * k});
  }
  EXPECT_NEAR(medianPointSpacing(floor, 1.0), 0.1, 1e-5);
  EXPECT_NEAR(medianPointSpacing(floor, 1.0, 7), 0.1, 1e-5);
  test::TempDir dir;
  pcl::io::savePCDFileBinary(dir.file("floor.pcd"), floor);
  for (const auto& [resolution, scale, warns] :
       {std::tuple{0.05, 1.0, true}, {0.11, 1.0, false}, {0.2, 1.0, false}, {0.11, 2.0, true}}) {
    std::vector<std::string> warnings;
    MapLoadOptions options;
    options.resolution = resolution;
    options.scale = scale;
    options.warn = [&warnings](const std::string& m) { warnings.push_back(m); };
    loadMap(dir.file("floor.pcd"), options);
    ASSERT_EQ(warnings.size(), warns ? 1u : 0u) << resolution << " m, scale " << scale;
    if (warns) {
      EXPECT_NE(warnings[0].find(scale == 1.0 ? "points 0.1 m apart" : "points 0.2 m apart"),
                std::string::npos)
          << warnings[0];
    }
  }
  MapLoadOptions quiet;  // no callback: no warning, same map
  quiet.resolution = 0.05;
  EXPECT_GT(loadMap(dir.file("floor.pcd"), quiet)->getNumLeafNodes(), 0u);
}

TEST(PointCloudLoader, ScaleAndTranslateApply) {
  test::TempDir dir;
  const auto cloud = knownCloud();
  pcl::io::savePCDFileBinary(dir.file("c.pcd"), cloud);
  MapLoadOptions options;
  options.resolution = 0.1;
  options.scale = 2.0;
  options.translate = Eigen::Vector3d(1.0, -0.5, 0.25);
  std::set<Cell> expected;
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const Eigen::Vector3d q = Eigen::Vector3d(p.x, p.y, p.z) * 2.0 + options.translate;
    auto cell = [](double v) { return static_cast<int>(std::floor(v * (1.0 / 0.1))); };
    expected.emplace(cell(q.x()), cell(q.y()), cell(q.z()));
  }
  EXPECT_EQ(expected.size(), 4u);  // scaling separates the two first points
  EXPECT_EQ(occupiedCells(*loadMap(dir.file("c.pcd"), options)), expected);
}

TEST(PointCloudLoader, EmptyAndNonFiniteCloudsAreRejected) {
  test::TempDir dir;
  EXPECT_THROW(loadMap(dir.write("zero.pcd", "")), Error);
  EXPECT_THROW(loadMap(dir.write("text.pcd", "hello world\n")), Error);
  EXPECT_THROW(loadMap(dir.write("text.ply", "hello world\n")), Error);
  EXPECT_THROW(loadMap(dir.write("zero.ply", "")), Error);
  pcl::PointCloud<pcl::PointXYZ> none;
  none.push_back({std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f});
  none.is_dense = false;
  pcl::io::savePCDFileASCII(dir.file("nan.pcd"), none);
  try {
    loadMap(dir.file("nan.pcd"));
    ADD_FAILURE() << "a cloud of NaN points was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no finite point"), std::string::npos) << e.what();
  }
  const std::string header_only =
      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
  EXPECT_THROW(loadMap(dir.write("empty.pcd", header_only)), Error);
}

TEST(PointCloudLoader, BadOptionsAreRejected) {
  test::TempDir dir;
  pcl::io::savePCDFileBinary(dir.file("c.pcd"), knownCloud());
  MapLoadOptions options;
  options.resolution = -0.1;
  EXPECT_THROW(loadMap(dir.file("c.pcd"), options), Error);
  options.resolution = 0.1;
  options.scale = 0.0;
  EXPECT_THROW(loadMap(dir.file("c.pcd"), options), Error);
}

TEST(PointCloudLoader, VoxelFilterMergesNearbyPoints) {
  test::TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 100; ++i)
    cloud.push_back({0.001f * i, 0.0f, 0.0f});
  pcl::io::savePCDFileBinary(dir.file("dense.pcd"), cloud);
  MapLoadOptions options;
  options.resolution = 0.01;
  const auto all = occupiedCells(*loadMap(dir.file("dense.pcd"), options)).size();
  options.voxel_filter = 0.05;
  const auto filtered = occupiedCells(*loadMap(dir.file("dense.pcd"), options)).size();
  EXPECT_EQ(all, 10u);
  EXPECT_LE(filtered, 3u);
}

}  // namespace
}  // namespace tracked_planner::terrain
