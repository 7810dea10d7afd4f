#include "tracked_planner/traversability/terrain_classification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

#include <Eigen/Dense>

#include "tracked_planner/common/plane_fit.h"
#include "tracked_planner/traversability/column_offsets.h"
#include "tracked_planner/traversability/track_strips.h"

namespace tracked_planner::traversability {

namespace {

// Heights above the robot-size plane under the chassis: for each of `chassis_offsets`, its
// highest surface point on this level above the plane fitted (least squares,
// z = c + a dx + b dy) to the surface points on this level within `plane_offsets` (-inf where
// there is none). Points on the level lie within `band` of the local plane (gx, gy through z).
// False when there is no plane.
bool underbodyHeights(const Surface& surface, const OccupancyColumns& columns, int cx, int cy,
                      double z, double gx, double gy, double band,
                      const std::vector<ColumnOffset>& plane_offsets,
                      const std::vector<ColumnOffset>& chassis_offsets,
                      std::vector<double>* heights) {
  const double res = columns.resolution();
  const auto levelPoints = [&](const ColumnOffset& o, auto&& f) {
    if (!columns.contains(cx + o.dx, cy + o.dy)) return;
    const size_t col = columns.index(cx + o.dx, cy + o.dy);
    const double dx = o.dx * res, dy = o.dy * res;
    const double plane = z + gx * dx + gy * dy;
    for (uint32_t j = surface.column_begin[col]; j < surface.column_begin[col + 1]; ++j) {
      const double zj = surface.points[j].z();
      if (std::abs(zj - plane) <= band) f(dx, dy, zj - z);
    }
  };
  PlaneFit fit;
  for (const auto& o : plane_offsets)
    levelPoints(o, [&](double dx, double dy, double h) { fit.add(dx, dy, h); });
  const std::optional<Eigen::Vector3d> plane = fit.solve();
  if (!plane) return false;
  const Eigen::Vector3d& p = *plane;
  heights->assign(chassis_offsets.size(), -std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < chassis_offsets.size(); ++k) {
    double& top = (*heights)[k];
    levelPoints(chassis_offsets[k], [&](double dx, double dy, double h) {
      top = std::max(top, h - (p.x() + p.y() * dx + p.z() * dy));
    });
  }
  return true;
}

// Members (indices into `offsets`) of the length x width rectangle centred on the point in each
// of the heading bins.
std::vector<std::vector<int>> rectangleMembers(const std::vector<ColumnOffset>& offsets, double res,
                                               double length, double width) {
  std::vector<std::vector<int>> members(kHeadingBins);
  for (int k = 0; k < kHeadingBins; ++k) {
    const double c = std::cos(k * M_PI / kHeadingBins), s = std::sin(k * M_PI / kHeadingBins);
    for (size_t j = 0; j < offsets.size(); ++j) {
      const double ex = offsets[j].dx * res, ey = offsets[j].dy * res;
      if (std::abs(c * ex + s * ey) <= 0.5 * length + 1e-9 &&
          std::abs(-s * ex + c * ey) <= 0.5 * width + 1e-9) {
        members[static_cast<size_t>(k)].push_back(static_cast<int>(j));
      }
    }
  }
  return members;
}

// Sliding-window maximum over one line of `n` values with stride `step` (monotonic deque).
void maxFilterLine(const float* in, float* out, int n, size_t step, int half) {
  std::vector<int> dq(static_cast<size_t>(n));
  int head = 0, tail = 0;
  for (int i = 0, next = 0; i < n; ++i) {
    for (; next < n && next <= i + half; ++next) {
      while (tail > head && in[dq[tail - 1] * step] <= in[next * step])
        --tail;
      dq[tail++] = next;
    }
    while (dq[head] < i - half)
      ++head;
    out[i * step] = in[dq[head] * step];
  }
}

// Highest occupied voxel top within +-half columns (a square), per column: if even that is
// below the body band, the body check of a point can be skipped.
std::vector<float> maxTopsAround(const OccupancyColumns& columns, int half) {
  const int nx = columns.sizeX(), ny = columns.sizeY();
  std::vector<float> top(columns.numColumns(), -std::numeric_limits<float>::infinity());
  for (size_t c = 0; c < top.size(); ++c) {
    if (columns.runsBegin(c) != columns.runsEnd(c)) {
      top[c] = static_cast<float>(columns.zTop((columns.runsEnd(c) - 1)->hi));
    }
  }
  std::vector<float> tmp(top.size());
  for (int x = 0; x < nx; ++x) {
    maxFilterLine(&top[columns.index(x, 0)], &tmp[columns.index(x, 0)], ny, 1, half);
  }
  for (int y = 0; y < ny; ++y) {
    maxFilterLine(&tmp[columns.index(0, y)], &top[columns.index(0, y)], nx, static_cast<size_t>(ny),
                  half);
  }
  return top;
}

// Stepped terrain steeper than max_stairs_slope_deg blocks: a point tilted past it with a step
// edge (on its level) within half the footprint width lies on a flight the robot cannot climb,
// though a smooth ramp of that tilt would be drivable. A no-op when the two limits agree.
void blockSteepStairs(const Surface& surface, const OccupancyColumns& columns,
                      const TraversabilitySettings& settings, double step_edge,
                      TerrainAttributes* a) {
  if (settings.max_stairs_slope_deg >= settings.max_slope_deg) return;
  const double res = columns.resolution();
  const int ny = columns.sizeY();
  const auto offsets = columnOffsetsWithin(0.5 * settings.footprint_width, res);
  std::vector<size_t> blocked;
  for (size_t i = 0; i < surface.size(); ++i) {
    if (!a->traversable(i) || a->slope_deg[i] <= settings.max_stairs_slope_deg) continue;
    const int cx = static_cast<int>(surface.column[i] / ny);
    const int cy = static_cast<int>(surface.column[i] % ny);
    const double z = surface.points[i].z();
    bool stepped = false;
    for (size_t k = 0; k < offsets.size() && !stepped; ++k) {
      if (!columns.contains(cx + offsets[k].dx, cy + offsets[k].dy)) continue;
      const size_t col = columns.index(cx + offsets[k].dx, cy + offsets[k].dy);
      for (uint32_t j = surface.column_begin[col]; j < surface.column_begin[col + 1]; ++j) {
        if (std::abs(surface.points[j].z() - z) <= settings.max_step + res &&
            a->step_height[j] > step_edge) {
          stepped = true;
          break;
        }
      }
    }
    if (stepped) blocked.push_back(i);
  }
  for (size_t i : blocked) {  // after the scan: blocking must not hide other points' edges
    a->classes[i] = TerrainClass::kObstacle;
    a->cost[i] = std::numeric_limits<float>::infinity();
  }
}

}  // namespace

int headingBin(double yaw) {
  const double half_turn = std::fmod(std::fmod(yaw, M_PI) + M_PI, M_PI);
  return static_cast<int>(std::lround(half_turn / (M_PI / kHeadingBins))) % kHeadingBins;
}

const char* toString(TerrainClass c) {
  switch (c) {
    case TerrainClass::kFlat:
      return "flat";
    case TerrainClass::kSlope:
      return "slope";
    case TerrainClass::kStepEdge:
      return "step_edge";
    case TerrainClass::kObstacle:
      return "obstacle";
  }
  return "obstacle";
}

TerrainAttributes classifyTerrain(const Surface& surface, const SurfaceNormals& normals,
                                  const OccupancyColumns& columns,
                                  const TraversabilitySettings& settings) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  constexpr double kRadToDeg = 180.0 / M_PI;
  constexpr double kEps = 1e-4;
  const size_t n = surface.size();
  const double res = columns.resolution();
  const int ny = columns.sizeY();

