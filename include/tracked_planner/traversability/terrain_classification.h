#pragma once

#include <cstdint>
#include <vector>

#include "tracked_planner/traversability/normal_estimation.h"
#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/settings.h"
#include "tracked_planner/traversability/surface_extraction.h"

namespace tracked_planner::traversability {

/// @brief Terrain class of a surface point; the numeric values are stable (markers, PNG).
enum class TerrainClass : uint8_t {
  kFlat = 0,      ///< Normal tilt below flat_slope_deg.
  kSlope = 1,     ///< Tilted, but within max_slope_deg (max_stairs_slope_deg when stepped).
  kStepEdge = 2,  ///< A climbable height jump next to the point.
  kObstacle = 3,  ///< Not traversable: too steep, body collision, too little support or no plane.
};

/// @brief Contract word of a class ("flat", "slope", "step_edge", "obstacle").
const char* toString(TerrainClass c);

/// @brief Heading bins of TerrainAttributes::blocked_headings over half a turn.
constexpr int kHeadingBins = 8;

/// @brief The bin of a heading (rad; either direction of travel).
int headingBin(double yaw);

/// @brief Per-point classification and locomotion cost.
struct TerrainAttributes {
  /// @brief Class of each surface point.
  std::vector<TerrainClass> classes;
  /// @brief Cost factor >= 1 per metre travelled; +infinity for obstacles.
  std::vector<float> cost;
  /// @brief Normal tilt (degrees); 90 when no plane could be fitted.
  std::vector<float> slope_deg;
  /// @brief Largest height jump to an adjacent point w.r.t. the local plane (m).
  std::vector<float> step_height;
  /// @brief Horizontal distance to the nearest body-colliding voxel (m); +inf when farther than
  /// the footprint's circumscribed radius.
  std::vector<float> obstacle_distance;

  /// @brief Fraction of the inscribed footprint disc's columns carrying surface near the plane.
  std::vector<float> support;

  /// @brief Per point, bit k set when the footprint rectangle centred there and headed
  /// k x 22.5 degrees (either way) holds min_obstacle_voxels voxels in the body band: the robot
  /// can stand there, but not along that heading (kHeadingBins bins over half a turn).
  std::vector<std::uint8_t> blocked_headings;

  /// @brief True when a point may carry the robot.
  bool traversable(size_t i) const { return classes[i] != TerrainClass::kObstacle; }
};

/// @brief Classifies every surface point and computes its cost.
///
/// Body collision: occupied voxels within half the footprint width (horizontally) whose height
/// above the local plane is between max_step and min_clearance make the point an obstacle;
/// between that and the circumscribed radius they add a proximity cost. Measuring heights from
/// the fitted plane keeps ramps and stairs free while walls and tall steps block. Stepped
/// terrain (a step edge within half the footprint width) tilted past max_stairs_slope_deg
/// blocks: a flight the robot cannot climb, where a ramp of that tilt would be drivable.
/// Underbody (when underbody_clearance and underbody_radius are > 0): a surface point standing
/// more than max(underbody_clearance, max_step / 2) above the robot-size plane (least squares
/// over the level's points within half the footprint length) under the chassis would carry the
/// robot on its belly. With underbody_length x underbody_width it blocks the heading bins whose
/// chassis rectangle (widened to hold the chassis turned across its bin) covers it, and the
/// point only when every bin is blocked; without them anything within underbody_radius blocks
/// the point.
TerrainAttributes classifyTerrain(const Surface& surface, const SurfaceNormals& normals,
                                  const OccupancyColumns& columns,
                                  const TraversabilitySettings& settings);

}  // namespace tracked_planner::traversability
