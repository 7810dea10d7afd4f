#include "tracked_planner/planning/graph_agreement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <utility>

#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/simulation.h"

namespace tracked_planner::planning {
namespace {

constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(Status::kInvalidInput, "agreement settings: " + what);
}

// The next vertex on the shortest path to the goal: the neighbour that attains v's label.
std::uint32_t successor(const traversability::Heuristic& heuristic, std::uint32_t v) {
  const std::vector<double>& labels = heuristic.labels();
  std::uint32_t best = kNoVertex;
  double best_cost = std::numeric_limits<double>::infinity();
  heuristic.graph().graph().forEachNeighbour(v, [&](std::uint32_t u, double w) {
    // Strictly downhill only, so the walk cannot cycle.
    if (!(labels[u] < labels[v])) return;
    const double c = labels[u] + w;
    if (c < best_cost) {
      best_cost = c;
      best = u;
    }
  });
  return best;
}

// The heading along the descent path from v (towards the point `lookahead` away
// horizontally), if the path runs at least `length` horizontally before it reaches the goal.
std::optional<double> descentHeading(const traversability::Heuristic& heuristic, std::uint32_t v,
                                     double lookahead, double length) {
  const auto& positions = heuristic.graph().positions();
  const Eigen::Vector2f origin = positions[v].head<2>();
  std::optional<double> heading;
  std::uint32_t at = v;
  const std::size_t max_steps = positions.size();
  for (std::size_t i = 0; i < max_steps; ++i) {
    const Eigen::Vector2f d = positions[at].head<2>() - origin;
    const double dist = d.norm();
    if (!heading && dist >= lookahead) heading = std::atan2(d.y(), d.x());
    if (dist >= length) return heading;
    at = successor(heuristic, at);
    if (at == kNoVertex) return std::nullopt;
  }
  return std::nullopt;
}

struct Sample {
  std::uint32_t vertex = 0;
  double yaw = 0.0;
};

// Seeded partial Fisher-Yates over the vertex ids, keeping eligible vertices until `count`.
std::vector<Sample> drawSamples(const traversability::Heuristic& heuristic,
                                const AgreementSettings& s, std::size_t* eligible) {
  const auto& costs = heuristic.graph().costs();
  const auto& labels = heuristic.labels();
  std::vector<std::uint32_t> ids(costs.size());
  std::iota(ids.begin(), ids.end(), 0u);
  std::mt19937_64 rng(s.seed);
  std::vector<Sample> samples;
  *eligible = 0;
  for (std::size_t i = 0; i < ids.size() && samples.size() < s.samples; ++i) {
    // Raw output modulo the remaining count: the same sample on every standard library.
    const std::size_t j = i + static_cast<std::size_t>(rng() % (ids.size() - i));
    std::swap(ids[i], ids[j]);
    const std::uint32_t v = ids[i];
    if (!std::isfinite(costs[v]) || !std::isfinite(labels[v])) continue;
    const auto yaw = descentHeading(heuristic, v, s.heading_lookahead, s.drive_distance);
    if (!yaw) continue;
    samples.push_back({v, *yaw});
  }
  // The eligible count over the whole graph, for the report (cheap next to the physics).
  for (std::uint32_t v = 0; v < costs.size(); ++v) {
    if (std::isfinite(costs[v]) && std::isfinite(labels[v]) &&
        descentHeading(heuristic, v, s.heading_lookahead, s.drive_distance)) {
      ++*eligible;
    }
  }
  return samples;
}

std::string describe(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

}  // namespace

void validate(const AgreementSettings& s) {
  require(std::isfinite(s.drive_distance) && s.drive_distance > 0.0,
          "drive_distance must be > 0, got " + describe(s.drive_distance));
  require(std::isfinite(s.speed) && s.speed > 0.0, "speed must be > 0, got " + describe(s.speed));
  require(std::isfinite(s.min_progress_fraction) && s.min_progress_fraction >= 0.0 &&
              s.min_progress_fraction <= 1.0,
          "min_progress_fraction must be in [0, 1], got " + describe(s.min_progress_fraction));
  require(std::isfinite(s.heading_lookahead) && s.heading_lookahead > 0.0 &&
              s.heading_lookahead <= s.drive_distance,
          "heading_lookahead must be in (0, drive_distance], got " + describe(s.heading_lookahead));
  require(std::isfinite(s.sample_period) && s.sample_period > 0.0,
          "sample_period must be > 0, got " + describe(s.sample_period));
}

double AgreementReport::placedFraction() const {
  return samples == 0 ? 1.0 : static_cast<double>(placed) / static_cast<double>(samples);
}

double AgreementReport::progressedFraction() const {
  return samples == 0 ? 1.0 : static_cast<double>(progressed) / static_cast<double>(samples);
}

terrain::PlacementOptions plannerPlacement(const traversability::TraversabilitySettings& settings) {
  terrain::PlacementOptions options;
  options.tolerance = settings.start_snap_tolerance;
  options.max_step = settings.max_step;
  options.clearance = settings.min_clearance;
  return options;
}

AgreementReport checkGraphAgreement(std::shared_ptr<const octomap::OcTree> map,
                                    const physics::RobotConfig& robot,
                                    const traversability::Heuristic& heuristic,
                                    const terrain::PlacementOptions& placement,
                                    const AgreementSettings& s) {
  validate(s);
  if (!map) throw Error(Status::kInvalidInput, "agreement check: no map");
  AgreementReport report;
  const std::vector<Sample> samples = drawSamples(heuristic, s, &report.eligible);
  const Eigen::AlignedBox3d bounds = chassisBounds(*map, s.checks.map_margin);
  const double ground_offset = robot.vehicle.groundOffset();
  double progress_sum = 0.0;
  for (const Sample& sample : samples) {
    ++report.samples;
    AgreementFailure failure;
    failure.vertex = sample.vertex;
    failure.position = heuristic.graph().positions()[sample.vertex].cast<double>();
    failure.yaw = sample.yaw;
    // A fresh world per sample, as the planner builds one per plan.
    physics::Simulation sim(map, robot.vehicle, s.model, robot.world);
    try {
      const Eigen::Vector3d placed =
          terrain::placeOnSurface(*map, failure.position, placement).position;
      sim.placeRobot(placed.x(), placed.y(), placed.z(), sample.yaw);
    } catch (const Error& e) {
      failure.reason = std::string("placement: ") + e.what();
      report.failures.push_back(std::move(failure));
      continue;
    }
    if (std::string why = unhealthyReason(sim, s.checks, bounds); !why.empty()) {
      failure.reason = "start state is invalid: " + why;
      report.failures.push_back(std::move(failure));
      continue;
    }
    ++report.placed;
    failure.placed = true;
    const Eigen::Vector3d start = contactPointOf(sim.chassisPose(), ground_offset);
    const Eigen::Vector2d heading(std::cos(sample.yaw), std::sin(sample.yaw));
    const auto progress = [&] {
      const Eigen::Vector3d at = contactPointOf(sim.chassisPose(), ground_offset);
      const double p = (at - start).head<2>().dot(heading);
      return std::isfinite(p) ? p : 0.0;
    };
    const double t0 = sim.time();
    sim.setTrackSpeeds(s.speed, s.speed);
    const long steps = std::lround(s.drive_distance / s.speed / sim.stepTime());
    const long per_sample = std::max(1L, std::lround(s.sample_period / sim.stepTime()));
    std::string why;
    for (long i = 1; i <= steps && why.empty(); ++i) {
      sim.step();
      why = unhealthyReason(sim, s.checks, bounds, i % per_sample == 0 || i == steps);
    }
    failure.progress_m = progress();
    progress_sum += failure.progress_m;
    const double required = s.min_progress_fraction * s.drive_distance;
    if (!why.empty()) {
      failure.reason = "drive: " + why + " after " + describe(sim.time() - t0) + " s";
    } else if (!(failure.progress_m >= required)) {
      failure.reason =
          "drive: progress " + describe(failure.progress_m) + " m < " + describe(required) + " m";
    } else {
      ++report.progressed;
      continue;
    }
    report.failures.push_back(std::move(failure));
  }
  if (report.placed > 0) report.mean_progress_m = progress_sum / static_cast<double>(report.placed);
  return report;
}

}  // namespace tracked_planner::planning