  const double r_hard = 0.5 * settings.footprint_width;
  const double r_soft = 0.5 * std::hypot(settings.footprint_length, settings.footprint_width);
  auto body_offsets = columnOffsetsWithin(r_soft, res);
  // Nearest first: the first collision found is the obstacle distance.
  std::stable_sort(
      body_offsets.begin(), body_offsets.end(),
      [](const ColumnOffset& a, const ColumnOffset& b) { return a.distance < b.distance; });
  // Support is sampled on a lattice of about 0.1 m: plenty for a fraction, 4x cheaper at 5 cm.
  const int stride = std::max(1, static_cast<int>(std::floor(0.1 / res + 1e-9)));
  std::vector<ColumnOffset> support_offsets;
  for (const auto& o : columnOffsetsWithin(r_hard, res)) {
    if (o.dx % stride == 0 && o.dy % stride == 0) support_offsets.push_back(o);
  }
  const int reach = static_cast<int>(std::floor(r_soft / res + 1e-9));
  const std::vector<float> max_top = maxTopsAround(columns, reach);
  const std::vector<ColumnOffset> no_offsets;
  const auto adjacent = columnOffsetsWithin(res * std::sqrt(2.0), res);
  const double step_edge = std::max(settings.step_edge_height, 1.5 * res);
  const double quantisation = res / std::sqrt(12.0);
  const double clearance_span = settings.preferred_clearance - settings.min_clearance;
  // Underbody: the robot-size plane over half the footprint length, sampled like the support;
  // a straddled climbable step stands half its height above that plane, hence max_step / 2.
  const bool underbody = settings.underbody_clearance > 0.0 && settings.underbody_radius > 0.0;
  const double underbody_limit = std::max(settings.underbody_clearance, 0.5 * settings.max_step);
  const auto chassis_offsets =
      underbody ? columnOffsetsWithin(settings.underbody_radius, res) : no_offsets;
  std::vector<ColumnOffset> body_plane_offsets;
  for (const auto& o :
       underbody ? columnOffsetsWithin(0.5 * settings.footprint_length, res) : no_offsets) {
    if (o.dx % stride == 0 && o.dy % stride == 0) body_plane_offsets.push_back(o);
  }

