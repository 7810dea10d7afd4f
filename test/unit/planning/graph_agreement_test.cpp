// Graph/physics agreement (issue 15): traversable vertices of the terrain graph are places the
// simulated default robot can be put on and drive 1 m from, down the cost-to-go.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "planning_test_utils.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/planning/graph_agreement.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::planning {
namespace {

const std::string kRealScan = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";

struct World {
  std::string name;
  std::shared_ptr<const octomap::OcTree> map;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
};

World scenarioWorld(const std::string& name) {
  const LoadedScenario sc = loadScenario(name);
  return {name, sc.map, sc.scenario.goal};
}

// A builtin world without a scanned scenario, scanned as the scenarios scan theirs.
World scannedBuiltin(const std::string& spec) {
  terrain::MapLoadOptions options;
  options.resolution = 0.05;
  options.condition = true;
  const Eigen::Vector3d goal = terrain::makeBuiltinWorld(spec, options.resolution).goal;
  return {spec + "-scanned",
          terrain::loadMap("scan:noise=0.01,dropout=0.1,seed=1:builtin:" + spec, options), goal};
}

AgreementReport runAgreement(const World& world, std::size_t samples,
                             AgreementSettings settings = {}) {
  const physics::RobotConfig robot = test::shippedRobot();
  const auto traversability = test::shippedTraversability();
  const traversability::Heuristic h(
      traversability::TraversabilityGraph::build(*world.map, traversability), world.goal, 0.5);
  settings.samples = samples;
  settings.checks = validationChecksFor(test::shippedPlannerSettings());
  const AgreementReport r =
      checkGraphAgreement(world.map, robot, h, plannerPlacement(traversability), settings);
  std::cout << "[ INFO     ] " << world.name << ": " << r.progressed << "/" << r.samples
            << " progressed, " << r.placed << " placed (" << r.eligible
            << " eligible), mean progress " << r.mean_progress_m << " m\n";
  for (const AgreementFailure& f : r.failures) {
    std::cout << "[ INFO     ]   (" << f.position.transpose() << ") yaw " << f.yaw << ": "
              << f.reason << "\n";
  }
  return r;
}

TEST(GraphAgreement, SameSeedSameSampleAndBadSettingsAreTypedErrors) {
  const World flat = scenarioWorld("flat-far");
  AgreementSettings settings;
  settings.min_progress_fraction = 1.0;  // the acceleration ramp leaves every drive short
  const AgreementReport a = runAgreement(flat, 4, settings);
  const AgreementReport b = runAgreement(flat, 4, settings);
  ASSERT_EQ(a.samples, 4u);
  EXPECT_GT(a.eligible, 1000u);
  EXPECT_EQ(a.placed, 4u);
  EXPECT_EQ(a.progressed, 0u);  // the check can fail
  ASSERT_EQ(a.failures.size(), 4u);
  ASSERT_EQ(b.failures.size(), 4u);
  for (std::size_t i = 0; i < a.failures.size(); ++i) {
    EXPECT_EQ(a.failures[i].vertex, b.failures[i].vertex);
    EXPECT_EQ(a.failures[i].progress_m, b.failures[i].progress_m);
    EXPECT_NE(a.failures[i].reason.find("progress"), std::string::npos) << a.failures[i].reason;
    EXPECT_GT(a.failures[i].progress_m, 0.5);
  }
  settings.seed = 2;
  const AgreementReport c = runAgreement(flat, 4, settings);
  ASSERT_EQ(c.failures.size(), 4u);
  EXPECT_NE(c.failures[0].vertex, a.failures[0].vertex);

  for (auto bad : {&AgreementSettings::drive_distance, &AgreementSettings::speed,
                   &AgreementSettings::min_progress_fraction, &AgreementSettings::heading_lookahead,
                   &AgreementSettings::sample_period}) {
    AgreementSettings s;
    s.*bad = -1.0;
    try {
      validate(s);
      ADD_FAILURE() << "a negative value was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput);
    }
  }
}

TEST(GraphAgreement, ScannedWorldsAgreeAtLeast95Percent) {
  for (const World& world :
       {scenarioWorld("flat-far-scanned"), scenarioWorld("step-25cm-scanned"),
        scannedBuiltin("ramp"), scannedBuiltin("rubble"), scenarioWorld("rescue-scanned")}) {
    SCOPED_TRACE(world.name);
    const AgreementReport r = runAgreement(world, 20);
    EXPECT_EQ(r.samples, 20u);
    EXPECT_GE(r.progressedFraction(), 0.95);
  }
}

World realScan() {
  terrain::MapLoadOptions options;
  options.resolution = 0.1;
  options.condition = true;  // as the planner's commands load it
  return {"real scan", terrain::loadMap(kRealScan, options), {10.0, -5.0, -0.3}};
}

// Issue 15's acceptance on the real scan: 771 of these 800 samples (96.4 %; 1 917 of 2 000
// with the next draws), about 70 s; TP_AGREE_N sets the count. 800, because 200 are too few to
// decide by (their standard deviation is 1.5 % at 95 %). The misses are slow drives on rough
// ground and chassis contacts beside the building and on the heap (docs/findings.md).
TEST(GraphAgreement, RealScanAgreesAtLeast95Percent) {
  if (!std::ifstream(kRealScan).good()) GTEST_SKIP() << "real scan not present at " << kRealScan;
  const char* n = std::getenv("TP_AGREE_N");
  const std::size_t samples = n ? std::stoul(n) : 800u;
  const AgreementReport r = runAgreement(realScan(), samples);
  EXPECT_EQ(r.samples, samples);
  EXPECT_GE(r.placedFraction(), 0.95);
  EXPECT_GE(r.progressedFraction(), 0.95);
}

}  // namespace
}  // namespace tracked_planner::planning
