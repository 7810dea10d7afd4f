#include "tracked_planner/traversability/heuristic.h"

#include <chrono>
#include <deque>

#include "tracked_planner/common/status.h"

namespace tracked_planner::traversability {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::shared_ptr<const TraversabilityGraph> TraversabilityGraph::build(
    const octomap::OcTree& tree, const TraversabilitySettings& settings) {
  settings.validate();
  std::shared_ptr<TraversabilityGraph> g(new TraversabilityGraph());
  g->settings_ = settings;

  auto t = Clock::now();
  g->columns_ = OccupancyColumns::fromOctree(tree);
  g->surface_ = extractSurface(tree, g->columns_, settings);
  g->timings_.surface = secondsSince(t);

  t = Clock::now();
  g->normals_ = estimateNormals(g->surface_, g->columns_, settings);
  g->timings_.normals = secondsSince(t);

  t = Clock::now();
  g->attributes_ = classifyTerrain(g->surface_, g->normals_, g->columns_, settings);
  g->timings_.classify = secondsSince(t);

  t = Clock::now();
  g->graph_ = buildTerrainGraph(g->surface_, g->attributes_, g->columns_, settings);
  g->timings_.graph = secondsSince(t);

  t = Clock::now();
  std::vector<Eigen::Vector3f> points;
  std::vector<uint32_t> ids;
  for (uint32_t i = 0; i < g->surface_.size(); ++i) {
    if (!g->attributes_.traversable(i)) continue;
    points.push_back(g->surface_.points[i]);
    ids.push_back(i);
  }
  g->lookup_ = std::make_unique<VertexLookup>(std::move(points), std::move(ids));
  g->timings_.kdtree = secondsSince(t);

  const StageTimings& s = g->timings_;
  g->timings_.total = s.surface + s.normals + s.classify + s.graph + s.kdtree;
  return g;
}

Heuristic::Heuristic(std::shared_ptr<const TraversabilityGraph> graph, const Eigen::Vector3d& goal,
                     double goal_radius)
    : graph_(std::move(graph)), requested_goal_(goal), goal_radius_(goal_radius) {
  if (!graph_) throw Error(Status::kInvalidInput, "heuristic needs a traversability graph");
  if (!std::isfinite(goal_radius) || goal_radius < 0.0) {
    throw Error(Status::kInvalidGoal, "goal radius must be finite and >= 0");
  }
  const TraversabilityGraph& g = *graph_;
  max_distance_ = g.settings().lookup_max_distance;
  const auto t = Clock::now();
  goal_ = snapGoal(goal, g.columns(), g.surface(), g.attributes(), g.graph(), g.lookup(),
                   g.settings());

  // Sources: vertices connected to the snapped goal without leaving the goal ball, so a floor
  // above or below inside the radius does not become a goal.
  std::vector<uint32_t> sources{goal_.vertex};
  std::vector<char> seen(g.numVertices(), 0);
  seen[goal_.vertex] = 1;
  const auto& points = g.positions();
  for (size_t k = 0; k < sources.size(); ++k) {
    g.graph().forEachNeighbour(sources[k], [&](uint32_t v, double) {
      if (seen[v]) return;
      seen[v] = 1;
      if ((points[v].cast<double>() - goal_.position).norm() <= goal_radius) sources.push_back(v);
    });
  }
  num_sources_ = sources.size();

  labels_ = computeCostToGo(g.graph(), sources);
  dijkstra_s_ = std::chrono::duration<double>(Clock::now() - t).count();

  num_reachable_ = 0;
  for (double l : labels_) num_reachable_ += std::isfinite(l) ? 1 : 0;
  const auto& ids = g.lookup().ids();
  slot_labels_.resize(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) slot_labels_[i] = labels_[ids[i]];
}

double Heuristic::h(const Eigen::Vector3d& p) const {
  const uint32_t slot = graph_->lookup().nearestSlot(p, max_distance_);
  return slot == VertexLookup::kNone ? kUnknown : slot_labels_[slot];
}

void Heuristic::h(const Eigen::Vector3d* points, size_t count, double* out) const {
  const VertexLookup& lookup = graph_->lookup();
  for (size_t i = 0; i < count; ++i) {
    const uint32_t slot = lookup.nearestSlot(points[i], max_distance_);
    out[i] = slot == VertexLookup::kNone ? kUnknown : slot_labels_[slot];
  }
}

std::vector<double> Heuristic::h(const std::vector<Eigen::Vector3d>& points) const {
  std::vector<double> out(points.size());
  h(points.data(), points.size(), out.data());
  return out;
}

StageTimings Heuristic::timings() const {
  StageTimings t = graph_->timings();
  t.dijkstra = dijkstra_s_;
  t.total += dijkstra_s_;
  return t;
}

Heuristic buildHeuristic(const octomap::OcTree& tree, const Eigen::Vector3d& goal,
                         double goal_radius, const TraversabilitySettings& settings) {
  return Heuristic(TraversabilityGraph::build(tree, settings), goal, goal_radius);
}

}  // namespace tracked_planner::traversability
