<!-- The planner node with its parameters and the robot model for rviz.
     roslaunch tracked_planner planner.launch [params:=FILE] [urdf:=FILE] -->
<launch>
  <arg name="params" default="$(find tracked_planner)/config/default.yaml"/>
  <arg name="urdf" default="$(find tracked_planner)/urdf/tracked_robot.urdf"/>
  <arg name="output" default="screen"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <!-- The wheels are continuous joints nobody measures (zero angles, so the model is whole);
       the flippers stand at the default posture of config/robot.yaml. -->
  <node pkg="rostopic" type="rostopic" name="wheel_joint_states"
        args="pub -s -r 2 /joint_states sensor_msgs/JointState
              '{header: auto, name: [left_sprocket_joint, left_road_wheel_joint, left_idler_joint,
                right_sprocket_joint, right_road_wheel_joint, right_idler_joint,
                front_left_flipper_joint, front_right_flipper_joint, rear_left_flipper_joint,
                rear_right_flipper_joint],
                position: [0, 0, 0, 0, 0, 0, 0.6, 0.6, 0.3, 0.3]}'"/>

  <node pkg="tracked_planner" type="tracked_planner_node" name="tracked_planner"
        output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg params)" subst_value="true"/>
  </node>
</launch>
