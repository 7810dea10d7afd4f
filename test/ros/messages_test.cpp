#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include <ros/serialization.h>

#include "tracked_planner/Octomap.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::ros_layer {
namespace {

std::string serialise(const octomap::OcTree& tree) {
  std::ostringstream out;
  tree.writeBinaryConst(out);
  return out.str();
}

TEST(OctomapMessage, HasTheMd5OfOctomapMsgs) {
  EXPECT_STREQ(ros::message_traits::MD5Sum<tracked_planner::Octomap>::value(),
               "9a45536b45c5e409cd49f04bb2d9999f");
  EXPECT_STREQ(ros::message_traits::DataType<tracked_planner::Octomap>::value(),
               "tracked_planner/Octomap");
}

TEST(OctomapMessage, TreeSurvivesTheWireInBothFormats) {
  const auto tree = terrain::makeBuiltinWorld("stairs", 0.1).tree;
  for (bool binary : {true, false}) {
    tracked_planner::Octomap msg;
    treeToMessage(*tree, binary, msg);
    EXPECT_EQ(msg.id, "OcTree");
    // Serialise exactly as a publisher would and read it back as a subscriber would.
    const ros::SerializedMessage wire = ros::serialization::serializeMessage(msg);
    tracked_planner::Octomap received;
    ros::serialization::IStream in(wire.message_start, static_cast<uint32_t>(wire.num_bytes - 4));
    ros::serialization::deserialize(in, received);
    EXPECT_EQ(serialise(*messageToTree(received)), serialise(*tree)) << binary;
  }
}

TEST(OctomapMessage, MalformedMessagesAreTypedErrors) {
  tracked_planner::Octomap msg;
  treeToMessage(*terrain::makeBuiltinWorld("flat", 0.1).tree, true, msg);
  msg.data.resize(msg.data.size() / 2);
  EXPECT_THROW(messageToTree(msg), Error);
  msg.data.clear();
  EXPECT_THROW(messageToTree(msg), Error);
}

TEST(PythonBindings, GeneratedMessageModulesImport) {
  const std::string cmd = "PYTHONPATH=" TP_DEVEL_PYTHON_DIR
                          ":$PYTHONPATH /usr/bin/python3 -c 'import geometry_msgs.msg, "
                          "nav_msgs.msg, visualization_msgs.msg, sensor_msgs.msg, std_srvs.srv, "
                          "tracked_planner.msg; nav_msgs.msg.Path()'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

}  // namespace
}  // namespace tracked_planner::ros_layer
