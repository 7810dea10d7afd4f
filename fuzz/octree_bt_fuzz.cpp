// libFuzzer target: an OctoMap binary (.bt) file through terrain::loadMap, as the CLI and the map
// publisher read it (header parsed by octree_io.cpp, node stream by OctoMap, then checked).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"

using namespace tracked_planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::writeInput(data, size, ".bt");
  fuzz::expectTypedErrorOrSuccess([&] { terrain::summarizeMap(*terrain::loadMap(path)); });
  return 0;
}
