// The planner node under adversarial input (test/ros/robustness.test, docs/robustness.md).
// Every case checks the typed status and the message, and that the node still plans after it.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <future>
#include <iostream>
#include <limits>
#include <mutex>
#include <thread>

#include <rosgraph_msgs/Log.h>
#include <tf2_ros/transform_broadcaster.h>

#include "rostest_helpers.h"
#include "tracked_planner/Octomap.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::ros_layer {
namespace {

using testing::callPlan;
using testing::pose;
using testing::requestFor;
using testing::slowed;
using testing::waitFor;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const terrain::BuiltinWorld& step() {
  static const terrain::BuiltinWorld w = terrain::makeBuiltinWorld("step", 0.05);
  return w;
}

tracked_planner::Octomap messageOf(const octomap::OcTree& tree) {
  tracked_planner::Octomap msg;
  treeToMessage(tree, true, msg);
  msg.header.frame_id = "map";
  return msg;
}

double groundOffset() {
  std::string path;
  EXPECT_TRUE(ros::param::get("/tracked_planner/robot_config", path));
  return physics::loadRobotConfig(path).vehicle.groundOffset();
}

tracked_planner::Plan::Request goodRequest() {
  return requestFor(step());
}

// The node's ERROR and WARN lines from /rosout.
class RosoutLog {
 public:
  explicit RosoutLog(ros::NodeHandle& nh)
      : sub_(nh.subscribe("/rosout", 100, &RosoutLog::onLog, this)) {}

  // Forgets the lines seen so far.
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.clear();
  }

  // Waits for a line from /tracked_planner containing every word; returns it or "".
  std::string waitFor(const std::vector<std::string>& words, double seconds) {
    std::string found;
    testing::waitFor(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& line : lines_) {
            bool all = true;
            for (const auto& w : words)
              all = all && line.find(w) != std::string::npos;
            if (all) found = line;
          }
          return !found.empty();
        },
        seconds);
    return found;
  }

 private:
  void onLog(const rosgraph_msgs::Log::ConstPtr& m) {
    if (m->name != "/tracked_planner" || m->level < rosgraph_msgs::Log::WARN) return;
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.push_back(m->msg);
  }

  std::mutex mutex_;
  std::vector<std::string> lines_;
  ros::Subscriber sub_;
};

class RobustnessTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(ros::service::waitForService("/tracked_planner/plan", ros::Duration(30.0)));
    ros::NodeHandle nh;
    map_pub_ = nh.advertise<tracked_planner::Octomap>("/octomap_binary", 1, true);
    log_ = std::make_unique<RosoutLog>(nh);
    ASSERT_TRUE(waitFor([] { return map_pub_.getNumSubscribers() > 0; }, 10.0));
    publishMap(*step().tree);
  }
  static void TearDownTestSuite() {
    log_.reset();
    map_pub_.shutdown();
  }

  static void publishMap(const octomap::OcTree& tree) { map_pub_.publish(messageOf(tree)); }

  // Plans the good request, retrying while a just-published map is on its way.
  static tracked_planner::Plan::Response planWhenReady(const tracked_planner::Plan::Request& req) {
    tracked_planner::Plan::Response res;
    waitFor(
        [&] {
          res = callPlan(req);
          return res.message.find("no map") == std::string::npos;
        },
        20.0);
    return res;
  }

  static ros::Publisher map_pub_;
  static std::unique_ptr<RosoutLog> log_;
  ros::NodeHandle nh_;
};

ros::Publisher RobustnessTest::map_pub_;
std::unique_ptr<RosoutLog> RobustnessTest::log_;

// A complete 8-ary tree `levels` deep as a binary stream: tiny data, a huge tree.
std::vector<int8_t> completeTree(int levels) {
  std::vector<int8_t> out;
  std::function<void(int)> node = [&](int level) {
    const auto code = static_cast<int8_t>(level + 1 < levels ? 0xFF : 0xAA);
    out.push_back(code);
    out.push_back(code);
    for (int i = 0; level + 1 < levels && i < 8; ++i)
      node(level + 1);
  };
  node(0);
  return out;
}

