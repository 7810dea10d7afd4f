# Terrain heuristic (traversability graph, cost-to-go, lookup).
# Mirrors tracked_planner::traversability::TraversabilitySettings; every key is optional,
# unknown keys and out-of-range values are rejected. Lengths in metres, angles in degrees.
traversability:
  # Robot limits (hard): a 0.6 x 0.5 m tracked rescue UGV.
  max_slope_deg: 35.0        # steepest drivable terrain (normal tilt)
  max_step: 0.2              # highest step between neighbouring surface points
  min_clearance: 0.5         # free height the body needs above the contact surface
  footprint_length: 0.6
  footprint_width: 0.5       # half of it is the hard obstacle inflation
  min_support: 0.5           # fraction of the footprint disc that must carry surface
  min_obstacle_voxels: 2     # voxels in the body band that block (1 voxel: scan noise)

  # Surface extraction.
  unknown_is_free: true      # builtin worlds store occupied voxels only
  preferred_clearance: 0.8   # clearance cost vanishes above this

  # Normals (PCL plane fit) and classification.
  normal_radius: 0.4         # about the footprint's circumscribed radius (0.39 m)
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
  max_gap: 0.4               # longest scan hole an edge may bridge
  gap_weight: 0.5            # extra relative cost of bridging a hole

  # Lookup and goal.
  lookup_max_distance: 0.5   # h(p) is unknown farther than this from every vertex
  goal_snap_tolerance: 0.5
  start_snap_tolerance: 0.3  # the start goes onto the surface nearest its z within this
