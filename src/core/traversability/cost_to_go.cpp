#include "tracked_planner/traversability/cost_to_go.h"

#include <functional>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/two_bit_color_map.hpp>
#include <boost/property_map/property_map.hpp>

#include "tracked_planner/common/status.h"

namespace tracked_planner::traversability {

std::vector<double> computeCostToGo(const WeightedGraph& graph,
                                    const std::vector<uint32_t>& sources) {
  const auto& g = graph.bgl();
  std::vector<double> distance(graph.numVertices(), kUnreachable);
  for (uint32_t s : sources) {
    if (s >= graph.numVertices())
      throw Error(Status::kInvalidInput, "cost-to-go source out of range");
  }
  if (sources.empty() || graph.numVertices() == 0) return distance;

  const auto index = boost::get(boost::vertex_index, g);
  const auto weight =
      boost::make_iterator_property_map(graph.weights().begin(), boost::get(boost::edge_index, g));
  const auto dist = boost::make_iterator_property_map(distance.begin(), index);
  boost::two_bit_color_map<decltype(index)> color(graph.numVertices(), index);
  // No predecessors needed: only the labels are used.
  boost::dijkstra_shortest_paths(g, sources.begin(), sources.end(), boost::dummy_property_map(),
                                 dist, weight, index, std::less<double>(),
                                 boost::closed_plus<double>(kUnreachable), kUnreachable, 0.0,
                                 boost::default_dijkstra_visitor(), color);
  return distance;
}

}  // namespace tracked_planner::traversability
