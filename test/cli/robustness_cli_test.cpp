// Adversarial input to `tracked_planner_cli plan` and `convert` (docs/robustness.md): every case
// ends with a clear exit code and a one-line typed error on stderr (or the typed status in
// result.json), never a signal. Cases that fail before the search cost milliseconds.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace tracked_planner::test {
namespace {

std::string tmp(const std::string& name) {
  return "/tmp/tracked_planner_robust_cli_" + std::to_string(getpid()) + "_" + name;
}

std::string writeFile(const std::string& name, const std::string& content) {
  const std::string path = tmp(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

// One line on stderr: "error (<status>): <message>".
void expectTypedError(const CliRun& run, int exit_code, const std::string& status,
                      const std::string& words, const std::string& what) {
  EXPECT_EQ(run.exit_code, exit_code) << what << ": " << run.err;
  EXPECT_LT(run.exit_code, 128) << what << " died of a signal";
  EXPECT_EQ(run.err.rfind("error (" + status + "): ", 0), 0u) << what << ": " << run.err;
  EXPECT_NE(run.err.find(words), std::string::npos) << what << ": " << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << what << ": " << run.err;
}

const char* kPlan = "plan --map builtin:step --no-png ";

TEST(RobustnessCli, BadPlanArgumentsAreTypedErrors) {
  const std::string yaml_key = writeFile("key.yaml", "planner:\n  bogus_key: 1\n");
  const std::string yaml_param =
      writeFile("param.yaml", "planner:\n  planner_params: {bogus_param: \"1\"}\n");
  struct Case {
    std::string args;
    std::string status;
    std::string words;
  };
  const std::vector<Case> cases{
      {"--start nan,0,0,0", "invalid_input", "--start: 'nan' is not a finite number"},
      {"--goal inf,0,0", "invalid_input", "--goal: 'inf' is not a finite number"},
      {"--time-limit -1", "invalid_input", "time_limit must be finite and > 0"},
      {"--time-limit 1e9", "invalid_input", "time_limit must be at most one day"},
      {"--controls-per-step 1000000", "invalid_input", "controls_per_step must be in [1, 1024]"},
      // 0 is a value like any other, not "the config's default".
      {"--controls-per-step 0", "invalid_input", "controls_per_step must be in [1, 1024], got 0"},
      {"--workers 0", "invalid_input", "workers must be in [1, 64]"},
      {"--time-limit 0", "invalid_input", "time_limit must be finite and > 0"},
      {"--seed 0", "invalid_input", "--seed must be in [1, 4294967295], got 0"},
      {"--seed -3", "invalid_input", "--seed must be in [1, 4294967295], got -3"},
      {"--planner astar", "invalid_input", "unknown planner 'astar'"},
      {"--planner-config " + yaml_key, "invalid_input", "unknown key planner.bogus_key"},
      {"--planner-config " + yaml_param, "invalid_input", "has no parameter 'bogus_param'"},
      {"--goal 5,0,3", "invalid_goal", ""},          // in the air
      {"--start 3,0,-0.25,0", "invalid_start", ""},  // 0.4 m inside the step
  };
  for (const auto& c : cases) {
    const std::string out = tmp("bad_out");
    const CliRun run = runCli(std::string(kPlan) + c.args + " --out " + out);
    expectTypedError(run, 2, c.status, c.words, c.args);
    // When the plan got as far as the planner, result.json carries the same status.
    const auto j = readJson(out + "/result.json");
    if (!j.is_null()) {
      EXPECT_EQ(j["status"], c.status) << c.args;
    }
    std::system(("rm -rf " + out).c_str());
  }
  std::remove(yaml_key.c_str());
  std::remove(yaml_param.c_str());
}

std::string pcd(const std::vector<std::string>& points) {
  std::ostringstream s;
  s << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
    << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
    << "\nDATA ascii\n";
  for (const auto& p : points)
    s << p << "\n";
  return s.str();
}

TEST(RobustnessCli, NonFinitePointsAreDroppedAndAnAllNanCloudIsRefused) {
  const std::string mixed =
      writeFile("mixed.pcd", pcd({"0.01 0.01 0.01", "nan 0 0", "0 inf 0", "1.01 0.01 0.01",
                                  "-inf -inf -inf", "nan nan nan"}));
  const CliRun run = runCli("convert --in " + mixed + " --resolution 0.1 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["occupied_leaves"], 2) << run.out;  // the two finite points

  const std::string nan = writeFile("nan.pcd", pcd({"nan nan nan", "inf 0 0"}));
  expectTypedError(runCli("convert --in " + nan), 2, "invalid_input", "no finite point", nan);
  expectTypedError(
      runCli("plan --map " + nan + " --start 0,0,0 --goal 1,0,0 --no-png --out " + tmp("nan_out")),
      2, "invalid_input", "no finite point", nan);
  std::remove(mixed.c_str());
  std::remove(nan.c_str());
}

// A well-formed .bt whose only leaf is free: a map with nothing to drive on.
std::string freeOnlyBt(const std::string& size) {
  return "# Octomap OcTree binary file\nid OcTree\nsize " + size + "\nres 0.1\ndata\n" +
         std::string("\x01\x00", 2);
}

TEST(RobustnessCli, EmptyAndGiganticOctreeFilesAreTypedErrors) {
  const std::string empty = writeFile("empty.bt", freeOnlyBt("2"));
  expectTypedError(runCli("plan --map " + empty + " --start 0,0,0 --goal 1,0,0 --no-png --out " +
                          tmp("empty_out")),
                   2, "invalid_input", "map has no occupied voxels", empty);
  const std::string huge = writeFile("huge.bt", freeOnlyBt("999999999999"));
  expectTypedError(runCli("convert --in " + huge), 2, "invalid_input", "claims 999999999999 nodes",
                   huge);
  const std::string nested =
      writeFile("nested.bt", "# Octomap OcTree binary file\nid OcTree\nres 0.1\ndata\n" +
                                 std::string(std::size_t{1} << 20, '\xff'));
  expectTypedError(runCli("convert --in " + nested), 2, "invalid_input", "deeper than", nested);
  std::system(("rm -rf " + empty + " " + huge + " " + nested + " " + tmp("empty_out")).c_str());
}

TEST(RobustnessCli, TheTreeCapStopsThePlanWithItsStatus) {
  // Below what any solution holds (a path to the goal 5 m away crosses at least 18 of
  // KPIECE1's 0.25 m cells, one state each).
  const std::string yaml = writeFile("cap.yaml", "planner:\n  max_tree_states: 10\n");
  const std::string out = tmp("cap_out");
  const CliRun run = runCli(std::string(kPlan) + "--planner-config " + yaml + " --out " + out);
  EXPECT_EQ(run.exit_code, 1) << run.err;  // approximate_solution or timeout
  const auto j = readJson(out + "/result.json");
  ASSERT_FALSE(j.is_null()) << run.err;
  EXPECT_TRUE(j["status"] == "approximate_solution" || j["status"] == "timeout") << j["status"];
  EXPECT_NE(j["message"].get<std::string>().find("max_tree_states"), std::string::npos)
      << j["message"];
  // Checked between expansions: the last may add up to max_control_steps (20) states past it.
  EXPECT_LE(j["tree_states"].get<int>(), 10 + 20);
  EXPECT_NE(run.err.find("max_tree_states"), std::string::npos) << run.err;
  std::system(("rm -rf " + out + " " + yaml).c_str());
}

// Ctrl-C in the middle of a search that cannot finish (256 candidates of up to 60 steps per
// expansion, towards a goal 5 m away with a 1 mm radius, which no motion ends in): the CLI
// writes the partial result and exits 1 within a second. (Reachable goals made this depend on
// the search's speed: builtin:step was solved in 3.9 s, before the interrupt at 4 s.)
TEST(RobustnessCli, InterruptDuringPlanningWritesThePartialResultWithinASecond) {
  const std::string yaml = writeFile("slow.yaml", "planner:\n  max_control_steps: 60\n");
  const std::string out = tmp("int_out");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen((out + ".err").c_str(), "w", stderr);
    execl(TP_CLI_PATH, TP_CLI_PATH, "plan", "--map", "builtin:flat", "--start", "0,0,0,0", "--goal",
          "5,0,0,0.001", "--no-png", "--controls-per-step", "256", "--time-limit", "120",
          "--planner-config", yaml.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The map and its graph take well under a second; give the search time to start.
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  const double latency =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "SIGINT -> exit: " << latency << " s" << std::endl;
  ASSERT_TRUE(WIFEXITED(status)) << "died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_LT(latency, 1.0);
  const auto j = readJson(out + "/result.json");
  ASSERT_FALSE(j.is_null());
  EXPECT_TRUE(j["status"] == "approximate_solution" || j["status"] == "timeout") << j["status"];
  EXPECT_EQ(j["message"].get<std::string>().rfind("cancelled", 0), 0u) << j["message"];
  EXPECT_GT(j["propagations"].get<int>(), 0) << "the interrupt came during the search";
  std::system(("rm -rf " + out + " " + out + ".err " + yaml).c_str());
}

}  // namespace
}  // namespace tracked_planner::test
