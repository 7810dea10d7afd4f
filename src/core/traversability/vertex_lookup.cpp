#include "tracked_planner/traversability/vertex_lookup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nanoflann.hpp>

#include "tracked_planner/common/status.h"

namespace tracked_planner::traversability {
namespace {

// nanoflann dataset adaptor over a vector of points.
struct PointsAdaptor {
  const std::vector<Eigen::Vector3f>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox& /*bb*/) const {
    return false;
  }
};

// Single nearest neighbour whose search radius starts at the threshold, so nanoflann prunes
// every branch farther than it (the stock KNNResultSet starts at +max).
class NearestWithin {
 public:
  explicit NearestWithin(float max_d2) : best_d2_(max_d2) {}
  size_t size() const { return best_ == VertexLookup::kNone ? 0 : 1; }
  bool full() const { return true; }
  bool addPoint(float d2, uint32_t index) {
    if (d2 < best_d2_) {
      best_d2_ = d2;
      best_ = index;
    }
    return true;
  }
  float worstDist() const { return best_d2_; }
  uint32_t best() const { return best_; }

 private:
  float best_d2_;
  uint32_t best_ = VertexLookup::kNone;
};

}  // namespace

struct VertexLookup::Index {
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>,
                                          PointsAdaptor, 3, uint32_t>;
  PointsAdaptor adaptor;
  Tree tree;
  explicit Index(const std::vector<Eigen::Vector3f>* points)
      : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

VertexLookup::VertexLookup(std::vector<Eigen::Vector3f> points, std::vector<uint32_t> ids)
    : points_(std::move(points)), ids_(std::move(ids)) {
  if (points_.size() != ids_.size()) {
    throw Error(Status::kInvalidInput, "vertex lookup: points and ids differ in size");
  }
  if (points_.size() >= kNone) throw Error(Status::kInvalidInput, "vertex lookup: too many points");
  sortByMortonCode();
  index_ = std::make_unique<Index>(&points_);  // builds the tree
}

VertexLookup::~VertexLookup() = default;

void VertexLookup::sortByMortonCode() {
  if (points_.size() < 2) return;
  Eigen::Vector3f lo = points_[0], hi = points_[0];
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3f scale =
      (hi - lo).cwiseMax(Eigen::Vector3f::Constant(1e-6F)).cwiseInverse() * 2097151.0F;
  auto spread = [](uint64_t v) {  // 21 bits -> every third bit
    v &= 0x1FFFFF;
    v = (v | v << 32) & 0x1F00000000FFFFULL;
    v = (v | v << 16) & 0x1F0000FF0000FFULL;
    v = (v | v << 8) & 0x100F00F00F00F00FULL;
    v = (v | v << 4) & 0x10C30C30C30C30C3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  std::vector<std::pair<uint64_t, uint32_t>> order(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3f q = (points_[i] - lo).cwiseProduct(scale);
    order[i] = {spread(static_cast<uint64_t>(q.x())) | spread(static_cast<uint64_t>(q.y())) << 1 |
                    spread(static_cast<uint64_t>(q.z())) << 2,
                static_cast<uint32_t>(i)};
  }
  std::sort(order.begin(), order.end());
  std::vector<Eigen::Vector3f> points(points_.size());
  std::vector<uint32_t> ids(ids_.size());
  for (size_t i = 0; i < order.size(); ++i) {
    points[i] = points_[order[i].second];
    ids[i] = ids_[order[i].second];
  }
  points_.swap(points);
  ids_.swap(ids);
}

uint32_t VertexLookup::nearestSlot(const Eigen::Vector3d& p, double max_distance) const {
  if (points_.empty() || !p.allFinite() || !(max_distance >= 0.0)) return kNone;
  const float query[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z())};
  // Inclusive threshold: nanoflann only accepts strictly smaller distances.
  const float max_d2 = std::nextafter(static_cast<float>(max_distance * max_distance),
                                      std::numeric_limits<float>::max());
  NearestWithin result(max_d2);
  index_->tree.findNeighbors(result, query, nanoflann::SearchParams());
  return result.best();
}

}  // namespace tracked_planner::traversability
