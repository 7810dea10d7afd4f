# Parameters of the tracked_planner node (private namespace), loaded by launch/planner.launch
# with subst_value, read and validated in ros_layer::loadPlannerNodeParams: an unknown type or
# a bad value stops the node at start-up with a message naming the parameter.
map_frame: map               # frame of maps, goals and paths
robot_frame: base_link       # tf frame of the chassis; the start when a request gives none
tf_timeout: 0.5              # s to wait for a transform
tf_max_age: 2.0              # s a (non-static) robot pose may be old; 0 accepts any age
# Maps over these limits are refused (status invalid_input, logged) before they are allocated;
# planning continues on the previous map. The octree costs about 40 bytes per node, the
# terrain graph a dense grid over the occupied x/y bounding box (max_map_columns cells).
max_map_bytes: 268435456     # serialised octree in the message (256 MiB)
max_map_nodes: 20000000      # octree nodes (about 0.8 GB)
max_map_columns: 67108864    # x/y cells of the occupied bounding box (e.g. 400 x 400 m at 5 cm)
max_marker_motions: 50000    # expanded motions drawn (evenly subsampled beyond)
max_marker_vertices: 200000  # traversability vertices drawn (evenly subsampled beyond)
condition_map: true          # received maps are conditioned as sensor maps (docs/architecture.md, Map input)
playback_rate: 1.0           # the planned motion on ~planned_joint_states and ~planned_robot after each plan (1: real time, 0: none)
playback_step: 0.1           # s of plan time between played-back samples
use_goal_heading: false      # true: reach the goal pose's heading too (planner goal_yaw_tolerance_deg); an all-zero quaternion still means any heading
# Core settings files (defaults of every request).
robot_config: $(find tracked_planner)/config/robot.yaml
planner_config: $(find tracked_planner)/config/planner.yaml
traversability_config: $(find tracked_planner)/config/traversability.yaml
# Optional single-key overrides of planner_config:
# planner: kpiece
# controls_per_step: 8
# time_limit: 60.0
# goal_radius: 0.5
# seed: 1
# model: surface
# max_tree_states: 200000    # planning stops with its best partial result past this many states
