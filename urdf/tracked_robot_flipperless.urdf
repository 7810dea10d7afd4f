<?xml version="1.0"?>
<!-- Tracked rescue UGV: 0.40 m chassis, two 0.73 m tracks (0.12 m wide) 0.46 m apart.
     The physics reads base_link's box and the wheel joints/cylinders; the chain itself is
     built from config/robot_flipperless.yaml. Wheels of one track share one radius. -->
<robot name="tracked_robot">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <link name="base_link">
    <visual><origin xyz="0 0 0.03"/><geometry><box size="0.40 0.32 0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.03"/><geometry><box size="0.40 0.32 0.12"/></geometry></collision>
    <inertial><mass value="25.0"/><inertia ixx="0.243" ixy="0" ixz="0" iyy="0.363" iyz="0" izz="0.547"/></inertial>
  </link>
  <link name="left_sprocket">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
    <inertial><mass value="2.0"/><inertia ixx="0.00560" ixy="0" ixz="0" iyy="0.00640" iyz="0" izz="0.00560"/></inertial>
  </link>
  <joint name="left_sprocket_joint" type="continuous">
    <parent link="base_link"/><child link="left_sprocket"/>
    <origin xyz="-0.22 0.23 -0.06"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_road_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
    <inertial><mass value="1.5"/><inertia ixx="0.00420" ixy="0" ixz="0" iyy="0.00480" iyz="0" izz="0.00420"/></inertial>
  </link>
  <joint name="left_road_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="left_road_wheel"/>
    <origin xyz="0.05 0.23 -0.06"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_idler">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
    <inertial><mass value="1.5"/><inertia ixx="0.00420" ixy="0" ixz="0" iyy="0.00480" iyz="0" izz="0.00420"/></inertial>
  </link>
  <joint name="left_idler_joint" type="continuous">
    <parent link="base_link"/><child link="left_idler"/>
    <origin xyz="0.28 0.23 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_sprocket">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
    <inertial><mass value="2.0"/><inertia ixx="0.00560" ixy="0" ixz="0" iyy="0.00640" iyz="0" izz="0.00560"/></inertial>
  </link>
  <joint name="right_sprocket_joint" type="continuous">
    <parent link="base_link"/><child link="right_sprocket"/>
    <origin xyz="-0.22 -0.23 -0.06"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_road_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
    <inertial><mass value="1.5"/><inertia ixx="0.00420" ixy="0" ixz="0" iyy="0.00480" iyz="0" izz="0.00420"/></inertial>
  </link>
  <joint name="right_road_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="right_road_wheel"/>
    <origin xyz="0.05 -0.23 -0.06"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_idler">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry><material name="black"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
    <inertial><mass value="1.5"/><inertia ixx="0.00420" ixy="0" ixz="0" iyy="0.00480" iyz="0" izz="0.00420"/></inertial>
  </link>
  <joint name="right_idler_joint" type="continuous">
    <parent link="base_link"/><child link="right_idler"/>
    <origin xyz="0.28 -0.23 0.1"/><axis xyz="0 1 0"/>
  </joint>
</robot>
