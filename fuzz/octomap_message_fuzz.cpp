// libFuzzer target: the fields of an octomap_msgs/Octomap message -> OcTree, through
// terrain::octreeFromMessageData (what ros_layer::messageToTree calls with the deserialised
// message's binary, id, resolution and data).
//
// Input layout (simple, so seeds are easy to write by hand):
//   byte 0      bit 0: binary flag; bits 1-2: id (0 "OcTree", 1 "ColorOcTree", 2 "",
//               3 the next byte is a length L and L bytes of id follow the resolution)
//   bytes 1-8   resolution, a raw little-endian double (NaN, inf, 0, negative reachable)
//   rest        the data bytes
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_input.h"
#include "tracked_planner/terrain/map_summary.h"
#include "tracked_planner/terrain/octree_io.h"

using namespace tracked_planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 9) return 0;
  const bool binary = data[0] & 1;
  const int id_choice = (data[0] >> 1) & 3;
  double resolution = 0.0;
  std::memcpy(&resolution, data + 1, sizeof(resolution));
  std::size_t offset = 9;
  std::string id;
  switch (id_choice) {
    case 0:
      id = "OcTree";
      break;
    case 1:
      id = "ColorOcTree";
      break;
    case 2:
      break;
    default: {
      if (offset >= size) return 0;
      const std::size_t length = data[offset++];
      if (size - offset < length) return 0;
      id.assign(reinterpret_cast<const char*>(data + offset), length);
      offset += length;
    }
  }
  const std::vector<std::int8_t> bytes(data + offset, data + size);
  fuzz::expectTypedErrorOrSuccess([&] {
    const auto tree = terrain::octreeFromMessageData(binary, id, resolution, bytes);
    // What the node does next with an accepted map: walk its leaves.
    terrain::summarizeMap(*tree);
  });
  return 0;
}
