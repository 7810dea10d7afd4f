#include "tracked_planner/terrain/map_limits.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "tracked_planner/common/status.h"

namespace tracked_planner::terrain {
namespace {

constexpr int kTreeDepth = 16;  // OcTree's fixed depth: keys have 16 bits

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw Error(Status::kInvalidInput, where + ": " + what);
}

// x/y key bounding box of the occupied leaves.
struct KeyBox {
  long min_x = std::numeric_limits<long>::max(), max_x = -1;
  long min_y = std::numeric_limits<long>::max(), max_y = -1;

  void add(long x, long y, long side) {
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x + side - 1);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y + side - 1);
  }
  std::size_t columns() const {
    if (max_x < 0) return 0;
    return static_cast<std::size_t>(max_x - min_x + 1) *
           static_cast<std::size_t>(max_y - min_y + 1);
  }
};

// Mirrors OcTree's recursive readers (OccupancyOcTreeBase::readBinaryNode,
// OcTreeBaseImpl::readNodesRecurs) byte for byte, with the recursion bounded by the depth.
class StreamScanner {
 public:
  StreamScanner(const char* data, std::size_t size, const MapLimits& limits,
                const std::string& where)
      : data_(data), size_(size), limits_(limits), where_(where) {}

  OctreeStreamSummary scan(bool binary) {
    summary_.nodes = 1;  // the root
    if (binary) {
      scanBinary(0, 0, 0);
    } else {
      scanFull(0, 0, 0);
    }
    summary_.bytes = pos_;
    summary_.columns = box_.columns();
    return summary_;
  }

 private:
  const char* take(std::size_t n) {
    if (size_ - pos_ < n) fail(where_, "octree data is truncated");
    const char* p = data_ + pos_;
    pos_ += n;
    return p;
  }

  void countNode() {
    if (++summary_.nodes > limits_.max_nodes) {
      fail(where_, "the octree has more than " + std::to_string(limits_.max_nodes) +
                       " nodes (max_map_nodes); refused before allocating it");
    }
  }

  void enter(int depth) {
    if (depth >= kTreeDepth) {
      fail(where_,
           "octree data nests deeper than the tree's " + std::to_string(kTreeDepth) + " levels");
    }
    summary_.max_depth = std::max(summary_.max_depth, depth + 1);
  }

  static long half(int depth) { return 1L << (kTreeDepth - depth - 1); }

  void addOccupied(int depth, long x, long y) {
    ++summary_.occupied_leaves;
    box_.add(x, y, 1L << (kTreeDepth - depth));
  }

  // Binary format: per inner node two bytes of 2-bit child codes (01 occupied leaf, 10 free
  // leaf, 11 inner node whose record follows, 00 unknown), then the inner children in order.
  void scanBinary(int depth, long x, long y) {
    const char* rec = take(2);
    bool inner[8] = {};
    for (int i = 0; i < 8; ++i) {
      const unsigned byte = static_cast<unsigned char>(rec[i / 4]);
      const unsigned code = (byte >> (2 * (i % 4))) & 3u;
      if (code == 0) continue;
      enter(depth);
      countNode();
      const long cx = x + ((i & 1) ? half(depth) : 0), cy = y + ((i & 2) ? half(depth) : 0);
      if (code == 2) addOccupied(depth + 1, cx, cy);  // bit 2i clear, bit 2i+1 set: occupied
      inner[i] = code == 3;
    }
    for (int i = 0; i < 8; ++i) {
      if (!inner[i]) continue;
      scanBinary(depth + 1, x + ((i & 1) ? half(depth) : 0), y + ((i & 2) ? half(depth) : 0));
    }
  }

  // Full format: per node its float log-odds and a byte of child-exists bits, children follow
  // depth first.
  void scanFull(int depth, long x, long y) {
    float log_odds = 0.0f;
    std::memcpy(&log_odds, take(sizeof(float)), sizeof(float));
    const unsigned children = static_cast<unsigned char>(*take(1));
    if (children == 0) {
      if (log_odds >= 0.0f) addOccupied(depth, x, y);  // OcTree's default threshold: p = 0.5
      return;
    }
    enter(depth);
    for (int i = 0; i < 8; ++i) {
      if (!(children & (1u << i))) continue;
      countNode();
      scanFull(depth + 1, x + ((i & 1) ? half(depth) : 0), y + ((i & 2) ? half(depth) : 0));
    }
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const MapLimits& limits_;
  const std::string& where_;
  OctreeStreamSummary summary_;
  KeyBox box_;
};

void checkColumns(std::size_t columns, double resolution, const MapLimits& limits,
                  const std::string& where) {
  if (columns > limits.max_columns) {
    fail(where, "the occupied area spans " + std::to_string(columns) + " cells of " +
                    std::to_string(resolution) + " m, more than max_map_columns (" +
                    std::to_string(limits.max_columns) + ")");
  }
}

}  // namespace

OctreeStreamSummary checkOctreeStream(const char* data, std::size_t size, bool binary,
                                      double resolution, const MapLimits& limits,
                                      const std::string& where) {
  if (size > limits.max_bytes) {
    fail(where, "octree data of " + std::to_string(size) + " bytes exceeds max_map_bytes (" +
                    std::to_string(limits.max_bytes) + ")");
  }
  if (size == 0) fail(where, "data is empty");
  const OctreeStreamSummary summary = StreamScanner(data, size, limits, where).scan(binary);
  if (summary.bytes != size) fail(where, "trailing bytes after the octree data");
  checkColumns(summary.columns, resolution, limits, where);
  return summary;
}

void checkMapLimits(const octomap::OcTree& tree, const MapLimits& limits,
                    const std::string& where) {
  if (tree.size() > limits.max_nodes) {
    fail(where, "the octree has " + std::to_string(tree.size()) +
                    " nodes, more than max_map_nodes (" + std::to_string(limits.max_nodes) + ")");
  }
  KeyBox box;
  const int depth = static_cast<int>(tree.getTreeDepth());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey k = it.getIndexKey();
    box.add(k[0], k[1], 1L << (depth - static_cast<int>(it.getDepth())));
  }
  checkColumns(box.columns(), tree.getResolution(), limits, where);
}

void validate(const MapLimits& limits) {
  if (limits.max_bytes == 0 || limits.max_nodes == 0 || limits.max_columns == 0) {
    throw Error(Status::kInvalidInput, "map limits must be > 0");
  }
}

}  // namespace tracked_planner::terrain
