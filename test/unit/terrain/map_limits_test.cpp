// Map limits are checked on the serialised stream, before OctoMap allocates a node.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <functional>

#include "test_files.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_limits.h"
#include "tracked_planner/terrain/octree_io.h"

namespace tracked_planner::terrain {
namespace {

std::string expectInvalid(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

OctreeStreamSummary scan(const std::vector<int8_t>& d, bool binary, const MapLimits& l = {}) {
  return checkOctreeStream(reinterpret_cast<const char*>(d.data()), d.size(), binary, 0.05, l,
                           "test");
}

// What the scan must agree with: the tree OctoMap builds from the same stream.
std::size_t occupiedLeaves(const octomap::OcTree& t) {
  std::size_t n = 0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it)
    n += t.isNodeOccupied(*it) ? 1 : 0;
  return n;
}

TEST(MapLimits, StreamScanCountsWhatOctomapBuilds) {
  for (const char* name : {"step", "rubble", "two_level"}) {
    const auto tree = makeBuiltinWorld(name, 0.05).tree;
    tree->updateNode(1.0, 1.0, 1.0, false);  // a free leaf too
    for (bool binary : {true, false}) {
      const auto data = octreeToMessageData(*tree, binary);
      const OctreeStreamSummary s = scan(data, binary);
      const auto back = octreeFromMessageData(binary, "OcTree", 0.05, data);
      EXPECT_EQ(s.nodes, back->size()) << name << " binary " << binary;
      EXPECT_EQ(s.occupied_leaves, occupiedLeaves(*back)) << name << " binary " << binary;
      EXPECT_EQ(s.bytes, data.size());
      EXPECT_EQ(s.max_depth, 16) << name;
      // Just over each limit is refused, at the limit accepted.
      MapLimits l;
      l.max_nodes = s.nodes;
      l.max_columns = s.columns;
      EXPECT_NO_THROW(scan(data, binary, l));
      l.max_nodes = s.nodes - 1;
      EXPECT_NE(expectInvalid([&] { scan(data, binary, l); }).find("max_map_nodes"),
                std::string::npos);
      l.max_nodes = s.nodes;
      l.max_columns = s.columns - 1;
      EXPECT_NE(expectInvalid([&] { scan(data, binary, l); }).find("max_map_columns"),
                std::string::npos);
      l.max_columns = s.columns;
      l.max_bytes = data.size() - 1;
      EXPECT_NE(expectInvalid([&] { scan(data, binary, l); }).find("max_map_bytes"),
                std::string::npos);
    }
  }
}

TEST(MapLimits, ColumnsAreTheOccupiedBoundingBox) {
  octomap::OcTree tree(0.05);
  tree.updateNode(-1.0, -1.0, 0.0, true);
  tree.updateNode(1.0, 0.5, 0.0, true);
  tree.updateNode(30.0, 30.0, 0.0, false);  // free space does not count
  const auto s = scan(octreeToMessageData(tree, true), true);
  EXPECT_EQ(s.columns, 41u * 31u);
  EXPECT_EQ(s.occupied_leaves, 2u);
  MapLimits l;
  l.max_columns = 41 * 31 - 1;
  EXPECT_NE(expectInvalid([&] { checkMapLimits(tree, l, "tree"); }).find("max_map_columns"),
            std::string::npos);
  l.max_columns = 41 * 31;
  EXPECT_NO_THROW(checkMapLimits(tree, l, "tree"));
}

TEST(MapLimits, TwoVoxelsFarApartAreRefusedBeforeTheGraphGrid) {
  octomap::OcTree tree(0.05);
  tree.updateNode(-1500.0, -1500.0, 0.0, true);
  tree.updateNode(1500.0, 1500.0, 0.0, true);
  const auto data = octreeToMessageData(tree, true);
  EXPECT_NE(expectInvalid([&] {
              octreeFromMessageData(true, "OcTree", 0.05, data);
            }).find("max_map_columns"),
            std::string::npos);
}

// Every child of every node an inner node: 2 bytes per level, nesting without end. OctoMap's
// recursive reader would recurse a million levels deep and overflow the stack.
TEST(MapLimits, EndlessNestingIsRefusedWithoutRecursing) {
  const std::vector<int8_t> data(std::size_t{2} << 20, static_cast<int8_t>(0xFF));
  EXPECT_NE(
      expectInvalid([&] { octreeFromMessageData(true, "OcTree", 0.05, data); }).find("deeper than"),
      std::string::npos);
  // Full format: every node claims eight children.
  std::vector<int8_t> full;
  for (int i = 0; i < 100000; ++i) {
    full.insert(full.end(), {0, 0, 0, 0, static_cast<int8_t>(0xFF)});
  }
  EXPECT_NE(expectInvalid([&] {
              octreeFromMessageData(false, "OcTree", 0.05, full);
            }).find("deeper than"),
            std::string::npos);
}

// A well-formed stream of a complete 8-ary tree seven levels deep: 600 kB that would make
// OctoMap allocate 2.4 million nodes. Refused by counting, fast.
std::vector<int8_t> completeTree(int levels) {
  std::vector<int8_t> out;
  std::function<void(int)> node = [&](int level) {
    const auto code = static_cast<int8_t>(level + 1 < levels ? 0xFF : 0xAA);  // inner : occupied
    out.push_back(code);
    out.push_back(code);
    if (level + 1 < levels) {
      for (int i = 0; i < 8; ++i)
        node(level + 1);
    }
  };
  node(0);
  return out;
}

TEST(MapLimits, AHugeClaimedTreeIsRefusedBeforeAllocating) {
  const auto data = completeTree(7);
  MapLimits l;
  l.max_nodes = 1000000;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string what =
      expectInvalid([&] { octreeFromMessageData(true, "OcTree", 0.05, data, l); });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(what.find("more than 1000000 nodes"), std::string::npos) << what;
  EXPECT_NE(what.find("before allocating"), std::string::npos) << what;
  EXPECT_LT(s, 0.5) << "counting, not building";
  // Under the limit it is a real tree: the count was right. (Its leaves are 100 m cubes
  // filling the whole key space.)
  l.max_nodes = 3000000;
  l.max_columns = std::size_t{1} << 32;
  const auto five = completeTree(5);
  EXPECT_EQ(octreeFromMessageData(true, "OcTree", 0.05, five, l)->size(),
            1u + 8u + 64u + 512u + 4096u + 32768u);
  EXPECT_EQ(scan(five, true, l).nodes, 1u + 8u + 64u + 512u + 4096u + 32768u);
}

TEST(MapLimits, FileHeadersClaimingGiganticSizesAreRefused) {
  test::TempDir dir;
  const auto tree = makeBuiltinWorld("flat", 0.1).tree;
  writeOctreeFile(*tree, dir.file("map.bt"));
  std::ifstream in(dir.file("map.bt"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string size_line = "size " + std::to_string(tree->size());
  ASSERT_NE(bytes.find(size_line), std::string::npos);
  bytes.replace(bytes.find(size_line), size_line.size(), "size 999999999999");
  const std::string path = dir.write("huge.bt", bytes);
  const std::string what = expectInvalid([&] { readOctreeFile(path); });
  EXPECT_NE(what.find("claims 999999999999 nodes"), std::string::npos) << what;
  // The real file under a limit below its size.
  MapLimits l;
  l.max_nodes = tree->size() - 1;
  EXPECT_NE(expectInvalid([&] { readOctreeFile(dir.file("map.bt"), l); }).find("max_map_nodes"),
            std::string::npos);
  EXPECT_EQ(readOctreeFile(dir.file("map.bt"))->size(), tree->size());
}

}  // namespace
}  // namespace tracked_planner::terrain