TEST_F(RobustnessTest, BadMapsAreRefusedAndPlanningContinuesOnThePreviousMap) {
  ASSERT_EQ(planWhenReady(goodRequest()).status, "exact_solution");
  const tracked_planner::Octomap good = messageOf(*step().tree);
  octomap::OcTree far(0.05);
  far.updateNode(-60.0, -60.0, 0.0, true);
  far.updateNode(60.0, 60.0, 0.0, true);  // 2400 x 2400 cells > max_map_columns 4e6
  struct Case {
    const char* what;
    std::function<void(tracked_planner::Octomap&)> change;
    const char* words;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Case> cases = {
      {"truncated", [](auto& m) { m.data.resize(m.data.size() / 2); }, "truncated"},
      {"wrong id", [](auto& m) { m.id = "ColorOcTree"; }, "'ColorOcTree' is not supported"},
      {"resolution 0", [](auto& m) { m.resolution = 0.0; }, "resolution must be finite"},
      {"negative resolution", [](auto& m) { m.resolution = -0.05; }, "resolution must be finite"},
      {"NaN resolution", [&](auto& m) { m.resolution = nan; }, "resolution must be finite"},
      {"empty data", [](auto& m) { m.data.clear(); }, "data is empty"},
      {"over max_map_bytes", [](auto& m) { m.data.assign(5000000, 0); }, "max_map_bytes"},
      {"gigantic tree (2.4 million nodes in 600 kB)", [](auto& m) { m.data = completeTree(7); },
       "more than 1000000 nodes"},
      {"endless nesting", [](auto& m) { m.data.assign(1 << 20, static_cast<int8_t>(0xFF)); },
       "deeper than"},
      {"two voxels 170 m apart", [&](auto& m) { m = messageOf(far); }, "max_map_columns"},
  };
  for (const auto& c : cases) {
    tracked_planner::Octomap msg = good;
    c.change(msg);
    log_->clear();
    map_pub_.publish(msg);
    const std::string line = log_->waitFor({"map refused (invalid_input)", c.words}, 10.0);
    EXPECT_FALSE(line.empty()) << c.what << ": no 'map refused (invalid_input): ..." << c.words
                               << "' on /rosout";
    EXPECT_NE(line.find("planning continues on the previous map"), std::string::npos) << line;
  }
  // Still the step world: the same plan succeeds.
  const auto res = callPlan(goodRequest());
  EXPECT_EQ(res.status, "exact_solution") << res.message;
  EXPECT_TRUE(res.validated);
}

TEST_F(RobustnessTest, MissingOrStaleTfIsAnInvalidStart) {
  auto req = goodRequest();
  req.start.header.frame_id = "";  // the robot's tf pose
  auto res = callPlan(req);
  EXPECT_EQ(res.status, "invalid_start");
  EXPECT_NE(res.message.find("no robot pose (tf map -> base_link)"), std::string::npos)
      << res.message;

  // /tf is not latched: publish at 20 Hz, 10 s old (localisation died), then fresh.
  tf2_ros::TransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped tf;
  tf.header.frame_id = "map";
  tf.child_frame_id = "base_link";
  tf.transform.translation.x = 0.2;
  tf.transform.translation.z = groundOffset();
  tf.transform.rotation.w = 1.0;
  std::atomic<double> age{10.0};
  std::atomic<bool> publishing{true};
  std::thread publisher([&] {
    while (publishing) {
      tf.header.stamp = ros::Time::now() - ros::Duration(age.load());
      broadcaster.sendTransform(tf);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  waitFor(
      [&] {
        res = callPlan(req);
        return res.message.find("no robot pose") == std::string::npos;
      },
      10.0);
  EXPECT_EQ(res.status, "invalid_start");
  EXPECT_NE(res.message.find("s old, more than tf_max_age (1.0"), std::string::npos) << res.message;

  // Fresh poses again: the plan starts from tf (a short hop, so it is quick on a loaded CI).
  age = 0.0;
  ros::Duration(0.3).sleep();
  req.goal = pose("map", 1.5, 0.0, 0.0);
  res = callPlan(req);
  publishing = false;
  publisher.join();
  EXPECT_EQ(res.status, "exact_solution") << res.message;
  ASSERT_FALSE(res.path.poses.empty());
  EXPECT_NEAR(res.path.poses.front().pose.position.x, 0.2, 0.15);
}

tracked_planner::Plan::Request slowRequest(double time_limit) {
  return slowed(goodRequest(), time_limit);
}

TEST_F(RobustnessTest, ANewMapDuringPlanningIsUsedByTheNextPlan) {
  auto running = std::async(std::launch::async, [] { return callPlan(slowRequest(3.0)); });
  ros::Duration(1.0).sleep();
  const auto flat = terrain::makeBuiltinWorld("flat", 0.05);
  publishMap(*flat.tree);
  const auto first = running.get();
  // The running plan finished on the step world.
  EXPECT_TRUE(first.status == "approximate_solution" || first.status == "timeout") << first.status;
  EXPECT_EQ(first.message.rfind("time limit reached", 0), 0u) << first.message;
  // The next one plans on the flat world: straight through where the step was.
  tracked_planner::Plan::Request req;
  req.start = pose("map", 0.0, 0.0, 0.0);
  req.goal = pose("map", 3.0, 0.0, 0.0);
  tracked_planner::Plan::Response res;
  ASSERT_TRUE(waitFor(
      [&] {
        res = callPlan(req);
        return res.status == "exact_solution" && std::abs(res.goal.z) < 0.05;
      },
      30.0))
      << res.status << ": " << res.message << " (goal z " << res.goal.z << ")";
  publishMap(*step().tree);  // back to the step world
  ASSERT_TRUE(waitFor([&] { return callPlan(goodRequest()).goal.z > 0.1; }, 30.0));
}

std::string nodeBinary() {
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string dir(self, n > 0 ? static_cast<std::size_t>(n) : 0);
  return dir.substr(0, dir.rfind('/')) + "/tracked_planner_node";
}

// A second planner process, stopped with SIGINT (Ctrl-C, roslaunch's shutdown) in the middle
// of a plan: it must cancel the plan and exit cleanly within seconds, not after the time limit.
TEST_F(RobustnessTest, ShutdownDuringPlanningExitsCleanly) {
  XmlRpc::XmlRpcValue params;
  ASSERT_TRUE(ros::param::get("/tracked_planner", params));
  ros::param::set("/victim", params);
  const std::string binary = nodeBinary();
  ASSERT_EQ(access(binary.c_str(), X_OK), 0) << binary;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(binary.c_str(), binary.c_str(), "__name:=victim", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_TRUE(ros::service::waitForService("/victim/plan", ros::Duration(30.0)));
  // Wait for its map, then start a long plan.
  ASSERT_TRUE(waitFor(
      [] {
        return callPlan(slowRequest(0.1), "/victim/plan").message.find("no map") ==
               std::string::npos;
      },
      20.0));
  auto call =
      std::async(std::launch::async, [] { return callPlan(slowRequest(120.0), "/victim/plan"); });
  ros::Duration(2.0).sleep();
  ASSERT_NE(call.wait_for(std::chrono::seconds(0)), std::future_status::ready);
  const auto t0 = Clock::now();
  kill(pid, SIGINT);
  int status = 0;
  pid_t done = 0;
  waitFor([&] { return (done = waitpid(pid, &status, WNOHANG)) == pid; }, 10.0);
  const double latency = since(t0);
  if (done != pid) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "the node did not exit within 10 s of SIGINT";
  }
  std::cout << "SIGINT during a plan -> node exited: " << latency << " s" << std::endl;
  EXPECT_TRUE(WIFEXITED(status)) << "died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_LT(latency, 3.0);
  // The caller is not left hanging: it gets the cancelled plan or a failed call.
  ASSERT_EQ(call.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  const auto res = call.get();
  EXPECT_TRUE(res.status == "service call failed" || res.message.rfind("cancelled", 0) == 0)
      << res.status << ": " << res.message;
  // The main node is unaffected.
  EXPECT_EQ(callPlan(goodRequest()).status, "exact_solution");
}

// A parameter of the wrong type stops the node at start-up with a message naming it.
TEST_F(RobustnessTest, ABadParameterStopsTheNodeAtStartUp) {
  XmlRpc::XmlRpcValue params;
  ASSERT_TRUE(ros::param::get("/tracked_planner", params));
  ros::param::set("/badparams", params);
  ros::param::set("/badparams/tf_timeout", std::string("soon"));
  const std::string binary = nodeBinary();
  const std::string err = "/tmp/tracked_planner_badparams_" + std::to_string(getpid()) + ".err";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!freopen(err.c_str(), "w", stderr)) _exit(126);
    execl(binary.c_str(), binary.c_str(), "__name:=badparams", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  pid_t done = 0;
  waitFor([&] { return (done = waitpid(pid, &status, WNOHANG)) == pid; }, 20.0);
  if (done != pid) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "the node kept running with a bad parameter";
  }
  ASSERT_TRUE(WIFEXITED(status)) << "died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("parameter /badparams/tf_timeout: must be a number"), std::string::npos)
      << text;
  std::remove(err.c_str());
  ros::param::del("/badparams");
}

}  // namespace
}  // namespace tracked_planner::ros_layer

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::testing::rostestMain(argc, argv, "robustness_rostest");
}
