#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "tracked_planner/traversability/cost_to_go.h"
#include "tracked_planner/traversability/goal_snapping.h"
#include "tracked_planner/traversability/normal_estimation.h"
#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/settings.h"
#include "tracked_planner/traversability/surface_extraction.h"
#include "tracked_planner/traversability/terrain_classification.h"
#include "tracked_planner/traversability/terrain_graph.h"
#include "tracked_planner/traversability/vertex_lookup.h"

namespace tracked_planner::traversability {

/// @brief Wall-clock seconds per pipeline stage (the `timings_s` of `heuristic --json`).
struct StageTimings {
  double surface = 0.0;   ///< @brief Column runs + surface extraction.
  double normals = 0.0;   ///< @brief PCL plane fits.
  double classify = 0.0;  ///< @brief Classes, body collision, costs.
  double graph = 0.0;     ///< @brief Edges and the CSR graph.
  double dijkstra = 0.0;  ///< @brief Goal snapping, sources and cost-to-go.
  double kdtree = 0.0;    ///< @brief nanoflann index over traversable vertices.
  double total = 0.0;     ///< @brief Sum of the stages.
};

/// @brief Everything that depends on the map only: surface, normals, classes, costs, graph
/// and the kd-tree. Build once per map and share between goals (the ROS node does).
class TraversabilityGraph {
 public:
  /// @brief Runs the per-map pipeline. Throws Error(kInvalidInput) for bad settings, an empty
  /// map or a map without surface.
  static std::shared_ptr<const TraversabilityGraph> build(
      const octomap::OcTree& tree, const TraversabilitySettings& settings = {});

  /// @brief Number of vertices (all surface points, obstacles included).
  size_t numVertices() const { return surface_.size(); }
  /// @brief Number of undirected edges.
  size_t numEdges() const { return graph_.numEdges(); }
  /// @brief Number of traversable vertices (those in the kd-tree).
  size_t numTraversable() const { return lookup_->size(); }

  /// @brief Id of the traversable vertex nearest to p (3D) if within max_distance, else
  /// VertexLookup::kNone. Exact: the 3 x 3 columns around p answer when they provably hold
  /// the nearest vertex (queries near the surface, the planner's case), the kd-tree otherwise.
  uint32_t nearestTraversable(const Eigen::Vector3d& p, double max_distance) const;

  /// @brief Vertex contact points (ROS markers, PNG).
  const std::vector<Eigen::Vector3f>& positions() const { return surface_.points; }
  /// @brief Vertex normals (zero where no plane could be fitted).
  const std::vector<Eigen::Vector3f>& normals() const { return normals_.normals; }
  /// @brief Vertex classes.
  const std::vector<TerrainClass>& classes() const { return attributes_.classes; }
  /// @brief Vertex cost factors (+inf for obstacles).
  const std::vector<float>& costs() const { return attributes_.cost; }

  /// @brief Stage outputs, for tests, debugging and visualisation.
  const OccupancyColumns& columns() const { return columns_; }
  const Surface& surface() const { return surface_; }                  ///< @brief See columns().
  const SurfaceNormals& surfaceNormals() const { return normals_; }    ///< @brief See columns().
  const TerrainAttributes& attributes() const { return attributes_; }  ///< @brief See columns().
  const WeightedGraph& graph() const { return graph_; }                ///< @brief See columns().
  const VertexLookup& lookup() const { return *lookup_; }              ///< @brief See columns().
  /// @brief The settings the graph was built with.
  const TraversabilitySettings& settings() const { return settings_; }
  /// @brief Stage timings (dijkstra is 0: it is per goal).
  const StageTimings& timings() const { return timings_; }

 private:
  TraversabilityGraph() = default;
  void buildColumnCells();

  // Compact per-column view of the traversable vertices for the lookup fast path: 8 bytes a
  // column, so a 3 x 3 block costs three cache lines.
  struct ColumnCell {
    float z = 0.0F;
    uint32_t vertex = VertexLookup::kNone;  // kMulti: several traversable floors
  };
  static constexpr uint32_t kMulti = VertexLookup::kNone - 1;

  TraversabilitySettings settings_;
  OccupancyColumns columns_;
  Surface surface_;
  SurfaceNormals normals_;
  TerrainAttributes attributes_;
  WeightedGraph graph_;
  std::unique_ptr<VertexLookup> lookup_;
  std::vector<ColumnCell> cells_;
  StageTimings timings_;
};

/// @brief Cost-to-go to one goal over a TraversabilityGraph, and the h(p) lookup.
///
/// h(p) is the label of the traversable vertex nearest to p (query with the ground-contact
/// point) if it is within `lookup_max_distance`, else kUnknown (quiet NaN: test with
/// isUnknown()). Unreachable regions give kUnreachable (+inf). All queries are const and
/// thread-safe.
class Heuristic {
 public:
  /// @brief Returned by h() when no vertex is near the query.
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  /// @brief True for the kUnknown value.
  static bool isUnknown(double h) { return std::isnan(h); }

  /// @brief Snaps the goal and runs Dijkstra from every traversable vertex connected to the
  /// snapped goal within `goal_radius` (all labelled 0). Throws Error(kInvalidGoal /
  /// kUnreachableGoal) as snapGoal() does, and Error(kInvalidGoal) for a bad radius.
  Heuristic(std::shared_ptr<const TraversabilityGraph> graph, const Eigen::Vector3d& goal,
            double goal_radius);

  /// @brief Cost-to-go estimate at a ground-contact point (see class comment).
  double h(const Eigen::Vector3d& p) const;
  /// @brief Batch query: out[i] = h(points[i]) for i < count.
  void h(const Eigen::Vector3d* points, size_t count, double* out) const;
  /// @brief Batch query returning a vector.
  std::vector<double> h(const std::vector<Eigen::Vector3d>& points) const;

  /// @brief The snapped goal (a vertex contact point).
  const Eigen::Vector3d& goal() const { return goal_.position; }
  /// @brief The goal as requested.
  const Eigen::Vector3d& requestedGoal() const { return requested_goal_; }
  /// @brief Vertex id of the snapped goal.
  uint32_t goalVertex() const { return goal_.vertex; }
  /// @brief Goal radius used for the sources.
  double goalRadius() const { return goal_radius_; }
  /// @brief Number of Dijkstra sources.
  size_t numSources() const { return num_sources_; }
  /// @brief Cost-to-go label per vertex (kUnreachable for unreachable and obstacle vertices).
  const std::vector<double>& labels() const { return labels_; }
  /// @brief Number of vertices with a finite label.
  size_t numReachable() const { return num_reachable_; }
  /// @brief The per-map graph.
  const TraversabilityGraph& graph() const { return *graph_; }
  /// @brief Shared handle to the per-map graph.
  const std::shared_ptr<const TraversabilityGraph>& graphPtr() const { return graph_; }
  /// @brief The graph's stage timings plus this goal's dijkstra; total includes both.
  StageTimings timings() const;

 private:
  std::shared_ptr<const TraversabilityGraph> graph_;
  Eigen::Vector3d requested_goal_;
  SnappedGoal goal_;
  double goal_radius_ = 0.0;
  double max_distance_ = 0.0;
  size_t num_sources_ = 0;
  size_t num_reachable_ = 0;
  double dijkstra_s_ = 0.0;
  std::vector<double> labels_;
};

/// @brief Convenience: build the graph for `tree` and the heuristic for one goal.
Heuristic buildHeuristic(const octomap::OcTree& tree, const Eigen::Vector3d& goal,
                         double goal_radius, const TraversabilitySettings& settings = {});

}  // namespace tracked_planner::traversability
