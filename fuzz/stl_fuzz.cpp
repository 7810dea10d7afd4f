// libFuzzer target: a binary or ASCII .stl mesh through terrain::loadMesh, what loadMap calls
// for .stl (stl_reader.cpp picks the format by size, mesh_voxelizer.cpp samples the triangles).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "tracked_planner/terrain/map_summary.h"
#include "tracked_planner/terrain/mesh_voxelizer.h"

using namespace tracked_planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::writeInput(data, size, ".stl");
  // loadMap's STL branch (loadMesh) with a smaller sample limit than the default 1e8: the same
  // check, at a size that keeps one unit near a second under the sanitizers (a legal large
  // mesh is work, not a finding).
  fuzz::expectTypedErrorOrSuccess(
      [&] { terrain::summarizeMap(*terrain::loadMesh(path, terrain::MapLoadOptions{}, 1e6)); });
  return 0;
}
