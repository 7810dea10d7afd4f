#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tracked_planner/traversability/vertex_lookup.h"

namespace tracked_planner::traversability {
namespace {

TEST(VertexLookup, ThresholdSemantics) {
  VertexLookup lookup({{0.0F, 0.0F, 0.0F}, {1.0F, 0.0F, 0.0F}}, {10, 11});
  EXPECT_EQ(lookup.nearest({0.1, 0.0, 0.0}, 0.5), 10u);
  EXPECT_EQ(lookup.nearest({0.9, 0.0, 0.0}, 0.5), 11u);
  // Farther than the threshold from every vertex: none.
  EXPECT_EQ(lookup.nearest({0.5, 2.0, 0.0}, 0.5), VertexLookup::kNone);
  EXPECT_EQ(lookup.nearest({-0.75, 0.0, 0.0}, 0.5), VertexLookup::kNone);
  // Exactly at the threshold counts as near (inclusive).
  EXPECT_EQ(lookup.nearest({0.0, 0.0, 0.5}, 0.5), 10u);
  // Vertical offsets count too (3D distance).
  EXPECT_EQ(lookup.nearest({0.0, 0.0, 0.6}, 0.5), VertexLookup::kNone);
  EXPECT_EQ(lookup.nearest({std::nan(""), 0.0, 0.0}, 0.5), VertexLookup::kNone);
  EXPECT_EQ(lookup.nearest({std::numeric_limits<double>::infinity(), 0.0, 0.0}, 0.5),
            VertexLookup::kNone);
}

TEST(VertexLookup, EmptyIndexFindsNothing) {
  VertexLookup lookup({}, {});
  EXPECT_EQ(lookup.nearest({0.0, 0.0, 0.0}, 100.0), VertexLookup::kNone);
}

TEST(VertexLookup, MatchesBruteForce) {
  const uint32_t seed = 4242;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-5.0F, 5.0F);
  std::vector<Eigen::Vector3f> pts(2000);
  std::vector<uint32_t> ids(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    pts[i] = {u(rng), u(rng), 0.2F * u(rng)};
    ids[i] = static_cast<uint32_t>(i);
  }
  VertexLookup lookup(pts, ids);
  for (int q = 0; q < 500; ++q) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double threshold = 0.3;
    uint32_t best = VertexLookup::kNone;
    double best_d = threshold;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double d = (pts[i].cast<double>() - p).norm();
      if (d <= best_d) best_d = d, best = static_cast<uint32_t>(i);
    }
    const uint32_t got = lookup.nearest(p, threshold);
    if (best == VertexLookup::kNone) {
      EXPECT_EQ(got, VertexLookup::kNone) << "query " << q;
    } else {
      ASSERT_NE(got, VertexLookup::kNone) << "query " << q;
      EXPECT_NEAR((pts[got].cast<double>() - p).norm(), best_d, 1e-5) << "query " << q;
    }
  }
}

}  // namespace
}  // namespace tracked_planner::traversability
