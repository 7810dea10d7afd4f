// scripts/plot_plan.py on result.json files written by the JSON writer, with and without the
// flipper keys (older files and the flipper-less robot have none).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "cli/plan_json.h"

namespace tracked_planner::cli {
namespace {

planning::PlanResult plan(bool flippers) {
  planning::PlanResult r;
  r.status = Status::kExactSolution;
  for (int i = 0; i < 4; ++i) {
    planning::PathPoint p;
    p.t = 1.5 * i;
    p.pose.translation() = Eigen::Vector3d(0.5 * i, 0.0, 0.12 + 0.05 * i);
    p.duration = i < 3 ? 1.5 : 0.0;
    if (flippers) {
      p.flipper_targets = {0.6 - 0.2 * i, 0.6 - 0.2 * i, 0.3, 0.3};
      p.flippers = {0.6 - 0.15 * i, 0.6 - 0.15 * i, 0.3, 0.3};
    }
    r.path.push_back(p);
  }
  return r;
}

long fileSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in ? static_cast<long>(in.tellg()) : -1;
}

TEST(PlotPlan, DrawsResultFilesWithAndWithoutFlipperKeys) {
  for (bool flippers : {true, false}) {
    const std::string base = "/tmp/tp_plot_plan_test_" + std::to_string(flippers);
    std::ofstream(base + ".json") << toJson(plan(flippers)).dump();
    std::remove((base + ".png").c_str());
    const std::string cmd =
        "/usr/bin/python3 scripts/plot_plan.py --result " + base + ".json --out " + base + ".png";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_GT(fileSize(base + ".png"), 10000) << cmd;
    std::remove((base + ".json").c_str());
    std::remove((base + ".png").c_str());
  }
}

}  // namespace
}  // namespace tracked_planner::cli