  // Where under the chassis a bump blocks which headings, as indices into chassis_offsets: the
  // chassis rectangle of each heading bin, or without a rectangle the disc for every heading.
  constexpr std::uint8_t kAllHeadings = (1u << kHeadingBins) - 1;
  std::vector<std::pair<std::uint8_t, std::vector<int>>> chassis_areas;
  if (underbody && settings.underbody_length > 0.0 && settings.underbody_width > 0.0) {
    // The chassis turned anywhere within its bin (+/- half a bin) stays inside this box.
    const double half_bin = 0.5 * M_PI / kHeadingBins;
    const double l = settings.underbody_length, w = settings.underbody_width;
    const auto members =
        rectangleMembers(chassis_offsets, res, l * std::cos(half_bin) + w * std::sin(half_bin),
                         w * std::cos(half_bin) + l * std::sin(half_bin));
    for (int k = 0; k < kHeadingBins; ++k)
      chassis_areas.emplace_back(static_cast<std::uint8_t>(1u << k),
                                 members[static_cast<size_t>(k)]);
  } else {
    std::vector<int> disc(chassis_offsets.size());
    std::iota(disc.begin(), disc.end(), 0);
    chassis_areas.emplace_back(kAllHeadings, std::move(disc));
  }
  std::vector<double> underbody_heights;

  // The footprint rectangle per heading bin, as indices into body_offsets.
  const bool heading_footprint = settings.heading_footprint;
  const auto rect_members =
      heading_footprint
          ? rectangleMembers(body_offsets, res, settings.footprint_length, settings.footprint_width)
          : std::vector<std::vector<int>>(kHeadingBins);

  const TrackStrips tracks(settings.footprint_length, settings.footprint_width, res, kHeadingBins,
                           body_offsets);
  // Per point and body offset, asked at most once: -1 not yet asked.
  std::vector<std::int8_t> ground_at(body_offsets.size());
  std::vector<int> band_voxels_at(body_offsets.size());

