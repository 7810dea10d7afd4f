#include "tracked_planner/terrain/column_runs.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <utility>

#include "tracked_planner/common/status.h"

namespace tracked_planner::terrain {
namespace {

constexpr std::size_t kMaxColumns = std::size_t{1} << 26;

// One occupied leaf's share of one column: keys x, y and the z range lo..hi.
struct Piece {
  int x, y, lo, hi;
};

// Depth-first over the tree's nodes (OctoMap's leaf iterator keeps a stack of node copies and
// costs several times this); `lo` is the node's lowest key, `side` its edge in cells.
void collect(const octomap::OcTree& tree, const octomap::OcTreeNode* node, int side,
             const int lo[3], std::vector<Piece>* pieces, bool* fully_occupied, bool* pruned) {
  if (!tree.nodeHasChildren(node)) {
    if (node->getLogOdds() != tree.getClampingThresMaxLog()) *fully_occupied = false;
    if (!tree.isNodeOccupied(node)) return;
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j)
        pieces->push_back({lo[0] + i, lo[1] + j, lo[2], lo[2] + side - 1});
    }
    return;
  }
  const int half = side / 2;
  // What updateInnerOccupancy() and prune() look at: the children's maximum, and eight leaf
  // children of one value.
  float max_child = -std::numeric_limits<float>::max(), leaf_value = 0.0F;
  int leaves = 0;
  bool leaves_equal = true;
  for (unsigned c = 0; c < 8; ++c) {
    if (!tree.nodeChildExists(node, c)) continue;
    const octomap::OcTreeNode* child = tree.getNodeChild(node, c);
    const float value = child->getLogOdds();
    max_child = std::max(max_child, value);
    if (!tree.nodeHasChildren(child)) {
      if (leaves++ == 0) leaf_value = value;
      leaves_equal = leaves_equal && value == leaf_value;
    }
  }
  if (node->getLogOdds() != max_child || (leaves == 8 && leaves_equal)) *pruned = false;
  for (unsigned c = 0; c < 8; ++c) {
    if (!tree.nodeChildExists(node, c)) continue;
    // OctoMap's child index: bit 0 x, bit 1 y, bit 2 z.
    const int child_lo[3] = {lo[0] + ((c & 1) ? half : 0), lo[1] + ((c & 2) ? half : 0),
                             lo[2] + ((c & 4) ? half : 0)};
    collect(tree, tree.getNodeChild(node, c), half, child_lo, pieces, fully_occupied, pruned);
  }
}

}  // namespace

ColumnRuns::ColumnRuns(const octomap::OcTree& tree) {
  std::vector<Piece> pieces;
  if (tree.getRoot() != nullptr) {
    const int lo[3] = {0, 0, 0};
    collect(tree, tree.getRoot(), 1 << tree.getTreeDepth(), lo, &pieces, &only_fully_occupied_,
            &pruned_);
  }
  if (pieces.empty()) {
    begin_.assign(1, 0);
    return;
  }
  int min_x = std::numeric_limits<int>::max(), max_x = std::numeric_limits<int>::min();
  int min_y = min_x, max_y = max_x;
  for (const Piece& p : pieces) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  x0_ = min_x;
  y0_ = min_y;
  nx_ = max_x - min_x + 1;
  ny_ = max_y - min_y + 1;
  const std::size_t columns = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (columns > kMaxColumns) {
    std::ostringstream os;
    os << "map extent " << nx_ << " x " << ny_ << " cells needs more than 2^26 columns";
    throw Error(Status::kInvalidInput, os.str());
  }
  // Counting sort by column, then sort and merge the (few) pieces of each column.
  std::vector<std::uint32_t> start(columns + 1, 0);
  for (const Piece& p : pieces)
    ++start[index(p.x, p.y) + 1];
  for (std::size_t c = 0; c < columns; ++c)
    start[c + 1] += start[c];
  std::vector<Run> sorted(pieces.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const Piece& p : pieces)
      sorted[fill[index(p.x, p.y)]++] = {p.lo, p.hi};
  }
  pieces.clear();
  pieces.shrink_to_fit();
  begin_.assign(columns + 1, 0);
  runs_.reserve(sorted.size());
  for (std::size_t c = 0; c < columns; ++c) {
    const auto first = sorted.begin() + start[c], last = sorted.begin() + start[c + 1];
    if (last - first > 1) std::sort(first, last);
    const std::size_t column_begin = runs_.size();
    for (auto r = first; r != last; ++r) {
      if (runs_.size() > column_begin && r->first <= runs_.back().second + 1) {
        runs_.back().second = std::max(runs_.back().second, r->second);
      } else {
        runs_.push_back(*r);
      }
    }
    for (std::size_t i = column_begin; i < runs_.size(); ++i)
      cells_ += static_cast<std::size_t>(runs_[i].second - runs_[i].first + 1);
    begin_[c + 1] = static_cast<std::uint32_t>(runs_.size());
  }
}

ColumnRuns::ColumnRuns(int x0, int y0, int nx, int ny, std::vector<std::uint32_t> begin,
                       std::vector<Run> runs)
    : x0_(x0), y0_(y0), nx_(nx), ny_(ny), begin_(std::move(begin)), runs_(std::move(runs)) {
  for (const Run& r : runs_)
    cells_ += static_cast<std::size_t>(r.second - r.first + 1);
}

bool ColumnRuns::occupied(int x, int y, int z) const {
  for (const Run& r : runs(x, y)) {
    if (z < r.first) return false;
    if (z <= r.second) return true;
  }
  return false;
}

}  // namespace tracked_planner::terrain
