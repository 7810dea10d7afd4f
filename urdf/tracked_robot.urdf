<?xml version="1.0"?>
<!-- Rescue UGV of the Absolem class (the default robot): a 0.46 m chassis between two main
     tracks (axles 0.50 m apart, wheels r = 0.089 m, 0.097 m wide) and four flippers, one at
     each end of each track (0.29 m from the main axle to the tip wheel, r = 0.04 m), each
     turned about its main axle by a servo. The physics reads base_link's box, the wheel
     joints/cylinders (links named *sprocket*, *idler*, *road_wheel*) and the flipper joints
     (revolute, children named *flipper* with two cylinder collisions: big wheel on the axis,
     tip wheel); config/robot.yaml adds the chains and the servos. Flipper angle 0 puts the
     flipper's bottom run in line with the main track's; a positive angle raises the tip. -->
<robot name="tracked_robot">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="orange"><color rgba="0.9 0.45 0.1 1"/></material>
  <link name="base_link">
    <visual><origin xyz="0 0 0.06"/><geometry><box size="0.46 0.28 0.16"/></geometry><material name="orange"/></visual>
    <collision><origin xyz="0 0 0.06"/><geometry><box size="0.46 0.28 0.16"/></geometry></collision>
    <inertial><mass value="16.0"/><inertia ixx="0.139" ixy="0" ixz="0" iyy="0.316" iyz="0" izz="0.387"/></inertial>
  </link>
  <link name="left_track">
    <visual><geometry><box size="0.50 0.097 0.233"/></geometry><material name="black"/></visual>
    <visual><origin xyz="-0.25 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.097"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.25 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.097"/></geometry><material name="black"/></visual>
  </link>
  <joint name="left_track_joint" type="fixed">
    <parent link="base_link"/><child link="left_track"/><origin xyz="0 0.2 0"/>
  </joint>
  <link name="left_sprocket">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry><material name="grey"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry></collision>
    <inertial><mass value="0.8"/><inertia ixx="0.00221" ixy="0" ixz="0" iyy="0.00317" iyz="0" izz="0.00221"/></inertial>
  </link>
  <joint name="left_sprocket_joint" type="continuous">
    <parent link="base_link"/><child link="left_sprocket"/>
    <origin xyz="-0.25 0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_road_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry><material name="grey"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry></collision>
    <inertial><mass value="0.5"/><inertia ixx="0.00138" ixy="0" ixz="0" iyy="0.00198" iyz="0" izz="0.00138"/></inertial>
  </link>
  <joint name="left_road_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="left_road_wheel"/>
    <origin xyz="0.0 0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_idler">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry><material name="grey"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry></collision>
    <inertial><mass value="0.6"/><inertia ixx="0.00166" ixy="0" ixz="0" iyy="0.00238" iyz="0" izz="0.00166"/></inertial>
  </link>
  <joint name="left_idler_joint" type="continuous">
    <parent link="base_link"/><child link="left_idler"/>
    <origin xyz="0.25 0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_track">
    <visual><geometry><box size="0.50 0.097 0.233"/></geometry><material name="black"/></visual>
    <visual><origin xyz="-0.25 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.097"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.25 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.097"/></geometry><material name="black"/></visual>
  </link>
  <joint name="right_track_joint" type="fixed">
    <parent link="base_link"/><child link="right_track"/><origin xyz="0 -0.2 0"/>
  </joint>
  <link name="right_sprocket">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry><material name="grey"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry></collision>
    <inertial><mass value="0.8"/><inertia ixx="0.00221" ixy="0" ixz="0" iyy="0.00317" iyz="0" izz="0.00221"/></inertial>
  </link>
  <joint name="right_sprocket_joint" type="continuous">
    <parent link="base_link"/><child link="right_sprocket"/>
    <origin xyz="-0.25 -0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_road_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry><material name="grey"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry></collision>
    <inertial><mass value="0.5"/><inertia ixx="0.00138" ixy="0" ixz="0" iyy="0.00198" iyz="0" izz="0.00138"/></inertial>
  </link>
  <joint name="right_road_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="right_road_wheel"/>
    <origin xyz="0.0 -0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_idler">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry><material name="grey"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.097"/></geometry></collision>
    <inertial><mass value="0.6"/><inertia ixx="0.00166" ixy="0" ixz="0" iyy="0.00238" iyz="0" izz="0.00166"/></inertial>
  </link>
  <joint name="right_idler_joint" type="continuous">
    <parent link="base_link"/><child link="right_idler"/>
    <origin xyz="0.25 -0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="front_left_flipper">
    <visual><origin xyz="0.1429 0 -0.0245" rpy="0 0.1698 0"/><geometry><box size="0.290 0.05 0.129"/></geometry><material name="black"/></visual>
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.05"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0675" length="0.05"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.05"/></geometry></collision>
    <collision><origin xyz="0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
    <inertial><origin xyz="0.1429 0 -0.0245"/><mass value="1.2"/><inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0095" iyz="0" izz="0.0090"/></inertial>
  </link>
  <joint name="front_left_flipper_joint" type="revolute">
    <parent link="base_link"/><child link="front_left_flipper"/>
    <origin xyz="0.25 0.285 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.6" upper="1.6" effort="30" velocity="0.8"/>
  </joint>
  <link name="front_right_flipper">
    <visual><origin xyz="0.1429 0 -0.0245" rpy="0 0.1698 0"/><geometry><box size="0.290 0.05 0.129"/></geometry><material name="black"/></visual>
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.05"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0675" length="0.05"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.05"/></geometry></collision>
    <collision><origin xyz="0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
    <inertial><origin xyz="0.1429 0 -0.0245"/><mass value="1.2"/><inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0095" iyz="0" izz="0.0090"/></inertial>
  </link>
  <joint name="front_right_flipper_joint" type="revolute">
    <parent link="base_link"/><child link="front_right_flipper"/>
    <origin xyz="0.25 -0.285 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.6" upper="1.6" effort="30" velocity="0.8"/>
  </joint>
  <link name="rear_left_flipper">
    <visual><origin xyz="-0.1429 0 -0.0245" rpy="0 -0.1698 0"/><geometry><box size="0.290 0.05 0.129"/></geometry><material name="black"/></visual>
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.05"/></geometry><material name="black"/></visual>
    <visual><origin xyz="-0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0675" length="0.05"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.05"/></geometry></collision>
    <collision><origin xyz="-0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
    <inertial><origin xyz="-0.1429 0 -0.0245"/><mass value="1.2"/><inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0095" iyz="0" izz="0.0090"/></inertial>
  </link>
  <joint name="rear_left_flipper_joint" type="revolute">
    <parent link="base_link"/><child link="rear_left_flipper"/>
    <origin xyz="-0.25 0.285 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="30" velocity="0.8"/>
  </joint>
  <link name="rear_right_flipper">
    <visual><origin xyz="-0.1429 0 -0.0245" rpy="0 -0.1698 0"/><geometry><box size="0.290 0.05 0.129"/></geometry><material name="black"/></visual>
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.1165" length="0.05"/></geometry><material name="black"/></visual>
    <visual><origin xyz="-0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0675" length="0.05"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.089" length="0.05"/></geometry></collision>
    <collision><origin xyz="-0.2858 0 -0.0490" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
    <inertial><origin xyz="-0.1429 0 -0.0245"/><mass value="1.2"/><inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0095" iyz="0" izz="0.0090"/></inertial>
  </link>
  <joint name="rear_right_flipper_joint" type="revolute">
    <parent link="base_link"/><child link="rear_right_flipper"/>
    <origin xyz="-0.25 -0.285 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="30" velocity="0.8"/>
  </joint>
</robot>
