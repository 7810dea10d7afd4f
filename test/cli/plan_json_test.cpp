// result.json's writer on hand-built plans: the flipper keys appear exactly when the path has
// flipper data, front/rear are the pairs' targets, flipper_targets only under independent control.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/plan_json.h"

namespace tracked_planner::cli {
namespace {

planning::PathPoint point(double t, double x, double duration, std::vector<double> targets,
                          std::vector<double> measured) {
  planning::PathPoint p;
  p.t = t;
  p.pose.translation() = Eigen::Vector3d(x, 0.1, 0.2);
  p.left = 0.4;
  p.right = 0.3;
  p.duration = duration;
  p.flipper_targets = std::move(targets);
  p.flippers = std::move(measured);
  return p;
}

planning::PlanResult pairedPlan() {
  planning::PlanResult r;
  r.status = Status::kExactSolution;
  r.path = {point(0.0, 0.0, 1.5, {0.6, 0.6, 0.3, 0.3}, {0.6, 0.6, 0.3, 0.3}),
            point(1.5, 0.5, 2.0, {-0.2, -0.2, 0.9, 0.9}, {0.1, 0.11, 0.7, 0.69}),
            point(3.5, 1.2, 0.0, {-0.2, -0.2, 0.9, 0.9}, {-0.19, -0.2, 0.9, 0.9})};
  return r;
}

TEST(PlanJson, PairedFlippersGiveFrontRearAndMeasuredAngles) {
  const auto j = toJson(pairedPlan());
  ASSERT_EQ(j["path"].size(), 3U);
  const auto& second = j["path"][1];
  EXPECT_DOUBLE_EQ(second["front"].get<double>(), -0.2);
  EXPECT_DOUBLE_EQ(second["rear"].get<double>(), 0.9);
  EXPECT_EQ(second["flippers"], nlohmann::json({0.1, 0.11, 0.7, 0.69}));
  EXPECT_FALSE(second.contains("flipper_targets"));
  // The last state repeats the held targets and has no control.
  EXPECT_DOUBLE_EQ(j["path"][2]["front"].get<double>(), -0.2);
  EXPECT_DOUBLE_EQ(j["path"][2]["duration"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(second["left"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(second["x"].get<double>(), 0.5);
}

TEST(PlanJson, IndependentFlippersAddTargetsOnEveryEntry) {
  auto r = pairedPlan();
  r.path[1].flipper_targets = {0.2, -0.4, 0.9, 0.5};
  EXPECT_TRUE(independentFlippers(r.path));
  const auto j = toJson(r);
  for (const auto& e : j["path"]) {
    ASSERT_TRUE(e.contains("flipper_targets")) << e.dump();
    EXPECT_EQ(e["flipper_targets"].size(), 4U);
  }
  EXPECT_EQ(j["path"][1]["flipper_targets"], nlohmann::json({0.2, -0.4, 0.9, 0.5}));
  EXPECT_NEAR(j["path"][1]["front"].get<double>(), -0.1, 1e-12);
  EXPECT_NEAR(j["path"][1]["rear"].get<double>(), 0.7, 1e-12);
  EXPECT_EQ(j["path"][0]["flipper_targets"], nlohmann::json({0.6, 0.6, 0.3, 0.3}));
}

TEST(PlanJson, FlipperlessRobotHasNoFlipperKeys) {
  auto r = pairedPlan();
  for (auto& p : r.path) {
    p.flipper_targets.clear();
    p.flippers.clear();
  }
  EXPECT_FALSE(independentFlippers(r.path));
  for (const auto& e : toJson(r)["path"]) {
    EXPECT_FALSE(e.contains("front"));
    EXPECT_FALSE(e.contains("rear"));
    EXPECT_FALSE(e.contains("flippers"));
    EXPECT_FALSE(e.contains("flipper_targets"));
    EXPECT_TRUE(e.contains("left"));
  }
}

TEST(PlanJson, PlotDataCarriesStatesAndPitch) {
  auto r = pairedPlan();
  Eigen::Isometry3d nose_up = Eigen::Isometry3d::Identity();
  nose_up.linear() = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  r.trajectory = {Eigen::Isometry3d::Identity(), nose_up};
  const auto d = plotData(r);
  EXPECT_EQ(d["states"], toJson(r)["path"]);
  ASSERT_EQ(d["trajectory_pitch"].size(), 2U);
  EXPECT_DOUBLE_EQ(d["trajectory_pitch"][0].get<double>(), 0.0);
  // A rotation of -0.3 rad about y lifts the forward axis (ROS pitch is nose-down positive).
  EXPECT_NEAR(d["trajectory_pitch"][1].get<double>(), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(d["trajectory_dt"].get<double>(), r.settings.propagation_step);
}

}  // namespace
}  // namespace tracked_planner::cli
