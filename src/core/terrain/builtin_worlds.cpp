#include "tracked_planner/terrain/builtin_worlds.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/height_map_builder.h"
#include "tracked_planner/terrain/voxel_insert.h"
#include "tracked_planner/terrain/world_spec.h"

namespace tracked_planner::terrain {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFeatureX = 2.0;  // every feature begins here (convention)
constexpr double kGoalX = 5.0;
constexpr double kMaxFeatureHeight = 50.0;  // stairs: n <= 50, rise <= 1 m

double deg2rad(double deg) {
  return deg * kPi / 180.0;
}

void requireRange(const WorldSpec& spec, const std::string& key, double value, double lo,
                  double hi) {
  if (value < lo || value > hi) {
    throw Error(Status::kInvalidInput, "builtin world '" + spec.name() + "': " + key + " = " +
                                           std::to_string(value) + " is outside [" +
                                           std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

// Uniform in [lo, hi) from the raw engine output: std distributions differ between standard
// libraries, the engine's sequence does not, so worlds are identical everywhere.
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

// Scatters seeded rotated blocks over a rectangle, on top of whatever is there.
void scatterRubble(HeightMapBuilder& map, std::uint32_t seed, double density, double x0, double x1,
                   double y0, double y1, double base, double max_height) {
  std::mt19937 rng(seed);
  const double mean_area = 0.3 * 0.3;
  const int count = static_cast<int>(std::round(density * (x1 - x0) * (y1 - y0) / mean_area));
  for (int n = 0; n < count; ++n) {
    const double cx = uniform(rng, x0, x1);
    const double cy = uniform(rng, y0, y1);
    const double hx = uniform(rng, 0.08, 0.25);
    const double hy = uniform(rng, 0.08, 0.25);
    const double yaw = uniform(rng, 0.0, kPi);
    const double height = base + uniform(rng, 0.03, max_height);
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    const double reach = std::hypot(hx, hy);  // the rotated block lies within this radius
    map.raise(
        [=](double x, double y) {
          const double dx = x - cx;
          const double dy = y - cy;
          return std::abs(c * dx + s * dy) <= hx && std::abs(-s * dx + c * dy) <= hy;
        },
        [=](double, double) { return height; }, cx - reach, cx + reach, cy - reach, cy + reach);
  }
}

struct Extent {
  double x_min, x_max, y_min, y_max;
};

Extent readExtent(WorldSpec& spec, double default_x_max) {
  Extent e{spec.get("xmin", -3.0), spec.get("xmax", default_x_max), spec.get("ymin", -4.0),
           spec.get("ymax", 4.0)};
  if (!(e.x_min <= -1.0 && e.x_max >= kGoalX + 1.0 && e.y_min <= -2.0 && e.y_max >= 2.0)) {
    throw Error(Status::kInvalidInput, "builtin world '" + spec.name() +
                                           "': extent must contain x in [-1, 6], y in [-2, 2]");
  }
  if (e.x_max - e.x_min > 200.0 || e.y_max - e.y_min > 200.0) {
    throw Error(Status::kInvalidInput,
                "builtin world '" + spec.name() + "': extent is larger than 200 m");
  }
  return e;
}

// The grid must fit the octree's 16-bit keys (a world wider than the addressable cube would
// wrap around), with room for the tallest feature (50 stairs of 1 m), and stay a sane size:
// a fine resolution over the 200 m extent would otherwise allocate gigabytes before failing.
void checkGridSize(const WorldSpec& spec, const Extent& e, double resolution) {
  const double reach = octreeHalfExtent(resolution) - resolution;
  const double farthest = std::max({-e.x_min, e.x_max, -e.y_min, e.y_max, kMaxFeatureHeight});
  if (farthest >= reach) {
    throw Error(Status::kInvalidInput, "builtin world '" + spec.name() + "': resolution " +
                                           std::to_string(resolution) +
                                           " m is too fine for the world's extent (the octree "
                                           "reaches +/-" +
                                           std::to_string(octreeHalfExtent(resolution)) + " m)");
  }
  const double columns =
      std::ceil((e.x_max - e.x_min) / resolution) * std::ceil((e.y_max - e.y_min) / resolution);
  if (columns > kMaxBuiltinColumns) {
    throw Error(Status::kInvalidInput, "builtin world '" + spec.name() + "' needs " +
                                           std::to_string(columns) + " columns at resolution " +
                                           std::to_string(resolution) + " m, more than " +
                                           std::to_string(kMaxBuiltinColumns));
  }
}

using Generator = std::function<void(WorldSpec&, HeightMapBuilder&)>;

const std::map<std::string, Generator>& generators() {
  static const std::map<std::string, Generator> table{
      {"flat", [](WorldSpec&, HeightMapBuilder&) {}},
      {"step",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         const double h = spec.get("h", 0.15);
         requireRange(spec, "h", h, 0.0, 3.0);
         map.raiseBox(kFeatureX, 1e9, -1e9, 1e9, h);
       }},
      {"stairs",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         const double n = spec.get("n", 4);
         const double rise = spec.get("rise", 0.12);
         const double run = spec.get("run", 0.3);
         requireRange(spec, "n", n, 1, 50);
         requireRange(spec, "rise", rise, 0.0, 1.0);
         requireRange(spec, "run", run, 0.05, 3.0);
         for (int k = 0; k < static_cast<int>(n); ++k) {
           map.raiseBox(kFeatureX + k * run, 1e9, -1e9, 1e9, (k + 1) * rise);
         }
       }},
      {"ramp",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         const double angle = deg2rad(spec.get("angle", 20.0));
         const double length = spec.get("length", 2.0);
         requireRange(spec, "angle", angle, 0.0, deg2rad(80.0));
         requireRange(spec, "length", length, 0.1, 50.0);
         const double run = length * std::cos(angle);
         const double top = length * std::sin(angle);
         map.raise([=](double x, double) { return x >= kFeatureX; },
                   [=](double x, double) {
                     return x >= kFeatureX + run ? top : (x - kFeatureX) * std::tan(angle);
                   });
       }},
      {"gap",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         // A trench across the whole world from x = 2 m: w wide, `depth` deep.
         const double w = spec.get("w", 0.3);
         const double depth = spec.get("depth", 1.0);
         requireRange(spec, "w", w, 0.0, 2.5);
         requireRange(spec, "depth", depth, 0.05, 5.0);
         map.lowerBox(kFeatureX, kFeatureX + w, -1e9, 1e9, -depth);
       }},
      {"rubble",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         const double seed = spec.get("seed", 1);
         const double density = spec.get("density", 0.35);
         requireRange(spec, "seed", seed, 0, 4294967295.0);
         requireRange(spec, "density", density, 0.0, 3.0);
         scatterRubble(map, static_cast<std::uint32_t>(seed), density, kFeatureX, 4.5, -2.5, 2.5,
                       0.0, 0.15);
       }},
      {"two_level",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         const double height = spec.get("height", 1.0);
         const double angle = deg2rad(spec.get("angle", 20.0));
         requireRange(spec, "height", height, 0.6, 5.0);
         requireRange(spec, "angle", angle, deg2rad(5.0), deg2rad(60.0));
         const double top_x = kFeatureX + height / std::tan(angle);
         if (top_x > kGoalX - 0.2) {
           throw Error(Status::kInvalidInput,
                       "builtin world 'two_level': the ramp must end before x = 4.8 m");
         }
         // A ramp 4 m wide up to an upper floor 0.2 m thick with open ground beneath it.
         map.raise(
             [=](double x, double y) {
               return x >= kFeatureX && x < top_x + 0.05 && std::abs(y) < 2.0;
             },
             [=](double x, double) { return std::min(height, (x - kFeatureX) * std::tan(angle)); });
         map.addSlab(Eigen::Vector3d(top_x, -1e9, height - 0.2), Eigen::Vector3d(1e9, 1e9, height));
       }},
      {"rescue",
       [](WorldSpec& spec, HeightMapBuilder& map) {
         const double seed = spec.get("seed", 7);
         requireRange(spec, "seed", seed, 0, 4294967295.0);
         // A collapsed slab's 0.25 m edge across the way, a landing, then a flight of three
         // standard stairs (0.17 m rise, 0.28 m run) up to the goal platform (0.76 m), rubble
         // on the platform beyond the goal. The landing (1.4 m) holds the whole robot with its
         // flippers (1.2 m) between the step and the flight.
         const double step = 0.25;
         const double flight_x = 3.4, rise = 0.17, run = 0.28;
         map.raiseBox(kFeatureX, 1e9, -1e9, 1e9, step);
         for (int k = 0; k < 3; ++k)
           map.raiseBox(flight_x + k * run, 1e9, -1e9, 1e9, step + (k + 1) * rise);
         scatterRubble(map, static_cast<std::uint32_t>(seed), 0.3, 6.5, 8.8, -2.5, 2.5,
                       step + 3 * rise, 0.12);
       }},
  };
  return table;
}

}  // namespace

