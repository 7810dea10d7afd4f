#include "tracked_planner/traversability/terrain_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tracked_planner/common/status.h"
#include "tracked_planner/traversability/column_offsets.h"

namespace tracked_planner::traversability {
namespace {
constexpr uint32_t VertexNone = 0xFFFFFFFFu;
}  // namespace

WeightedGraph WeightedGraph::fromEdges(size_t num_vertices, const std::vector<WeightedEdge>& edges) {
  for (const auto& e : edges) {
    if (e.u >= num_vertices || e.v >= num_vertices) {
      throw Error(Status::kInvalidInput, "graph edge refers to a vertex out of range");
    }
    if (!(e.weight >= 0.0)) throw Error(Status::kInvalidInput, "graph edge weight is negative or NaN");
  }
  // Counting sort of both directions by source: linear, and CSR wants sorted sources.
  std::vector<uint32_t> begin(num_vertices + 1, 0);
  for (const auto& e : edges) {
    ++begin[e.u + 1];
    ++begin[e.v + 1];
  }
  for (size_t i = 0; i < num_vertices; ++i) begin[i + 1] += begin[i];
  std::vector<std::pair<uint32_t, uint32_t>> arcs(edges.size() * 2);
  std::vector<double> w(edges.size() * 2);
  for (const auto& e : edges) {
    const uint32_t a = begin[e.u]++;
    arcs[a] = {e.u, e.v};
    w[a] = e.weight;
    const uint32_t b = begin[e.v]++;
    arcs[b] = {e.v, e.u};
    w[b] = e.weight;
  }
  return fromSortedArcs(num_vertices, arcs, std::move(w));
}

WeightedGraph WeightedGraph::fromSortedArcs(size_t num_vertices,
                                            const std::vector<std::pair<uint32_t, uint32_t>>& arcs,
                                            std::vector<double> weights) {
  WeightedGraph g;
  g.num_vertices_ = num_vertices;
  // CSR keeps the input order for sorted arcs, so arc i has edge index i and weight[i].
  g.graph_ = Bgl(boost::edges_are_sorted, arcs.begin(), arcs.end(),
                 static_cast<uint32_t>(num_vertices), static_cast<uint32_t>(arcs.size()));
  g.weights_ = std::move(weights);
  return g;
}

size_t WeightedGraph::degree(uint32_t v) const { return boost::out_degree(v, graph_); }

WeightedGraph buildTerrainGraph(const Surface& surface, const TerrainAttributes& attributes,
                                const OccupancyColumns& columns,
                                const TraversabilitySettings& settings) {
  const double res = columns.resolution();
  // Half of the primitive directions: each undirected edge is found once, from its lower end.
  std::vector<ColumnOffset> directions;
  for (const auto& o : primitiveOffsetsWithin(settings.edge_radius_voxels, res)) {
    if (o.dx > 0 || (o.dx == 0 && o.dy > 0)) directions.push_back(o);
  }
  const int ny = columns.sizeY();
  const size_t n = surface.size();
  const float max_dz = static_cast<float>(settings.max_step + 1e-4);

  std::vector<WeightedEdge> edges;
  edges.reserve(n * directions.size());
  for (size_t u = 0; u < n; ++u) {
    if (!attributes.traversable(u)) continue;
    const int cx = static_cast<int>(surface.column[u] / ny);
    const int cy = static_cast<int>(surface.column[u] % ny);
    const Eigen::Vector3f& pu = surface.points[u];
    const double cu = attributes.cost[u];
    // Body band above u: an occupied voxel there in a hole column blocks a bridge.
    const double band_lo = pu.z() + settings.max_step + 1e-4;
    const double band_hi = pu.z() + settings.min_clearance - 1e-4;
    for (const auto& o : directions) {
      // March along the direction to the first column with surface on u's level; columns
      // without it (scan holes) are bridged up to max_gap.
      const int steps = std::max(1, static_cast<int>(std::floor(settings.max_gap / o.distance + 1e-9)));
      for (int k = 1; k <= steps; ++k) {
        const int x = cx + k * o.dx, y = cy + k * o.dy;
        if (!columns.contains(x, y)) break;
        const size_t col = columns.index(x, y);
        uint32_t found = VertexNone;
        for (uint32_t v = surface.column_begin[col]; v < surface.column_begin[col + 1]; ++v) {
          if (std::abs(surface.points[v].z() - pu.z()) <= max_dz) {
            found = v;
            break;
          }
        }
        if (found != VertexNone) {
          if (attributes.traversable(found)) {
            const double dz = surface.points[found].z() - pu.z();
            const double dxy = k * o.distance;
            const double length = std::sqrt(dxy * dxy + dz * dz);
            const double unknown = k > 1 ? 1.0 + settings.gap_weight : 1.0;
            edges.push_back({static_cast<uint32_t>(u), found,
                             length * 0.5 * (cu + attributes.cost[found]) * unknown});
          }
          break;  // never jump over a point, traversable or not
        }
        bool blocked = false;
        for (const OccupiedRun* r = columns.runsBegin(col); r != columns.runsEnd(col); ++r) {
          if (columns.zTop(r->hi) > band_lo && columns.zBottom(r->lo) < band_hi) {
            blocked = true;
            break;
          }
        }
        if (blocked) break;
      }
    }
  }
  return WeightedGraph::fromEdges(n, edges);
}

}  // namespace tracked_planner::traversability
