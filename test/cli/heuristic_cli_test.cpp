// `tracked_planner_cli heuristic` as users run it (contract: DESIGN.md, `heuristic --json`).

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace tracked_planner::test {
namespace {

TEST(HeuristicCli, JsonHasTheContractKeysAndPngIsWritten) {
  const std::string png = "/tmp/tracked_planner_heuristic_cli_test.png";
  std::remove(png.c_str());
  const CliRun run = runCli(
      "heuristic --map builtin:two_level --resolution 0.1 --start 0,0,0 "
      "--goal 5,0,1 --png " +
      png + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_GT(j.at("vertices").get<int>(), 1000);
  EXPECT_GT(j.at("edges").get<int>(), 1000);
  for (const char* k : {"surface", "normals", "classify", "graph", "dijkstra", "kdtree", "total"}) {
    EXPECT_GE(j.at("timings_s").at(k).get<double>(), 0.0) << k;
  }
  EXPECT_TRUE(j.at("h_start").is_number());
  EXPECT_GT(j.at("h_start").get<double>(), 5.0);
  EXPECT_NEAR(j.at("goal").at("z").get<double>(), 1.0, 1e-6);  // the upper floor
  EXPECT_EQ(j.at("samples").size(), 3u);

  std::ifstream f(png, std::ios::binary);
  ASSERT_TRUE(f.good()) << "no PNG written";
  char magic[8] = {};
  f.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(HeuristicCli, UnreachableStartIsNull) {
  const CliRun run =
      runCli("heuristic --map builtin:step:h=0.3 --resolution 0.1 --start 0,0,0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_TRUE(j.at("h_start").is_null());
  EXPECT_EQ(j.at("h_start_state"), "unreachable");
}

// The graph's CSV is still written, every label inf: it is what tells why the goal is refused.
TEST(HeuristicCli, BadGoalIsAOneLineTypedErrorAndTheGraphIsStillWritten) {
  const std::string csv = "/tmp/tracked_planner_heuristic_cli_refused.csv";
  std::remove(csv.c_str());
  const CliRun run =
      runCli("heuristic --map builtin:flat --resolution 0.1 --goal 5,0,3 --json --csv " + csv);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("invalid_goal"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;

  std::ifstream f(csv);
  std::string line;
  ASSERT_TRUE(std::getline(f, line)) << "no CSV written";
  EXPECT_EQ(line.rfind("x,y,z,class,cost,label,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string field;
    for (int k = 0; k <= 5; ++k)
      std::getline(ss, field, ',');
    EXPECT_EQ(field, "inf") << line;
    ++rows;
  }
  EXPECT_GT(rows, 1000);
  std::remove(csv.c_str());
}

}  // namespace
}  // namespace tracked_planner::test
