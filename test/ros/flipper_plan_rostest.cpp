// Planning with flippers through the node (test/ros/flipper_plan.test): on builtin:rescue the
// ~plan response carries flipper commands that vary along the plan, and ~planned_joint_states
// plays the flipper angles back, agreeing with the response's measured angles and moving
// towards each commanded target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <mutex>
#include <vector>

#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>

#include "rostest_helpers.h"
#include "tracked_planner/Octomap.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::ros_layer {
namespace {

using testing::callPlan;
using testing::requestFor;
using testing::waitFor;

const terrain::BuiltinWorld& world() {
  static const terrain::BuiltinWorld w = terrain::makeBuiltinWorld("rescue", 0.05);
  return w;
}

// One played-back joint state: plan time and [fl, fr, rl, rr].
struct Played {
  double t = 0.0;
  std::vector<double> flippers;
};

// The angles at plan time t, linear between the played samples (as the playback is between
// the planned states).
std::vector<double> anglesAt(const std::vector<Played>& played, double t) {
  auto it = std::lower_bound(played.begin(), played.end(), t,
                             [](const Played& p, double v) { return p.t < v; });
  if (it == played.begin()) return it->flippers;
  if (it == played.end()) return played.back().flippers;
  const Played& a = *(it - 1);
  const Played& b = *it;
  const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  std::vector<double> out(4);
  for (int k = 0; k < 4; ++k)
    out[k] = (1.0 - s) * a.flippers[k] + s * b.flippers[k];
  return out;
}

double range(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

TEST(FlipperPlan, CommandsAndPlayedJointStatesMoveTheFlippers) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("/tracked_planner/plan", ros::Duration(30.0)));
  double rate = 0.0;
  ASSERT_TRUE(ros::param::get("/tracked_planner/playback_rate", rate));
  ASSERT_GT(rate, 0.0);

  static ros::Publisher map_pub =
      nh.advertise<tracked_planner::Octomap>("/octomap_binary", 1, true);
  tracked_planner::Octomap map;
  treeToMessage(*world().tree, true, map);
  map.header.frame_id = "map";
  map_pub.publish(map);

  std::mutex mutex;
  std::vector<sensor_msgs::JointState> received;
  auto sub = nh.subscribe<sensor_msgs::JointState>("/tracked_planner/planned_joint_states", 10000,
                                                   [&](const sensor_msgs::JointState::ConstPtr& m) {
                                                     std::lock_guard<std::mutex> lock(mutex);
                                                     received.push_back(*m);
                                                   });
  visualization_msgs::MarkerArray::ConstPtr robot;
  auto robot_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/tracked_planner/planned_robot", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        robot = m;
      });
  ASSERT_TRUE(waitFor([&] { return sub.getNumPublishers() && robot_sub.getNumPublishers(); }, 10));
  ros::Duration(0.5).sleep();  // the node's side of the connections

  tracked_planner::Plan::Response res;
  ASSERT_TRUE(waitFor(
      [&] {
        res = callPlan(requestFor(world()));
        return res.message.find("no map") == std::string::npos;
      },
      20.0));
  ASSERT_EQ(res.status, "exact_solution") << res.message;
  EXPECT_TRUE(res.validated);

  // One flipper command per control, and measured angles at every planned state.
  const std::size_t controls = res.durations.size();
  ASSERT_GT(controls, 0U);
  ASSERT_EQ(res.front.size(), controls);
  ASSERT_EQ(res.rear.size(), controls);
  ASSERT_EQ(res.flipper_targets.size(), 4 * controls);
  ASSERT_EQ(res.flipper_states.size(), controls + 1);
  std::vector<double> commanded = res.front;
  commanded.insert(commanded.end(), res.rear.begin(), res.rear.end());
  EXPECT_GT(range(commanded), 0.1) << "the plan never moves its flippers";
  for (std::size_t i = 0; i < controls; ++i) {
    EXPECT_NEAR(res.front[i], 0.5 * (res.flipper_targets[4 * i] + res.flipper_targets[4 * i + 1]),
                1e-12);
    EXPECT_NEAR(res.rear[i],
                0.5 * (res.flipper_targets[4 * i + 2] + res.flipper_targets[4 * i + 3]), 1e-12);
  }
  const ros::Time start = res.path.header.stamp;
  std::vector<double> state_times;
  for (const auto& s : res.flipper_states) {
    ASSERT_EQ(s.name.size(), 4U);
    ASSERT_EQ(s.position.size(), 4U);
    state_times.push_back((s.header.stamp - start).toSec());
  }
  const std::vector<std::string> names = res.flipper_states.front().name;
  EXPECT_EQ(names[0], "front_left_flipper_joint");

  // The playback: every sample up to the path's end, plan time = (stamp - first) x rate.
  const double end = state_times.back();
  ASSERT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !received.empty() &&
               (received.back().header.stamp - received.front().header.stamp).toSec() * rate >=
                   end - 1e-6;
      },
      end / rate + 10.0));
  std::vector<Played> played;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& m : received) {
      Played p;
      p.t = (m.header.stamp - received.front().header.stamp).toSec() * rate;
      for (const auto& n : names) {
        const auto at = std::find(m.name.begin(), m.name.end(), n);
        ASSERT_NE(at, m.name.end()) << n;
        p.flippers.push_back(m.position[static_cast<std::size_t>(at - m.name.begin())]);
      }
      played.push_back(p);
    }
  }
  double step = 0.1;
  ros::param::get("/tracked_planner/playback_step", step);
  EXPECT_EQ(played.size(), static_cast<std::size_t>(std::ceil(end / step - 1e-9)) + 1)
      << "samples lost or extra";
  std::vector<double> front_left;
  for (const auto& p : played)
    front_left.push_back(p.flippers[0]);
  std::vector<double> rear_left;
  for (const auto& p : played)
    rear_left.push_back(p.flippers[2]);
  EXPECT_GT(std::max(range(front_left), range(rear_left)), 0.1) << "the flippers never move";

  // The played angles are the response's measured ones at the planned states...
  for (std::size_t i = 0; i < state_times.size(); ++i) {
    const auto a = anglesAt(played, state_times[i]);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(a[k], res.flipper_states[i].position[k], 1e-4) << "state " << i << " " << k;
  }
  // ...and they track the commands: over a control that asks a flipper to move by more than
  // 0.1 rad, the flipper ends nearer its target than it started (a flipper pressed against
  // a stair may stall, so most, not all).
  int asked = 0, moved_towards = 0;
  for (std::size_t i = 0; i < controls; ++i) {
    const auto a0 = anglesAt(played, state_times[i]);
    const auto a1 = anglesAt(played, state_times[i + 1]);
    for (int k = 0; k < 4; ++k) {
      const double target = res.flipper_targets[4 * i + k];
      if (std::abs(target - a0[k]) <= 0.1) continue;
      ++asked;
      if (std::abs(target - a1[k]) < std::abs(target - a0[k])) ++moved_towards;
    }
  }
  std::cout << "flipper moves asked " << asked << ", ended nearer the target " << moved_towards
            << " (" << played.size() << " joint states, " << controls << " controls)\n";
  ASSERT_GT(asked, 0);
  EXPECT_GE(moved_towards, 0.8 * asked);

  // The posed robot ends at the path's end.
  ASSERT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return robot != nullptr;
      },
      5.0));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GE(robot->markers.size(), 20U);
  EXPECT_EQ(robot->markers.front().header.frame_id, "map");
}

}  // namespace
}  // namespace tracked_planner::ros_layer

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::testing::rostestMain(argc, argv, "flipper_plan_test");
}
