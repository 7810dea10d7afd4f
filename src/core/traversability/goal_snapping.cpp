#include "tracked_planner/traversability/goal_snapping.h"
#include "tracked_planner/common/point_text.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/traversability/column_offsets.h"

namespace tracked_planner::traversability {
SnappedGoal snapGoal(const Eigen::Vector3d& goal, const OccupancyColumns& columns,
                     const Surface& surface, const TerrainAttributes& attributes,
                     const WeightedGraph& graph, const VertexLookup& traversable_lookup,
                     const TraversabilitySettings& settings) {
  const double tol = settings.goal_snap_tolerance;
  if (!goal.allFinite())
    throw Error(Status::kInvalidGoal, "goal " + pointText(goal) + " is not finite");

  int cx = 0, cy = 0;
  if (!columns.columnOf(goal.x(), goal.y(), &cx, &cy)) {
    std::ostringstream os;
    os.precision(4);
    os << "goal " << pointText(goal) << " is off the map (x " << columns.x(0) << ".."
       << columns.x(columns.sizeX() - 1) << ", y " << columns.y(0) << ".."
       << columns.y(columns.sizeY() - 1) << ")";
    throw Error(Status::kInvalidGoal, os.str());
  }

  const size_t col = columns.index(cx, cy);
  for (const OccupiedRun* r = columns.runsBegin(col); r != columns.runsEnd(col); ++r) {
    const double bottom = columns.zBottom(r->lo);
    const double top = columns.zTop(r->hi);
    if (goal.z() > bottom && goal.z() < top - tol) {
      std::ostringstream os;
      os.precision(3);
      os << "goal " << pointText(goal) << " is inside an obstacle (occupied from z " << bottom
         << " to " << top << ")";
      throw Error(Status::kInvalidGoal, os.str());
    }
  }

  // Any surface (traversable or not) within the tolerance? Otherwise the goal floats.
  double nearest_surface = std::numeric_limits<double>::infinity();
  uint32_t nearest_any = VertexLookup::kNone;
  for (const auto& o : columnOffsetsWithin(tol, columns.resolution())) {
    if (!columns.contains(cx + o.dx, cy + o.dy)) continue;
    const size_t c = columns.index(cx + o.dx, cy + o.dy);
    for (uint32_t j = surface.column_begin[c]; j < surface.column_begin[c + 1]; ++j) {
      const double d = (surface.points[j].cast<double>() - goal).norm();
      if (d < nearest_surface) {
        nearest_surface = d;
        nearest_any = j;
      }
    }
  }
  if (nearest_any == VertexLookup::kNone || nearest_surface > tol) {
    std::ostringstream os;
    os.precision(3);
    os << "goal " << pointText(goal) << " is not on a surface (in the air?): no surface within "
       << tol << " m";
    for (uint32_t j = surface.column_begin[col + 1]; j > surface.column_begin[col]; --j) {
      if (surface.points[j - 1].z() < goal.z()) {
        os << ", the ground below is " << goal.z() - surface.points[j - 1].z() << " m lower";
        break;
      }
    }
    throw Error(Status::kInvalidGoal, os.str());
  }

  const uint32_t v = traversable_lookup.nearest(goal, tol);
  if (v == VertexLookup::kNone) {
    std::ostringstream os;
    os.precision(3);
    os << "goal " << pointText(goal) << " is on non-traversable terrain ("
       << toString(attributes.classes[nearest_any]) << ", slope "
       << attributes.slope_deg[nearest_any] << " deg) with no traversable point within " << tol
       << " m";
    throw Error(Status::kUnreachableGoal, os.str());
  }
  if (graph.degree(v) == 0) {
    throw Error(
        Status::kUnreachableGoal,
        "goal " + pointText(goal) + " snaps to an isolated point with no traversable neighbour");
  }
  SnappedGoal s;
  s.vertex = v;
  s.position = surface.points[v].cast<double>();
  s.distance = (s.position - goal).norm();
  return s;
}

}  // namespace tracked_planner::traversability
