<!-- Replays a recorded bag (an OctoMap on /octomap_binary, the robot on /tf) into the planner.
     roslaunch tracked_planner bag.launch bag:=FILE [rate:=1.0] [use_sim_time:=true] -->
<launch>
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="rviz" default="false"/>
  <!-- The bag's clock (rosbag play publishes /clock): a robot pose on /tf stamped when it was
       recorded is then current, within the node's tf_max_age, and rviz shows the bag's time. -->
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <include file="$(find tracked_planner)/launch/planner.launch"/>

  <!-- -d 2: the planner subscribes before the first message; only the map and tf topics. -->
  <arg name="play_args" value="-d 2 -r $(arg rate) $(arg bag) --topics /octomap_binary /tf /tf_static"/>
  <node if="$(arg use_sim_time)" pkg="rosbag" type="play" name="rosbag_play" output="screen"
        args="--clock $(arg play_args)"/>
  <node unless="$(arg use_sim_time)" pkg="rosbag" type="play" name="rosbag_play" output="screen"
        args="$(arg play_args)"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find tracked_planner)/config/planner.rviz"/>
</launch>
