#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <sstream>

#include "test_files.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"
#include "tracked_planner/terrain/stl_reader.h"

namespace tracked_planner::terrain {
namespace {

// The 12 triangles of the axis-aligned box [lo, hi].
std::vector<std::array<Eigen::Vector3d, 3>> boxTriangles(const Eigen::Vector3d& lo,
                                                         const Eigen::Vector3d& hi) {
  auto v = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                           i & 4 ? hi.z() : lo.z());
  };
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  for (const auto& f : faces) {
    tris.push_back({v(f[0]), v(f[1]), v(f[2])});
    tris.push_back({v(f[0]), v(f[2]), v(f[3])});
  }
  return tris;
}

std::string binaryStl(const std::vector<std::array<Eigen::Vector3d, 3>>& tris) {
  std::string out(80, ' ');
  const auto count = static_cast<std::uint32_t>(tris.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : tris) {
    float f[12] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k)
        f[3 + 3 * i + k] = static_cast<float>(t[i][k]);
    }
    out.append(reinterpret_cast<const char*>(f), sizeof(f));
    out.append(2, '\0');
  }
  return out;
}

std::string asciiStl(const std::vector<std::array<Eigen::Vector3d, 3>>& tris) {
  std::ostringstream out;
  out << "solid box\n";
  for (const auto& t : tris) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const auto& v : t)
      out << "vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid box\n";
  return out.str();
}

// A box whose faces lie inside voxels (not on their boundaries) so the expectation is exact.
const Eigen::Vector3d kLo(0.02, -0.33, 0.11);
const Eigen::Vector3d kHi(0.97, 0.41, 0.58);

void expectBoundingBox(const MapSummary& s, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                       double r) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.min[k], std::floor(lo[k] / r) * r, 1e-9) << k;
    EXPECT_NEAR(s.max[k], (std::floor(hi[k] / r) + 1) * r, 1e-9) << k;
  }
}

TEST(MeshVoxelizer, BinaryAndAsciiBoxesVoxeliseToTheirBoundingBox) {
  test::TempDir dir;
  const auto tris = boxTriangles(kLo, kHi);
  MapLoadOptions options;
  options.resolution = 0.05;
  for (const auto& path :
       {dir.write("b.stl", binaryStl(tris)), dir.write("a.stl", asciiStl(tris))}) {
    const auto tree = loadMap(path, options);
    const MapSummary s = summarizeMap(*tree);
    expectBoundingBox(s, kLo, kHi, 0.05);
    // A shell: the centre of the box stays unknown, a face is occupied.
    EXPECT_EQ(tree->search(0.5, 0.0, 0.35), nullptr) << path;
    const auto* face = tree->search(0.5, 0.0, 0.11);
    ASSERT_NE(face, nullptr);
    EXPECT_TRUE(tree->isNodeOccupied(face));
  }
}

TEST(MeshVoxelizer, ScaleAndTranslatePlaceTheMesh) {
  test::TempDir dir;
  const std::string path = dir.write("b.stl", binaryStl(boxTriangles(kLo, kHi)));
  MapLoadOptions options;
  options.resolution = 0.1;
  options.scale = 2.0;
  options.translate = Eigen::Vector3d(3.0, 0.0, -1.0);
  const MapSummary s = summarizeMap(*loadMap(path, options));
  expectBoundingBox(s, kLo * 2.0 + options.translate, kHi * 2.0 + options.translate, 0.1);
}

TEST(MeshVoxelizer, MalformedFilesAreRejected) {
  test::TempDir dir;
  const std::string good = binaryStl(boxTriangles(kLo, kHi));
  for (const auto& [name, content] : std::vector<std::pair<std::string, std::string>>{
           {"text.stl", "this is just a text file\n"},
           {"empty.stl", ""},
           {"cut.stl", good.substr(0, good.size() - 7)},
           {"nofacet.stl", "solid x\nendsolid x\n"},
           {"short.stl",
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\nendfacet\n"}}) {
    try {
      loadMap(dir.write(name, content));
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(MeshVoxelizer, RealRubbleMeshLoads) {
  const std::string path = std::string(TP_SHARED_DATA_DIR) + "/rubble04.stl";
  if (!std::ifstream(path)) GTEST_SKIP() << "rubble mesh not present at " << path;
  const TriangleMesh mesh = readStl(path);
  EXPECT_GT(mesh.triangles.size(), 3000u);
  MapLoadOptions options;
  options.resolution = 0.1;
  options.scale = 0.1;
  const MapSummary s = summarizeMap(*loadMap(path, options));
  EXPECT_GT(s.occupied_leaves, 100u);
}

}  // namespace
}  // namespace tracked_planner::terrain
