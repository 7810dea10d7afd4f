<?xml version="1.0"?>
<package format="2">
  <name>tracked_planner</name>
  <version>0.1.0</version>
  <description>
    Physics-based kinodynamic motion planning for tracked rescue robots over 3D terrain: OMPL
    control planners propagate an ODE simulation of grousered chain tracks, guided by a
    traversability heuristic built from an OctoMap with PCL.
  </description>
  <maintainer email="dev@tracked-planner.invalid">tracked_planner developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>rosbag</depend>
  <depend>ompl</depend>
  <depend>libode-dev</depend>
  <depend>libpcl-all-dev</depend>
  <depend>octomap</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>libcli11-dev</depend>
  <depend>boost</depend>
  <depend>nanoflann</depend>

  <build_depend>message_generation</build_depend>
  <build_depend>python3-genpy</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>benchmark</test_depend>

  <export/>
</package>
