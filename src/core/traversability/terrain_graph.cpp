#include "tracked_planner/traversability/terrain_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "tracked_planner/common/status.h"
#include "tracked_planner/traversability/column_offsets.h"

namespace tracked_planner::traversability {
namespace {
constexpr uint32_t VertexNone = 0xFFFFFFFFu;
}  // namespace

WeightedGraph WeightedGraph::fromEdges(size_t num_vertices,
                                       const std::vector<WeightedEdge>& edges) {
  for (const auto& e : edges) {
    if (e.u >= num_vertices || e.v >= num_vertices) {
      throw Error(Status::kInvalidInput, "graph edge refers to a vertex out of range");
    }
    if (!(e.weight >= 0.0))
      throw Error(Status::kInvalidInput, "graph edge weight is negative or NaN");
  }
  // Counting sort of both directions by source: linear, and CSR wants sorted sources.
  std::vector<uint32_t> begin(num_vertices + 1, 0);
  for (const auto& e : edges) {
    ++begin[e.u + 1];
    ++begin[e.v + 1];
  }
  for (size_t i = 0; i < num_vertices; ++i)
    begin[i + 1] += begin[i];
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

size_t WeightedGraph::degree(uint32_t v) const {
  return boost::out_degree(v, graph_);
}

WeightedGraph buildTerrainGraph(const Surface& surface, const TerrainAttributes& attributes,
                                const OccupancyColumns& columns,
                                const TraversabilitySettings& settings) {
  const double res = columns.resolution();
  const auto directions = primitiveOffsetsWithin(settings.edge_radius_voxels, res);
  const int ny = columns.sizeY();
  const size_t n = surface.size();
  const float max_dz = static_cast<float>(settings.max_step + 1e-4);

  // Does column `col` hold surface on the level of height z?
  auto levelVertex = [&](size_t col, float z) {
    for (uint32_t v = surface.column_begin[col]; v < surface.column_begin[col + 1]; ++v) {
      if (std::abs(surface.points[v].z() - z) <= max_dz) return v;
    }
    return VertexNone;
  };
  // Does column `col` have an occupied voxel in the body band above height z?
  auto blocks = [&](size_t col, double z) {
    return columns.countInBand(col, z + settings.max_step + 1e-4, z + settings.min_clearance - 1e-4,
                               1) > 0;
  };

  // Arcs come out sorted by source (u ascending), as the CSR graph wants. The rule below is
  // symmetric in u and v, so v's march finds u exactly when u's finds v: the graph stays
  // undirected without a sort.
  std::vector<std::pair<uint32_t, uint32_t>> arcs;
  std::vector<double> weights;
  arcs.reserve(n * directions.size());
  weights.reserve(n * directions.size());
  const bool headed = attributes.blocked_headings.size() == n;  // else no heading is blocked
  std::vector<std::uint8_t> heading_bits;  // per direction, its bit in blocked_headings
  for (const auto& o : directions) {
    heading_bits.push_back(
        static_cast<std::uint8_t>(1u << headingBin(std::atan2(double(o.dy), double(o.dx)))));
  }
  for (size_t u = 0; u < n; ++u) {
    if (!attributes.traversable(u)) continue;
    const int cx = static_cast<int>(surface.column[u] / ny);
    const int cy = static_cast<int>(surface.column[u] % ny);
    const float zu = surface.points[u].z();
    const double cu = attributes.cost[u];
    for (std::size_t d = 0; d < directions.size(); ++d) {
      const auto& o = directions[d];
      const std::uint8_t bit = heading_bits[d];
      // The robot does not fit along it.
      if (headed && (attributes.blocked_headings[u] & bit)) continue;
      // March to the first column with surface on u's level; columns without it (scan holes)
      // are bridged up to max_gap unless an occupied voxel stands in the body band.
      const int steps =
          std::max(1, static_cast<int>(std::floor(settings.max_gap / o.distance + 1e-9)));
      int k = 1;
      uint32_t v = VertexNone;
      for (; k <= steps; ++k) {
        const int x = cx + k * o.dx, y = cy + k * o.dy;
        if (!columns.contains(x, y)) break;
        const size_t col = columns.index(x, y);
        v = levelVertex(col, zu);
        if (v != VertexNone || blocks(col, zu)) break;
      }
      if (v == VertexNone || !attributes.traversable(v)) continue;  // never jump over a point
      if (headed && (attributes.blocked_headings[v] & bit)) continue;
      const float zv = surface.points[v].z();
      bool bridged_ok = true;
      for (int j = 1; j < k && bridged_ok; ++j) {  // the hole seen from v's level, too
        const size_t col = columns.index(cx + j * o.dx, cy + j * o.dy);
        bridged_ok = levelVertex(col, zv) == VertexNone && !blocks(col, zv);
      }
      if (!bridged_ok) continue;
      const double dz = double(zv) - double(zu);
      const double dxy = k * o.distance;
      const double hole = k > 1 ? 1.0 + settings.gap_weight : 1.0;
      arcs.emplace_back(static_cast<uint32_t>(u), v);
      weights.push_back(std::sqrt(dxy * dxy + dz * dz) * 0.5 * (cu + attributes.cost[v]) * hole);
    }
  }
  return WeightedGraph::fromSortedArcs(n, arcs, std::move(weights));
}

}  // namespace tracked_planner::traversability
