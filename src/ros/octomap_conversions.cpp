#include "tracked_planner/ros/octomap_conversions.h"

#include "tracked_planner/terrain/octree_io.h"

namespace tracked_planner::ros_layer {

void treeToMessage(const octomap::OcTree& tree, bool binary, tracked_planner::Octomap& msg) {
  msg.binary = binary;
  msg.id = tree.getTreeType();
  msg.resolution = tree.getResolution();
  msg.data = terrain::octreeToMessageData(tree, binary);
}

std::shared_ptr<octomap::OcTree> messageToTree(const tracked_planner::Octomap& msg,
                                               const terrain::MapLimits& limits) {
  return terrain::octreeFromMessageData(msg.binary, msg.id, msg.resolution, msg.data, limits);
}

}  // namespace tracked_planner::ros_layer
