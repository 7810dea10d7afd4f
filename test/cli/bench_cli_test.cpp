// `tracked_planner_cli bench` and scripts/bench_report.py: the raw JSON a run writes, bad matrix
// input, and the report's aggregation (success, median, p90, speed-up) on known numbers. The
// benchmark itself is not run here (make bench); one short plan keeps this test to seconds.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace tracked_planner::test {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(BenchCli, OneRunWritesTheRecordWithMemoryAndMapTimings) {
  const std::string out = "/tmp/tracked_planner_bench_cli_test.json";
  std::remove(out.c_str());
  const CliRun run = runCli(
      "bench --scenarios step --planners kpiece --k 4 --models surface --seeds 1 "
      "--time-limit 5 --map-repeats 1 --no-chain-check --out " +
      out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(readFile(out));
  EXPECT_NE(j.at("command").get<std::string>().find("--no-chain-check"), std::string::npos);
  EXPECT_EQ(j.at("time_limit_s").get<double>(), 5.0);
  ASSERT_EQ(j.at("runs").size(), 1u);
  const auto& r = j.at("runs")[0];
  EXPECT_EQ(r.at("scenario"), "step");
  EXPECT_EQ(r.at("cell"), "kpiece h k=4 surface");
  EXPECT_EQ(r.at("k"), 4);
  EXPECT_EQ(r.at("seed"), 1);
  EXPECT_EQ(r.at("child"), "exit 0");
  const std::string status = r.at("status");
  EXPECT_TRUE(status == "exact_solution" || status == "approximate_solution" || status == "timeout")
      << status;
  EXPECT_GT(r.at("propagations").get<int>(), 0);
  EXPECT_GT(r.at("tree_states").get<int>(), 0);
  EXPECT_LE(r.at("time_s").get<double>(), 5.0 + 1.0);
  EXPECT_GT(r.at("simulated_time_s").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(r.at("propagation_step_s").get<double>(), 0.1);
  // A planner with an ODE world and an octree cannot fit in a few MB: the figure is the
  // child's own peak, not zero and not the parent's.
  EXPECT_GT(r.at("peak_rss_mb").get<double>(), 5.0);
  EXPECT_LT(r.at("peak_rss_mb").get<double>(), 4096.0);
  if (status == "exact_solution") {
    EXPECT_GT(r.at("path_duration_s").get<double>(), 0.0);
    EXPECT_GT(r.at("path_length_m").get<double>(), 1.0);
  }
  EXPECT_FALSE(r.contains("chain_valid"));  // --no-chain-check
  ASSERT_EQ(j.at("maps").size(), 1u);
  const auto& m = j.at("maps")[0];
  EXPECT_EQ(m.at("status"), "ok");
  EXPECT_GT(m.at("vertices").get<int>(), 1000);
  EXPECT_GT(m.at("timings_s").at("total").get<double>(), 0.0);
  EXPECT_GT(m.at("timings_s").at("dijkstra").get<double>(), 0.0);
}

TEST(BenchCli, BadMatrixIsATypedErrorBeforeAnyRun) {
  const std::string out = "/tmp/tracked_planner_bench_cli_bad.json";
  for (const std::string args :
       {"--scenarios nowhere", "--k 0", "--k two", "--models jelly", "--planners astar",
        "--workers 0", "--workers 65", "--seeds 0", "--first-seed 0", "--time-limit -1"}) {
    std::remove(out.c_str());
    const CliRun run = runCli("bench " + args + " --out " + out);
    EXPECT_NE(run.exit_code, 0) << args;
    EXPECT_NE(run.exit_code, 128 + 11) << args << ": crashed";
    EXPECT_FALSE(run.err.empty()) << args;
    EXPECT_FALSE(std::ifstream(out).good()) << args << ": wrote results anyway";
  }
}

// The report on hand-made runs: 3 seeds, one failure, a failing baseline, a chain check.
TEST(BenchReport, AggregatesSuccessMedianP90AndSpeedUp) {
  if (!std::ifstream("scripts/bench_report.py").good()) {
    GTEST_SKIP() << "run from the repository root (catkin's run_tests does)";
  }
  auto run = [](const std::string& cell, int k, int seed, const std::string& status, double t) {
    return nlohmann::json{{"scenario", "step"},
                          {"cell", cell},
                          {"planner", "kpiece"},
                          {"k", k},
                          {"model", "surface"},
                          {"workers", 1},
                          {"seed", seed},
                          {"status", status},
                          {"time_s", t},
                          {"propagations", 800},
                          {"tree_states", 50},
                          {"path_duration_s", 10.0},
                          {"path_length_m", 5.0},
                          {"validated", true},
                          {"simulated_time_s", 400.0},
                          {"propagation_step_s", 0.1},
                          {"peak_rss_mb", 40.0 + seed},
                          {"chain_valid", seed != 2},
                          {"surface_replay_s", 0.1},
                          {"chain_replay_s", 2.0}};
  };
  nlohmann::json runs = nlohmann::json::array();
  for (int s = 1; s <= 3; ++s)
    runs.push_back(run("kpiece no-heuristic surface", 0, s, "timeout", 30.0));
  runs.push_back(run("kpiece h k=8 surface", 8, 1, "exact_solution", 2.0));
  runs.push_back(run("kpiece h k=8 surface", 8, 2, "exact_solution", 1.0));
  runs.push_back(run("kpiece h k=8 surface", 8, 3, "timeout", 30.0));
  const nlohmann::json report = {{"command", "tracked_planner_cli bench --test"},
                                 {"date", "2026-12-13 12:00 UTC"},
                                 {"host", "test host"},
                                 {"time_limit_s", 30.0},
                                 {"runs", runs}};
  const std::string json = "/tmp/tracked_planner_bench_report_test.json";
  const std::string md = "/tmp/tracked_planner_bench_report_test.md";
  std::ofstream(json) << report.dump();
  std::ofstream(md) << "# x\n\nkept\n\n<!-- t:begin -->\nold\n<!-- t:end -->\n\nafter\n";
  const int rc = std::system(("/usr/bin/python3 scripts/bench_report.py " + json + " --markdown " +
                              md + " --section t > /dev/null")
                                 .c_str());
  ASSERT_EQ(rc, 0);
  const std::string text = readFile(md);
  EXPECT_NE(text.find("kept"), std::string::npos);
  EXPECT_NE(text.find("after"), std::string::npos);
  EXPECT_EQ(text.find("old"), std::string::npos);
  EXPECT_NE(text.find("`tracked_planner_cli bench --test`"), std::string::npos);
  // 2/3 solved; median of {1, 2, fail} = 2 s; p90 (nearest rank) = the failure; chain 1/2
  // of the solved runs (seeds 1 and 2); peak RSS the largest of the cell (43 MB).
  EXPECT_NE(text.find("| step | kpiece h k=8 surface | 2/3 | 2.00 | fail | 800 | 50 | 10.0 | "
                      "5.0 | 100% | 1/2 | 200.0 | 43 |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| step | kpiece no-heuristic surface | 0/3 | fail | fail |"),
            std::string::npos);
  // The baseline never solved: the speed-up is a lower bound, limit / median = 15x.
  EXPECT_NE(text.find(">= 15.0x"), std::string::npos);
  // floor = 10 s / 0.1 s x 8 = 800 propagations: ratio 1.0x.
  EXPECT_NE(text.find("| 800 | 800 | 1.0x |"), std::string::npos);
  // replay: 10 s in 0.1 s (100x) against 10 s in 2 s (5x): 20x.
  EXPECT_NE(text.find("| 100.0 | 5.0 | 20.0x |"), std::string::npos);
}

}  // namespace
}  // namespace tracked_planner::test
