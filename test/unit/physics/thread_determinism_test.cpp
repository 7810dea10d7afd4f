#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "physics_test_utils.h"
#include "tracked_planner/physics/ode_random.h"

namespace tracked_planner::physics {
namespace {

// One Simulation per thread, each stepping its own copy of the same start and control.
std::vector<double> drive(const std::shared_ptr<const octomap::OcTree>& map, ModelType model,
                          const std::vector<double>& start, int steps) {
  Simulation sim(map, VehicleParams(), model);
  sim.restore(start.data());
  sim.setTrackSpeeds(0.5, -0.3);
  for (int i = 0; i < steps; ++i)
    sim.step();
  return sim.snapshot();
}

TEST(OdeRandom, ProjectGeneratorInterposesOdes) {
  // Without it, concurrent worlds would serialise on the fallback lock.
  EXPECT_TRUE(odeRandomIsThreadLocal());
}

class ThreadDeterminism : public ::testing::TestWithParam<ModelType> {};

TEST_P(ThreadDeterminism, ConcurrentWorldsMatchASerialRunBitwise) {
  auto map = test::world("rubble:seed=5");
  Simulation setup(map, VehicleParams(), GetParam());
  setup.placeRobot(1.5, 0.0, 0.0, 0.2);
  setup.run(0.5);
  const std::vector<double> start = setup.snapshot();
  const int steps = 200;
  const std::vector<double> serial = drive(map, GetParam(), start, steps);

  // Row shuffling draws from the generator every step, so interleaved threads sharing one seed
  // would diverge from the serial result; and worlds sharing ODE's default threading
  // implementation crash when they step at the same time. More threads than cores keep the
  // steps overlapping.
  constexpr int kThreads = 4;
  std::vector<double> results[kThreads];
  std::thread workers[kThreads];
  for (int t = 0; t < kThreads; ++t)
    workers[t] = std::thread([&, t] { results[t] = drive(map, GetParam(), start, steps); });
  for (auto& w : workers)
    w.join();
  for (const auto& r : results) {
    ASSERT_EQ(serial.size(), r.size());
    EXPECT_EQ(0, std::memcmp(serial.data(), r.data(), r.size() * sizeof(double)));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ThreadDeterminism,
                         ::testing::Values(ModelType::kChain, ModelType::kSurface),
                         [](const auto& info) { return toString(info.param); });

}  // namespace
}  // namespace tracked_planner::physics
