<?xml version="1.0"?>
<!-- Tracked rescue UGV: 0.40 m chassis, two 0.73 m tracks (0.12 m wide) 0.46 m apart.
     The physics reads base_link's box and the wheel joints/cylinders; the chain itself is
     built from config/robot_flipperless.yaml. Wheels of one track share one radius. The
     *_track links are visual only (the belts, for rviz). -->
<robot name="tracked_robot">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <link name="base_link">
    <visual><origin xyz="0 0 0.03"/><geometry><box size="0.40 0.32 0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.03"/><geometry><box size="0.40 0.32 0.12"/></geometry></collision>
    <inertial><mass value="25.0"/><inertia ixx="0.243" ixy="0" ixz="0" iyy="0.363" iyz="0" izz="0.547"/></inertial>
  </link>
  <!-- Visual only: the left belt (outer radius 0.092 m around each wheel, 12 mm thick runs
       along the outer tangents); no collision, no inertia, so the physics ignores it. -->
  <link name="left_track">
    <visual><origin xyz="-0.22 0 -0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.092" length="0.12"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.05 0 -0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.092" length="0.12"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.28 0 0.10" rpy="1.5708 0 0"/><geometry><cylinder radius="0.092" length="0.12"/></geometry><material name="black"/></visual>
    <visual><origin xyz="-0.085 0 -0.146"/><geometry><box size="0.270 0.12 0.012"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.2141 0 -0.0506" rpy="0 -0.6078 0"/><geometry><box size="0.2802 0.12 0.012"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.0038 0 0.1019" rpy="0 2.8319 0"/><geometry><box size="0.5250 0.12 0.012"/></geometry><material name="black"/></visual>
  </link>
  <joint name="left_track_joint" type="fixed">
    <parent link="base_link"/><child link="left_track"/><origin xyz="0 0.23 0"/>
  </joint>
  <!-- Visual only: the right belt (outer radius 0.092 m around each wheel, 12 mm thick runs
       along the outer tangents); no collision, no inertia, so the physics ignores it. -->
  <link name="right_track">
    <visual><origin xyz="-0.22 0 -0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.092" length="0.12"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.05 0 -0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.092" length="0.12"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.28 0 0.10" rpy="1.5708 0 0"/><geometry><cylinder radius="0.092" length="0.12"/></geometry><material name="black"/></visual>
    <visual><origin xyz="-0.085 0 -0.146"/><geometry><box size="0.270 0.12 0.012"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.2141 0 -0.0506" rpy="0 -0.6078 0"/><geometry><box size="0.2802 0.12 0.012"/></geometry><material name="black"/></visual>
    <visual><origin xyz="0.0038 0 0.1019" rpy="0 2.8319 0"/><geometry><box size="0.5250 0.12 0.012"/></geometry><material name="black"/></visual>
  </link>
  <joint name="right_track_joint" type="fixed">
    <parent link="base_link"/><child link="right_track"/><origin xyz="0 -0.23 0"/>
  </joint>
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
