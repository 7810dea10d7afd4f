#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tracked_planner/common/status.h"
#include "tracked_planner/traversability/cost_to_go.h"
#include "tracked_planner/traversability/terrain_graph.h"

namespace tracked_planner::traversability {
namespace {

// Brute force: relax every edge |V| - 1 times from the sources.
std::vector<double> bellmanFord(size_t n, const std::vector<WeightedEdge>& edges,
                                const std::vector<uint32_t>& sources) {
  std::vector<double> d(n, kUnreachable);
  for (uint32_t s : sources)
    d[s] = 0.0;
  for (size_t it = 0; it + 1 < n; ++it) {
    bool changed = false;
    for (const auto& e : edges) {
      if (d[e.u] + e.weight < d[e.v]) d[e.v] = d[e.u] + e.weight, changed = true;
      if (d[e.v] + e.weight < d[e.u]) d[e.u] = d[e.v] + e.weight, changed = true;
    }
    if (!changed) break;
  }
  return d;
}

TEST(CostToGo, MatchesBellmanFordOnRandomGraphs) {
  const uint32_t seed = 20261213;
  std::mt19937 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  for (int trial = 0; trial < 200; ++trial) {
    const size_t n = 1 + rng() % 40;
    const size_t m = rng() % (3 * n + 1);
    std::vector<WeightedEdge> edges;
    for (size_t k = 0; k < m; ++k) {
      WeightedEdge e;
      e.u = static_cast<uint32_t>(rng() % n);
      e.v = static_cast<uint32_t>(rng() % n);
      e.weight = (rng() % 1000) / 100.0;  // zero weights and parallel edges included
      edges.push_back(e);
    }
    std::vector<uint32_t> sources;
    const size_t ns = 1 + rng() % 3;
    for (size_t k = 0; k < ns; ++k)
      sources.push_back(static_cast<uint32_t>(rng() % n));

    const WeightedGraph g = WeightedGraph::fromEdges(n, edges);
    EXPECT_EQ(g.numEdges(), m);
    const auto dijkstra = computeCostToGo(g, sources);
    const auto brute = bellmanFord(n, edges, sources);
    ASSERT_EQ(dijkstra.size(), n);
    for (size_t v = 0; v < n; ++v) {
      if (std::isinf(brute[v])) {
        EXPECT_TRUE(std::isinf(dijkstra[v])) << "trial " << trial << " vertex " << v;
      } else {
        EXPECT_NEAR(dijkstra[v], brute[v], 1e-9) << "trial " << trial << " vertex " << v;
      }
    }
  }
}

TEST(CostToGo, NoSourcesMeansAllUnreachable) {
  const WeightedGraph g = WeightedGraph::fromEdges(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  for (double d : computeCostToGo(g, {}))
    EXPECT_TRUE(std::isinf(d));
}

TEST(CostToGo, RejectsBadInput) {
  EXPECT_THROW(WeightedGraph::fromEdges(2, {{0, 5, 1.0}}), Error);
  EXPECT_THROW(WeightedGraph::fromEdges(2, {{0, 1, -1.0}}), Error);
  EXPECT_THROW(WeightedGraph::fromEdges(2, {{0, 1, std::nan("")}}), Error);
  const WeightedGraph g = WeightedGraph::fromEdges(2, {{0, 1, 1.0}});
  EXPECT_THROW(computeCostToGo(g, {7}), Error);
}

}  // namespace
}  // namespace tracked_planner::traversability
