# Terrain heuristic (traversability graph, cost-to-go, lookup).
# Mirrors tracked_planner::traversability::TraversabilitySettings but for its robot limits;
# every key is optional, unknown keys and out-of-range values are rejected. Lengths in metres,
# angles in degrees.
traversability:
  # The robot limits (max_slope_deg, max_stairs_slope_deg, max_step, min_clearance,
  # footprint_length, footprint_width) are the robot's: `limits:` in the robot YAML and its
  # URDF. Setting one here is an error.
  min_support: 0.5           # fraction of the footprint disc that must carry surface
  min_obstacle_voxels: 2     # voxels in the body band that block (1 voxel: scan noise)
  heading_footprint: true    # edges also need the footprint rectangle along them free
                             # (real-scan agreement 733 -> 749 of 800, plans as fast: findings)
  heading_obstacle_voxels: 1 # voxels in a heading's rectangle that block that heading
  track_support: true        # and both tracks ground behind and ahead of the centre
                             # (both: agreement 749 -> 771 of 800, findings)

  # Surface extraction.
  unknown_is_free: true      # builtin worlds store occupied voxels only
  preferred_clearance: 0.8   # clearance cost vanishes above this

  # Normals (PCL plane fit) and classification.
  normal_radius: 0.4         # about the flipper-less footprint's circumscribed radius (0.39 m)
  min_normal_neighbours: 4
  flat_slope_deg: 10.0
  step_edge_height: 0.08     # raised to 1.5 voxels on coarse maps
  max_roughness: 0.1         # plane residual at which the roughness cost saturates

  # Per-point cost = 1 + sum of weighted terms in [0, 1].
  slope_weight: 1.0
  roughness_weight: 1.0
  step_weight: 1.0
  clearance_weight: 0.5
  proximity_weight: 0.5

  # Graph: horizontal neighbour radius in voxels (2.3 -> 16-connected).
  edge_radius_voxels: 2.3
  gap_weight: 0.5            # extra relative cost of bridging a hole

  # Lookup and goal.
  lookup_max_distance: 0.5   # h(p) is unknown farther than this from every vertex
  goal_snap_tolerance: 0.5
  start_snap_tolerance: 0.3  # the start goes onto the surface nearest its z within this
