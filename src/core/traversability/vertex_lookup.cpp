#include "tracked_planner/traversability/vertex_lookup.h"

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
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>,
                                                   PointsAdaptor, 3, uint32_t>;
  PointsAdaptor adaptor;
  Tree tree;
  explicit Index(const std::vector<Eigen::Vector3f>* points)
      : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

VertexLookup::VertexLookup(std::vector<Eigen::Vector3f> points, std::vector<uint32_t> ids)
    : points_(std::move(points)), ids_(std::move(ids)) {
  if (points_.size() != ids_.size()) {
    throw Error(Status::kInvalidInput, "vertex lookup: points and ids differ in size");
  }
  if (points_.size() >= kNone) throw Error(Status::kInvalidInput, "vertex lookup: too many points");
  index_ = std::make_unique<Index>(&points_);  // builds the tree
}

VertexLookup::~VertexLookup() = default;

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
