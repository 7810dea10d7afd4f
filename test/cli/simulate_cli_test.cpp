// `tracked_planner_cli simulate` as users run it (contract: DESIGN.md, `simulate --json`).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace tracked_planner::test {
namespace {

TEST(SimulateCli, JsonHasTheContractKeysAndFlipperAngles) {
  // vl,vr,seconds keeps the default posture, vl,vr,front,rear,seconds sets new targets.
  const CliRun run = runCli(
      "simulate --map builtin:flat --model surface --start 0,0,0,0 "
      "--controls \"0.5,0.5,2;0.3,0.3,1.2,-0.2,2\" --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("status"), "ok");
  for (const char* k : {"x", "y", "z", "roll", "pitch", "yaw"})
    EXPECT_TRUE(j.at("final_pose").at(k).is_number()) << k;
  for (const char* k : {"distance_m", "mean_speed_mps", "max_planar_error_m", "sim_time_s",
                        "wall_time_s", "real_time_factor", "max_flipper_error_rad"}) {
    EXPECT_TRUE(j.at(k).is_number()) << k;
  }
  EXPECT_GT(j.at("distance_m").get<double>(), 1.0);
  const auto flippers = j.at("flippers").get<std::vector<double>>();
  ASSERT_EQ(flippers.size(), 4u);  // [fl, fr, rl, rr]
  EXPECT_NEAR(flippers[0], 1.2, 0.035);
  EXPECT_NEAR(flippers[1], 1.2, 0.035);
  EXPECT_NEAR(flippers[2], -0.2, 0.035);
  EXPECT_NEAR(flippers[3], -0.2, 0.035);
  // Counted once the servo had time to get there (0.6 -> 1.2 at 0.8 rad/s plus 0.5 s).
  EXPECT_LT(j.at("max_flipper_error_rad").get<double>(), 0.035);
}

TEST(SimulateCli, FlipperTargetsOutsideTheLimitsOrWithoutFlippersAreRefused) {
  const CliRun far =
      runCli("simulate --map builtin:flat --model surface --controls \"0.5,0.5,3,0,1\" --json");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.err.find("joint limits"), std::string::npos) << far.err;
  const CliRun none = runCli(
      "simulate --map builtin:flat --model surface --robot "
      "config/robot_flipperless.yaml --controls \"0.5,0.5,0,0,1\" --json");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("without flippers"), std::string::npos) << none.err;
  const CliRun four =
      runCli("simulate --map builtin:flat --model surface --controls \"0.5,0.5,0,1\" --json");
  EXPECT_EQ(four.exit_code, 2) << "four numbers are neither form";
  // The flipper-less robot reports no flipper keys.
  const CliRun plain = runCli(
      "simulate --map builtin:flat --model surface --robot "
      "config/robot_flipperless.yaml --controls \"0.5,0.5,1\" --json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("flippers"));
}

// Every command that loads a cloud says when its points are sparser than the voxels, as
// `convert` and `plan` do: the map has holes then, and the message names the voxel size to use.
TEST(SimulateCli, CommandsLoadingASparseCloudWarnOfItsHoles) {
  const std::string pcd = "/tmp/tracked_planner_sparse_" + std::to_string(getpid()) + ".pcd";
  const CliRun convert =
      runCli("convert --in \"scan:spacing=0.1,seed=1:builtin:flat\" --out " + pcd);
  ASSERT_EQ(convert.exit_code, 0) << convert.err;
  const CliRun simulate = runCli("simulate --map " + pcd +
                                 " --resolution 0.05 --model surface --controls \"0.5,0.5,1\"");
  const CliRun heuristic =
      runCli("heuristic --map " + pcd + " --resolution 0.05 --start 0,0,0 --goal 2,0,0");
  const CliRun dense = runCli("simulate --map " + pcd +
                              " --resolution 0.1 --model surface --controls \"0.5,0.5,1\"");
  std::remove(pcd.c_str());
  for (const CliRun* run : {&simulate, &heuristic}) {
    EXPECT_EQ(run->exit_code, 0) << run->err;
    EXPECT_NE(run->err.find("warning: "), std::string::npos) << run->err;
    EXPECT_NE(run->err.find("m apart"), std::string::npos) << run->err;
  }
  EXPECT_EQ(dense.exit_code, 0) << dense.err;
  EXPECT_EQ(dense.err.find("warning: "), std::string::npos) << dense.err;
}

}  // namespace
}  // namespace tracked_planner::test
