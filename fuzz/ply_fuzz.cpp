// libFuzzer target: a .ply point cloud through terrain::loadMap (our checks, then PCL's
// reader, then voxel insertion), at the default options and with the voxel-grid filter on.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"

using namespace tracked_planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::writeInput(data, size, ".ply");
  terrain::MapLoadOptions options;
  // The last byte's low bit turns the voxel filter on, so PCL's VoxelGrid is fuzzed too.
  if (size > 0 && (data[size - 1] & 1)) options.voxel_filter = 0.1;
  fuzz::expectTypedErrorOrSuccess([&] { terrain::summarizeMap(*terrain::loadMap(path, options)); });
  return 0;
}