  TerrainAttributes a;
  a.blocked_headings.assign(n, 0);
  a.classes.assign(n, TerrainClass::kObstacle);
  a.cost.assign(n, kInf);
  a.slope_deg.assign(n, 90.0F);
  a.step_height.assign(n, 0.0F);
  a.obstacle_distance.assign(n, kInf);
  a.support.assign(n, 0.0F);

  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& nrm = normals.normals[i];
    if (nrm.z() <= 0.0F) continue;  // no plane: cannot stand here
    const double slope = std::acos(std::min(1.0F, nrm.z())) * kRadToDeg;
    a.slope_deg[i] = static_cast<float>(slope);
    const double nz = std::max(static_cast<double>(nrm.z()), 0.05);
    const double gx = -nrm.x() / nz;  // plane height gradient
    const double gy = -nrm.y() / nz;
    const int cx = static_cast<int>(surface.column[i] / ny);
    const int cy = static_cast<int>(surface.column[i] % ny);
    const double z = surface.points[i].z();

    // Voxels (up to `cap`) of the body band over the plane at offset o. With `level_floor` the
    // band never starts below the point's own height: the rectangles reach twice the disc's
    // radius, where a plane tilted by a step's edge passes far under the floor behind and
    // would count the floor itself.
    const auto bandVoxels = [&](const ColumnOffset& o, bool level_floor, int cap) {
      if (!columns.contains(cx + o.dx, cy + o.dy)) return 0;
      const double tilted = z + (gx * o.dx + gy * o.dy) * res;
      const double plane = level_floor ? std::max(tilted, z) : tilted;
      return columns.countInBand(columns.index(cx + o.dx, cy + o.dy),
                                 plane + settings.max_step + kEps,
                                 plane + settings.min_clearance - kEps, cap);
    };
    // The nearest body offset by which the band holds min_obstacle_voxels voxels, or null:
    // isolated returns (vegetation, noise) below that count do not block.
    const auto nearestObstacle = [&]() -> const ColumnOffset* {
      int found = 0;
      for (const auto& o : body_offsets) {
        found += bandVoxels(o, false, settings.min_obstacle_voxels - found);
        if (found >= settings.min_obstacle_voxels) return &o;
      }
      return nullptr;
    };
    // The plane is at least z - |g| r_soft over the disc: nothing above that plus max_step?
    const double top_around = max_top[surface.column[i]];
    const bool clear = top_around <= z - std::hypot(gx, gy) * r_soft + settings.max_step + kEps;
    const ColumnOffset* nearest = clear ? nullptr : nearestObstacle();
    const double obstacle = nearest ? nearest->distance : kInf;
    a.obstacle_distance[i] = static_cast<float>(obstacle);

    // Ground at an offset: surface on (about) the local plane.
    const auto groundAt = [&](const ColumnOffset& o) {
      if (!columns.contains(cx + o.dx, cy + o.dy)) return false;
      const size_t col = columns.index(cx + o.dx, cy + o.dy);
      const double plane = z + (gx * o.dx + gy * o.dy) * res;
      for (uint32_t j = surface.column_begin[col]; j < surface.column_begin[col + 1]; ++j) {
        if (std::abs(surface.points[j].z() - plane) <= settings.max_step) return true;
      }
      return false;
    };
    // Support: the columns under the inscribed footprint with ground.
    int supported = 0, total = 0;
    for (const auto& o : support_offsets) {
      ++total;
      supported += groundAt(o) ? 1 : 0;
    }
    a.support[i] = static_cast<float>(supported) / static_cast<float>(total);
    const bool supported_enough = supported >= settings.min_support * total - 1e-9;

