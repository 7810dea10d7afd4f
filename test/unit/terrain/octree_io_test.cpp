#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "test_files.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"
#include "tracked_planner/terrain/octree_io.h"

namespace tracked_planner::terrain {
namespace {

std::string serialise(const octomap::OcTree& tree) {
  std::ostringstream out;
  tree.writeBinaryConst(out);
  return out.str();
}

std::shared_ptr<octomap::OcTree> world() {
  return makeBuiltinWorld("step", 0.1).tree;
}

TEST(OctreeIo, BinaryAndFullFilesRoundTrip) {
  test::TempDir dir;
  const auto tree = world();
  for (const char* name : {"map.bt", "map.ot"}) {
    writeOctreeFile(*tree, dir.file(name));
    const auto back = loadMap(dir.file(name));
    EXPECT_EQ(serialise(*back), serialise(*tree)) << name;
  }
}

TEST(OctreeIo, TruncatedBinaryFileIsRejected) {
  test::TempDir dir;
  writeOctreeFile(*world(), dir.file("map.bt"));
  std::ifstream in(dir.file("map.bt"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t keep : {bytes.size() / 2, bytes.size() - 1, std::size_t{150}, std::size_t{20}}) {
    const std::string path = dir.write("cut.bt", bytes.substr(0, keep));
    try {
      readOctreeFile(path);
      ADD_FAILURE() << "truncated to " << keep << " bytes was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput);
      EXPECT_NE(std::string(e.what()).find("cut.bt"), std::string::npos) << e.what();
    }
  }
}

TEST(OctreeIo, MalformedHeadersAreRejected) {
  test::TempDir dir;
  for (const char* content :
       {"", "hello\n", "# Octomap OcTree binary file\nid OcTree\nres -0.1\ndata\n",
        "# Octomap OcTree binary file\nid ColorOcTree\nres 0.1\ndata\n",
        "# Octomap OcTree binary file\nid OcTree\nres 0.1\n"}) {
    EXPECT_THROW(readOctreeFile(dir.write("bad.bt", content)), Error) << content;
  }
}

TEST(OctreeIo, MessageDataRoundTripsInBothFormats) {
  const auto tree = world();
  for (bool binary : {true, false}) {
    const auto data = octreeToMessageData(*tree, binary);
    const auto back = octreeFromMessageData(binary, "OcTree", 0.1, data);
    EXPECT_EQ(serialise(*back), serialise(*tree)) << binary;
  }
}

TEST(OctreeIo, BadMessagesAreTypedErrors) {
  const auto good = octreeToMessageData(*world(), true);
  std::vector<int8_t> truncated(good.begin(), good.begin() + good.size() / 2);
  std::vector<int8_t> longer = good;
  longer.push_back(0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    bool binary;
    std::string id;
    double res;
    std::vector<int8_t> data;
  };
  for (const Case& c : std::vector<Case>{{true, "OcTree", 0.1, truncated},
                                         {true, "OcTree", 0.1, longer},
                                         {true, "Bogus", 0.1, good},
                                         {true, "OcTree", 0.0, good},
                                         {true, "OcTree", -1.0, good},
                                         {true, "OcTree", nan, good},
                                         {true, "OcTree", 0.1, {}},
                                         {false, "OcTree", 0.1, truncated}}) {
    try {
      octreeFromMessageData(c.binary, c.id, c.res, c.data);
      ADD_FAILURE() << "accepted id=" << c.id << " res=" << c.res << " bytes=" << c.data.size();
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput);
    }
  }
}

TEST(MapLoader, UnknownSourcesAreTypedErrors) {
  test::TempDir dir;
  EXPECT_THROW(loadMap(dir.file("missing.bt")), Error);
  EXPECT_THROW(loadMap(dir.write("map.xyz", "1 2 3\n")), Error);
  EXPECT_THROW(loadMap("builtin:unknown"), Error);
  EXPECT_THROW(loadMap(dir.file("")), Error);  // a directory
}

TEST(MapLoader, RealScanLoads) {
  const std::string path = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";
  if (!std::ifstream(path)) GTEST_SKIP() << "real scan not present at " << path;
  MapLoadOptions options;
  options.resolution = 0.1;
  const MapSummary s = summarizeMap(*loadMap(path, options));
  EXPECT_GT(s.occupied_voxels, 100000u);
  EXPECT_NEAR(s.min.x(), -13.1, 0.3);
  EXPECT_NEAR(s.max.z(), 18.9, 0.3);
}

}  // namespace
}  // namespace tracked_planner::terrain
