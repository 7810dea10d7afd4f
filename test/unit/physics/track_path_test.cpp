#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/track_path.h"
#include "tracked_planner/physics/vehicle_params.h"

namespace tracked_planner::physics {
namespace {

// nearest() tests arcs without trigonometry; check it against a dense walk along the loop with
// at() for random points around random wheel layouts (and the default robot's).
void expectNearestMatchesDenseWalk(const TrackPath& path, std::mt19937& rng, int points) {
  const int samples = 20000;
  std::vector<TrackPath::Sample> walk;
  walk.reserve(samples);
  for (int i = 0; i < samples; ++i)
    walk.push_back(path.at(path.length() * i / samples));
  const double spacing = path.length() / samples;
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int k = 0; k < points; ++k) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const TrackPath::Sample s = path.nearest(p);
    double best = 1e9;
    const TrackPath::Sample* closest = nullptr;
    for (const TrackPath::Sample& w : walk) {
      const double d = (w.point - p).norm();
      if (d < best) {
        best = d;
        closest = &w;
      }
    }
    // The nearest point is no farther than the walk's best (up to the walk's spacing), lies
    // on the loop, and has the loop's tangent there.
    const double d = (s.point - p).norm();
    EXPECT_LE(d, best + 1e-9) << p.transpose();
    EXPECT_GE(d, best - spacing) << p.transpose();
    EXPECT_NEAR(s.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.tangent.dot(s.outward), 0.0, 1e-12);
    if (best > 2.0 * spacing && (closest->point - s.point).norm() < 2.0 * spacing) {
      EXPECT_GT(s.tangent.dot(closest->tangent), 0.999) << p.transpose();
    }
  }
}

TEST(TrackPath, NearestMatchesADenseWalkDefaultRobot) {
  const VehicleParams vp;
  std::vector<Eigen::Vector2d> centres;
  for (const WheelParams& w : vp.wheels)
    centres.emplace_back(w.x, w.z);
  std::mt19937 rng(11);
  expectNearestMatchesDenseWalk(TrackPath(centres, vp.pitchRadius()), rng, 300);
}

TEST(TrackPath, NearestMatchesADenseWalkRandomLayouts) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> coord(-0.4, 0.4), radius(0.03, 0.12);
  for (int layout = 0; layout < 20; ++layout) {
    std::vector<Eigen::Vector2d> centres;
    const int n = 2 + layout % 4;
    for (int i = 0; i < n; ++i)
      centres.emplace_back(coord(rng), 0.5 * coord(rng));
    SCOPED_TRACE("layout " + std::to_string(layout));
    expectNearestMatchesDenseWalk(TrackPath(centres, radius(rng)), rng, 50);
  }
}

// A flipper's tapering loop: two wheels of radii R > r at distance D are wrapped by their outer
// common tangents (length sqrt(D^2 - (R - r)^2) each) and arcs of pi + 2b and pi - 2b, where
// sin b = (R - r) / D.
TEST(TrackPath, TaperedLoopHasTheTangentLength) {
  const double big = 0.0965, small = 0.0475, d = 0.29;
  const TrackPath path({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(d, -(big - small))},
                       {big, small});
  const double dist = std::hypot(d, big - small);
  const double b = std::asin((big - small) / dist);
  const double expected = 2.0 * std::sqrt(dist * dist - (big - small) * (big - small)) +
                          big * (M_PI + 2.0 * b) + small * (M_PI - 2.0 * b);
  EXPECT_NEAR(path.length(), expected, 1e-9);
  // The bottom run is level: the tangent touches both wheels at their lowest points.
  const TrackPath::Sample bottom = path.nearest(Eigen::Vector2d(0.5 * d, -1.0));
  EXPECT_NEAR(bottom.tangent.y(), 0.0, 1e-9);
  EXPECT_NEAR(bottom.point.y(), -big, 1e-9);
  std::mt19937 rng(13);
  expectNearestMatchesDenseWalk(path, rng, 200);
  // A wheel inside the other has no outer tangent.
  EXPECT_THROW(TrackPath({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.01, 0.0)}, {0.1, 0.02}),
               Error);
}

TEST(TrackPath, NearestMatchesADenseWalkRandomRadii) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> coord(-0.4, 0.4), radius(0.03, 0.12);
  for (int layout = 0; layout < 20; ++layout) {
    std::vector<Eigen::Vector2d> centres;
    std::vector<double> radii;
    const int n = 2 + layout % 3;
    for (int i = 0; i < n; ++i) {
      centres.emplace_back(coord(rng), 0.5 * coord(rng));
      radii.push_back(radius(rng));
    }
    SCOPED_TRACE("layout " + std::to_string(layout));
    try {
      const TrackPath path(centres, radii);
      expectNearestMatchesDenseWalk(path, rng, 50);
    } catch (const Error&) {
      // Overlapping wheels with no outer tangent: refused, nothing to walk.
    }
  }
}

}  // namespace
}  // namespace tracked_planner::physics
