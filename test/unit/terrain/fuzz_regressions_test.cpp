// Inputs libFuzzer found (fuzz/, docs/fuzzing.md), kept as regression tests: each crashed or
// hit undefined behaviour before its fix and must now be a typed invalid_input error.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "test_files.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::terrain {
namespace {

std::string regression(const std::string& name) {
  return std::string(TP_SOURCE_DIR) + "/test/data/fuzz_regressions/" + name;
}

// Loads `source` and expects Error(kInvalidInput) whose message contains `why`.
void expectInvalidInput(const std::string& source, double resolution, const std::string& why) {
  try {
    if (source.rfind("builtin:", 0) == 0) {
      makeBuiltinWorld(source.substr(8), resolution);
    } else {
      MapLoadOptions options;
      options.resolution = resolution;
      loadMap(source, options);
    }
    ADD_FAILURE() << source << " was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

// OctoMap's coordToKeyChecked converts coordinate / resolution to int before its range check:
// a point 5e7 m away was undefined behaviour (UBSan: float-cast-overflow in OcTreeBaseImpl).
TEST(FuzzRegressions, PcdPointOutsideTheOctreeIsRefused) {
  expectInvalidInput(regression("pcd_point_outside_octree.pcd"), 0.05, "outside the octree");
}

// "DATA\"ascii": PCL's header parser threw std::out_of_range through a path that terminates
// the process.
TEST(FuzzRegressions, PcdDataLineWithoutBlankIsRefused) {
  expectInvalidInput(regression("pcd_data_line_without_blank.pcd"), 0.05, "DATA");
}

// Binary data whose first bytes read "FIELDS": PCL keeps parsing header lines after DATA, took
// them as a new field list and crashed (SEGV / std::length_error).
TEST(FuzzRegressions, PcdBinaryDataLookingLikeAHeaderIsRefused) {
  expectInvalidInput(regression("pcd_binary_data_starts_with_fields.pcd"), 0.05,
                     "starts like a header line");
}

// "element verTex 4" (and a mangled comment line): PCL built a cloud without points and
// converted it through &points[0] of an empty vector (UBSan: reference binding to null
// pointer). Our header check refuses the file at its first bad line; the same header with a
// clean comment line is refused for having no vertices.
TEST(FuzzRegressions, PlyWithoutVertexElementIsRefused) {
  expectInvalidInput(regression("ply_without_vertex_element.ply"), 0.05, "unknown PLY header line");
  test::TempDir dir;
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment seed\nelement verTex 4\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0.5\n2.5 -1 0.25\n";
  expectInvalidInput(dir.write("vertex.ply", ply), 0.05, "no vertices");
}

// A binary STL vertex at 1e30 m: the voxeliser converted the lattice size to int (undefined)
// and would have sampled the triangle forever.
TEST(FuzzRegressions, StlVertexFarAwayIsRefused) {
  expectInvalidInput(regression("stl_vertex_1e30.stl"), 0.05, "outside the octree");
}

// The voxeliser counts its work first: a triangle inside the octree's range (+/-327 m at 1 cm)
// but 300 m wide needs 4e9 samples, minutes of work; refused at once.
TEST(FuzzRegressions, StlNeedingTooManySamplesIsRefused) {
  test::TempDir dir;
  std::string stl(80, '\0');
  const std::uint32_t count = 1;
  stl.append(reinterpret_cast<const char*>(&count), sizeof(count));
  const float triangle[12] = {0, 0, 1, 0, 0, 0, 300, 0, 0, 0, 300, 0};
  stl.append(reinterpret_cast<const char*>(triangle), sizeof(triangle));
  stl.append(2, '\0');
  expectInvalidInput(dir.write("wide.stl", stl), 0.01, "surface samples");
}

// "step" at 1 mm (found as a fuzzer timeout): 10^8 columns were allocated and looped over;
// at 1 mm the octree reaches only +/-32.8 m, less than the tallest feature; at 1e-9 m the
// grid indices overflowed int (undefined behaviour). A 200 m world at 1 cm fits the octree
// but has 4e8 columns.
TEST(FuzzRegressions, BuiltinWorldAtAFineResolutionIsRefused) {
  expectInvalidInput("builtin:step", 1e-3, "too fine");
  expectInvalidInput("builtin:flat", 1e-9, "too fine");
  expectInvalidInput("builtin:flat:xmin=-100,xmax=100,ymin=-100,ymax=100", 0.01, "columns");
}

}  // namespace
}  // namespace tracked_planner::terrain
