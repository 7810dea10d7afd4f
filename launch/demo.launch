<!-- The demo: builtin:rescue published as a latched map, the robot's tf at the world's start,
     the planner, and rviz when a display exists.
     roslaunch tracked_planner demo.launch [map:=builtin:rescue] [rviz:=true|false] [goal:=true]
     Then: rosservice call /tracked_planner/plan "{goal: {header: {frame_id: map},
       pose: {position: {x: 5.0, y: 0.0, z: 0.76}, orientation: {w: 1.0}}}, time_limit: 30.0}" -->
<launch>
  <arg name="map" default="builtin:rescue"/>
  <arg name="resolution" default="0.05"/>
  <arg name="rviz" default="$(eval optenv('DISPLAY', '') != '')"/>
  <!-- goal:=true (default) sends the world's default goal (5, 0, 0.76) 5 s after start-up. -->
  <arg name="goal" default="true"/>

  <node pkg="tracked_planner" type="map_publisher_node" name="map_publisher" output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="resolution" value="$(arg resolution)"/>
    <param name="frame_id" value="map"/>
    <param name="rate" value="0.2"/>
    <param name="publish_robot_tf" value="true"/>
    <param name="robot_config" value="$(find tracked_planner)/config/robot.yaml"/>
  </node>

  <include file="$(find tracked_planner)/launch/planner.launch"/>

  <node if="$(arg goal)" pkg="rostopic" type="rostopic" name="demo_goal" output="screen"
        args="pub -1 /tracked_planner/goal geometry_msgs/PoseStamped
              '{header: {frame_id: map}, pose: {position: {x: 5.0, y: 0.0, z: 0.76}, orientation: {w: 1.0}}}'"
        launch-prefix="bash -c 'sleep 5; exec &quot;$0&quot; &quot;$@&quot;'"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find tracked_planner)/config/planner.rviz"/>
</launch>
