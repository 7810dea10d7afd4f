#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"

namespace tracked_planner::fuzz {

/// @brief One point-cloud fuzz input: written as a file with extension `ext` and loaded through
/// terrain::loadMap (our checks, then PCL's reader, then voxel insertion); the last byte's low
/// bit turns the voxel filter on, so PCL's VoxelGrid is fuzzed too.
inline void loadPointCloudInput(const std::uint8_t* data, std::size_t size,
                                const std::string& ext) {
  const std::string path = writeInput(data, size, ext);
  terrain::MapLoadOptions options;
  if (size > 0 && (data[size - 1] & 1)) options.voxel_filter = 0.1;
  expectTypedErrorOrSuccess([&] { terrain::summarizeMap(*terrain::loadMap(path, options)); });
}

}  // namespace tracked_planner::fuzz
