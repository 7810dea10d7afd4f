#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace tracked_planner::test {
namespace {

std::string writeFile(const std::string& name, const std::string& content) {
  const std::string path = "/tmp/tracked_planner_cli_test_" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

int countLines(const std::string& text) {
  int lines = 0;
  for (char c : text)
    lines += c == '\n';
  return lines;
}

TEST(ConvertCli, BuiltinWorldWritesAReadableOctreeAndJson) {
  const std::string out = "/tmp/tracked_planner_cli_test_step.bt";
  const CliRun run =
      runCli("convert --in builtin:step:h=0.15 --resolution 0.05 --out " + out + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.05);
  EXPECT_NEAR(j["bounds"]["max"][2].get<double>(), 0.15, 1e-9);
  EXPECT_GT(j["occupied_leaves"].get<int>(), 0);
  // Re-reading the written file gives the same summary.
  const CliRun again = runCli("convert --in " + out + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["occupied_voxels"], j["occupied_voxels"]);
}

TEST(ConvertCli, BadInputGivesOneLineErrorAndNonZeroExit) {
  std::string bt;
  {
    const CliRun ok =
        runCli("convert --in builtin:flat --out /tmp/tracked_planner_cli_test_full.bt");
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    std::ifstream in("/tmp/tracked_planner_cli_test_full.bt", std::ios::binary);
    bt.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  struct Case {
    std::string args;
    std::string expect;  // a word the message must contain
  };
  const std::vector<Case> cases{
      {"convert --in " + writeFile("cut.bt", bt.substr(0, bt.size() / 3)), "truncated"},
      {"convert --in " + writeFile("empty.pcd", ""), "empty"},
      {"convert --in " + writeFile("text.stl", "just some text\n"), "not an STL"},
      {"convert --in builtin:flat --resolution -0.1", "resolution"},
      {"convert --in builtin:nowhere", "unknown builtin world"},
      {"convert --in /nonexistent/map.bt", "no such file"},
      {"convert --in builtin:flat --translate 1,2", "--translate"},
      {"convert --in builtin:flat --out /tmp/x.txt", ".bt or .ot"},
  };
  for (const auto& c : cases) {
    const CliRun run = runCli(c.args);
    EXPECT_NE(run.exit_code, 0) << c.args;
    EXPECT_LT(run.exit_code, 128) << c.args << " crashed";
    EXPECT_EQ(countLines(run.err), 1) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.expect), std::string::npos) << c.args << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << c.args;
  }
}

}  // namespace
}  // namespace tracked_planner::test
