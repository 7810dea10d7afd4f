#include <gtest/gtest.h>

#include <cstring>

#include "physics_test_utils.h"

namespace tracked_planner::physics {
namespace {

std::vector<double> runFrom(Simulation& sim, const std::vector<double>& start, int steps) {
  sim.restore(start.data());
  sim.setTrackSpeeds(0.45, 0.25);
  for (int i = 0; i < steps; ++i)
    sim.step();
  return sim.snapshot();
}

void expectBitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

class Determinism : public ::testing::TestWithParam<ModelType> {};

TEST_P(Determinism, SameSnapshotAndControlGiveIdenticalResults) {
  auto map = test::world("rubble:seed=3");
  Simulation a(map, VehicleParams(), GetParam());
  a.placeRobot(1.5, 0.0, 0.0, 0.2);
  a.setTrackSpeeds(0.5, 0.5);
  a.run(1.0);
  const std::vector<double> start = a.snapshot();
  EXPECT_EQ(start.size(), a.snapshotSize());
  const std::vector<double> first = runFrom(a, start, 150);
  const std::vector<double> second = runFrom(a, start, 150);
  expectBitwiseEqual(first, second);
  // A fresh world, built and placed elsewhere, restored to the same snapshot.
  Simulation b(map, VehicleParams(), GetParam());
  b.placeRobot(0.0, 0.5, 0.0, 1.0);
  expectBitwiseEqual(first, runFrom(b, start, 150));
  EXPECT_NE(0, std::memcmp(start.data(), first.data(), start.size() * sizeof(double)));
}

INSTANTIATE_TEST_SUITE_P(Models, Determinism,
                         ::testing::Values(ModelType::kChain, ModelType::kSurface),
                         [](const auto& info) { return toString(info.param); });

}  // namespace
}  // namespace tracked_planner::physics
