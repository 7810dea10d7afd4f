#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/settings.h"
#include "tracked_planner/traversability/surface_extraction.h"
#include "tracked_planner/traversability/terrain_classification.h"

namespace tracked_planner::traversability {

/// @brief An undirected weighted edge (u, v, weight >= 0).
struct WeightedEdge {
  uint32_t u = 0;       ///< @brief One end.
  uint32_t v = 0;       ///< @brief The other end.
  double weight = 0.0;  ///< @brief Non-negative weight.
};

/// @brief Undirected weighted graph stored as a Boost.Graph compressed sparse row graph with
/// both directions of every edge (CSR is the most compact and cache-friendly BGL graph, and
/// it is immutable, which is all a per-map graph needs).
class WeightedGraph {
 public:
  /// @brief BGL graph type; edge weights are indexed by the CSR edge index.
  using Bgl =
      boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                         boost::no_property, uint32_t, uint32_t>;

  /// @brief An empty graph.
  WeightedGraph() = default;

  /// @brief Builds from undirected edges (each stored in both directions); throws
  /// Error(kInvalidInput) for out-of-range vertices or negative/NaN weights.
  static WeightedGraph fromEdges(size_t num_vertices, const std::vector<WeightedEdge>& edges);

  /// @brief Builds from directed arcs already sorted by source (both directions present).
  static WeightedGraph fromSortedArcs(size_t num_vertices,
                                      const std::vector<std::pair<uint32_t, uint32_t>>& arcs,
                                      std::vector<double> weights);

  /// @brief Number of vertices.
  size_t numVertices() const { return num_vertices_; }
  /// @brief Number of undirected edges.
  size_t numEdges() const { return weights_.size() / 2; }
  /// @brief Number of outgoing arcs of v (its degree).
  size_t degree(uint32_t v) const;
  /// @brief The BGL graph.
  const Bgl& bgl() const { return graph_; }
  /// @brief Weight of each arc, indexed by BGL edge index.
  const std::vector<double>& weights() const { return weights_; }

  /// @brief Calls f(target, weight) for every arc leaving v.
  template <typename F>
  void forEachNeighbour(uint32_t v, F&& f) const {
    auto [first, last] = boost::out_edges(v, graph_);
    for (; first != last; ++first) {
      f(static_cast<uint32_t>(boost::target(*first, graph_)), weights_[first->idx]);
    }
  }

 private:
  size_t num_vertices_ = 0;
  Bgl graph_;
  std::vector<double> weights_;
};

/// @brief Connects neighbouring traversable surface points.
///
/// Along each primitive grid direction within `edge_radius_voxels` (16 directions at 2.3) the
/// edge goes to the first column holding surface on the same level (height difference at most
/// max_step); columns without such surface are scan holes, bridged up to `max_gap` unless an
/// occupied voxel stands in the body band. No edge to obstacle points or across higher steps.
/// Weight = 3D length * mean cost of the two ends (* (1 + gap_weight) across a hole).
WeightedGraph buildTerrainGraph(const Surface& surface, const TerrainAttributes& attributes,
                                const OccupancyColumns& columns,
                                const TraversabilitySettings& settings);

}  // namespace tracked_planner::traversability
