#include "tracked_planner/traversability/heuristic.h"

#include <algorithm>
#include <chrono>
#include <limits>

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
  validate(settings);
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
  g->buildColumnCells();
  g->timings_.kdtree = secondsSince(t);

  const StageTimings& s = g->timings_;
  g->timings_.total = s.surface + s.normals + s.classify + s.graph + s.kdtree;
  return g;
}

void TraversabilityGraph::buildColumnCells() {
  cells_.assign(columns_.numColumns(), ColumnCell{});
  for (size_t col = 0; col < cells_.size(); ++col) {
    for (uint32_t v = surface_.column_begin[col]; v < surface_.column_begin[col + 1]; ++v) {
      if (!attributes_.traversable(v)) continue;
      ColumnCell& c = cells_[col];
      c.vertex = c.vertex == VertexLookup::kNone ? v : kMulti;
      c.z = surface_.points[v].z();
    }
  }
}

uint32_t TraversabilityGraph::nearestTraversable(const Eigen::Vector3d& p,
                                                 double max_distance) const {
  if (!p.allFinite() || !(max_distance >= 0.0)) return VertexLookup::kNone;
  int cx = 0, cy = 0;
  if (columns_.columnOf(p.x(), p.y(), &cx, &cy)) {
    const double res = columns_.resolution();
    const double ox = p.x() - columns_.x(cx);  // offset of p from its column centre
    const double oy = p.y() - columns_.y(cy);
    double best = std::numeric_limits<double>::infinity();
    uint32_t best_v = VertexLookup::kNone;
    for (int dx = -1; dx <= 1; ++dx) {
      if (cx + dx < 0 || cx + dx >= columns_.sizeX()) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        if (cy + dy < 0 || cy + dy >= columns_.sizeY()) continue;
        const size_t col = columns_.index(cx + dx, cy + dy);
        const ColumnCell& cell = cells_[col];
        if (cell.vertex == VertexLookup::kNone) continue;
        const double hx = dx * res - ox, hy = dy * res - oy;
        if (cell.vertex != kMulti) {
          const double dz = cell.z - p.z();
          const double d2 = hx * hx + hy * hy + dz * dz;
          if (d2 < best) best = d2, best_v = cell.vertex;
          continue;
        }
        for (uint32_t v = surface_.column_begin[col]; v < surface_.column_begin[col + 1]; ++v) {
          if (!attributes_.traversable(v)) continue;
          const double dz = surface_.points[v].z() - p.z();
          const double d2 = hx * hx + hy * hy + dz * dz;
          if (d2 < best) best = d2, best_v = v;
        }
      }
    }
    // Any vertex outside the block is farther than `border` horizontally.
    const double border = std::min(1.5 * res - std::abs(ox), 1.5 * res - std::abs(oy));
    const double limit = std::min(border, max_distance);
    if (best <= limit * limit) return best_v;
    if (border >= max_distance) return VertexLookup::kNone;  // nothing closer anywhere
  }
  return lookup_->nearest(p, max_distance);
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
  goal_ =
      snapGoal(goal, g.columns(), g.surface(), g.attributes(), g.graph(), g.lookup(), g.settings());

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
  for (double l : labels_)
    num_reachable_ += std::isfinite(l) ? 1 : 0;
}

double Heuristic::h(const Eigen::Vector3d& p) const {
  const uint32_t v = graph_->nearestTraversable(p, max_distance_);
  return v == VertexLookup::kNone ? kUnknown : labels_[v];
}

void Heuristic::h(const Eigen::Vector3d* points, size_t count, double* out) const {
  for (size_t i = 0; i < count; ++i)
    out[i] = h(points[i]);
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