std::vector<std::string> builtinWorldNames() {
  std::vector<std::string> names;
  for (const auto& [name, gen] : generators())
    names.push_back(name);
  return names;
}

BuiltinWorld makeBuiltinWorld(const std::string& text, double resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    throw Error(Status::kInvalidInput,
                "resolution must be finite and positive, got " + std::to_string(resolution));
  }
  WorldSpec spec(text);
  const auto it = generators().find(spec.name());
  if (it == generators().end()) {
    std::string known;
    for (const auto& name : builtinWorldNames())
      known += (known.empty() ? "" : ", ") + name;
    throw Error(Status::kInvalidInput,
                "unknown builtin world '" + spec.name() + "' (known: " + known + ")");
  }
  const Extent e = readExtent(spec, spec.name() == "flat" ? 13.0 : 10.0);
  const double thickness = spec.get("thickness", 0.2);
  requireRange(spec, "thickness", thickness, resolution, 5.0);
  checkGridSize(spec, e, resolution);
  HeightMapBuilder map(resolution, e.x_min, e.x_max, e.y_min, e.y_max, thickness);
  it->second(spec, map);
  spec.rejectUnknown();

  BuiltinWorld world;
  world.tree = map.build();
  world.start = Eigen::Vector4d(0.0, 0.0, map.topAt(0.0, 0.0), 0.0);
  world.goal = Eigen::Vector3d(kGoalX, 0.0, map.topAt(kGoalX, 0.0));
  return world;
}

}  // namespace tracked_planner::terrain
