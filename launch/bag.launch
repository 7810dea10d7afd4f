<!-- Replays a recorded bag (an OctoMap on /octomap_binary, the robot on /tf) into the planner.
     roslaunch tracked_planner bag.launch bag:=FILE [rate:=1.0] -->
<launch>
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="rviz" default="false"/>

  <include file="$(find tracked_planner)/launch/planner.launch"/>

  <!-- -d 2: the planner subscribes before the first message; only the map and tf topics. -->
  <node pkg="rosbag" type="play" name="rosbag_play" output="screen"
        args="-d 2 -r $(arg rate) $(arg bag) --topics /octomap_binary /tf /tf_static"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find tracked_planner)/config/planner.rviz"/>
</launch>