    double step = 0.0;
    for (const auto& o : adjacent) {
      if ((o.dx == 0 && o.dy == 0) || !columns.contains(cx + o.dx, cy + o.dy)) continue;
      const size_t col = columns.index(cx + o.dx, cy + o.dy);
      const double plane = z + (gx * o.dx + gy * o.dy) * res;
      for (uint32_t j = surface.column_begin[col]; j < surface.column_begin[col + 1]; ++j) {
        const double zj = surface.points[j].z();
        if (std::abs(zj - z) > settings.max_step + res) continue;  // another level or a cliff
        step = std::max(step, std::abs(zj - plane));
      }
    }
    a.step_height[i] = static_cast<float>(step);

    if (slope > settings.max_slope_deg || obstacle <= r_hard + 1e-9 || !supported_enough) {
      continue;  // obstacle
    }
    if (underbody && underbodyHeights(surface, columns, cx, cy, z, gx, gy, settings.min_clearance,
                                      body_plane_offsets, chassis_offsets, &underbody_heights)) {
      // The chassis would rest on a bump between the tracks at the headings of an area
      // holding one.
      std::uint8_t bumped = 0;
      for (const auto& [headings, members] : chassis_areas) {
        if (std::any_of(members.begin(), members.end(), [&](int j) {
              return underbody_heights[static_cast<size_t>(j)] > underbody_limit + kEps;
            })) {
          bumped |= headings;
        }
      }
      if (bumped == kAllHeadings) continue;  // obstacle at every heading
      a.blocked_headings[i] |= bumped;
    }
    // The rectangles' level band starts at z + max_step at the lowest: nothing reaches it?
    if (heading_footprint && top_around > z + settings.max_step + kEps) {
      const int needed = settings.heading_obstacle_voxels;
      std::fill(band_voxels_at.begin(), band_voxels_at.end(), -1);
      for (int k = 0; k < kHeadingBins; ++k) {
        int found = 0;
        for (int j : rect_members[k]) {
          if (band_voxels_at[j] < 0) {
            band_voxels_at[j] = bandVoxels(body_offsets[j], true, needed);
          }
          found += band_voxels_at[j];
          if (found >= needed) {
            a.blocked_headings[i] |= static_cast<std::uint8_t>(1u << k);
            break;
          }
        }
      }
    }
    if (settings.track_support) {
      std::fill(ground_at.begin(), ground_at.end(), -1);
      a.blocked_headings[i] |= tracks.unsupportedHeadings(settings.max_gap, [&](int k) {
        if (ground_at[k] < 0) ground_at[k] = groundAt(body_offsets[k]) ? 1 : 0;
        return ground_at[k] == 1;
      });
    }
    if (step > step_edge) {
      a.classes[i] = TerrainClass::kStepEdge;
    } else if (slope > settings.flat_slope_deg) {
      a.classes[i] = TerrainClass::kSlope;
    } else {
      a.classes[i] = TerrainClass::kFlat;
    }

    const double slope_term = slope / settings.max_slope_deg;
    // Voxel quantisation of a smooth tilted plane alone leaves a residual of about res/sqrt(12).
    const double roughness = std::max(0.0, normals.roughness[i] - quantisation);
    const double rough_term = std::min(roughness / settings.max_roughness, 1.0);
    const double step_term = std::min(step / std::max(settings.max_step, 1e-3), 1.0);
    const double clearance_term =
        clearance_span > 0.0
            ? std::clamp((settings.preferred_clearance - surface.clearance[i]) / clearance_span,
                         0.0, 1.0)
            : 0.0;
    const double proximity_term =
        obstacle < r_soft + 1e-9 ? std::clamp((r_soft - obstacle) / (r_soft - r_hard), 0.0, 1.0)
                                 : 0.0;
    a.cost[i] = static_cast<float>(
        1.0 + settings.slope_weight * slope_term * slope_term +
        settings.roughness_weight * rough_term + settings.step_weight * step_term +
        settings.clearance_weight * clearance_term + settings.proximity_weight * proximity_term);
  }
  blockSteepStairs(surface, columns, settings, step_edge, &a);
  return a;
}

}  // namespace tracked_planner::traversability
