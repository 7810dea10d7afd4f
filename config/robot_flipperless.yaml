# The flipper-less tracked robot (the second shipped robot) (mirrors physics::TrackParams / WorldSettings).
# Chassis and wheel geometry come from the URDF named here (path relative to this file).
urdf: ../urdf/tracked_robot_flipperless.urdf

track:
  element_count: 40          # chain elements per track
  element_length: 0.0        # plate length along the track (m); 0 = 95 % of the chain pitch
  element_thickness: 0.015   # plate thickness (m)
  grouser_height: 0.02       # grouser height above the plate (m)
  grouser_thickness: 0.008   # grouser length along the track (m)
  width: 0.12                # track width (m)
  element_mass: 0.6          # one element with its grouser (kg)
  track_body_mass: 2.0       # side frame carrying the wheels (kg)
  max_speed: 1.0             # motor speed limit (m/s)
  max_torque: 60.0           # sprocket motor torque limit (N m)
  max_acceleration: 2.0      # drive controller ramp of the track speed (m/s^2); 0 = none
  max_backbend: 0.15         # largest backward bend between two links (rad)
  tension: 600.0             # chain pretension from the idler's tensioner spring (N)
  tensioner_stiffness: 5.0e4 # tensioner spring (N/m)
  tensioner_damping: 500.0   # tensioner damping (N s/m)

# What the terrain graph plans with (mirrors RobotLimits): the limits the graph was tuned with,
# set here in full (its URDF's outer extent is 0.73 x 0.58 m, 0.39 m high).
limits:
  max_step: 0.2              # highest step between neighbouring surface points
  max_gap: 0.4               # longest edge over a hole (scan holes, gaps) the graph bridges
  max_slope_deg: 35.0        # steepest smooth terrain (normal tilt)
  max_stairs_slope_deg: 28.0 # steepest flight: 0.12 / 0.30 m stairs (fits <= 24 deg) yes,
                             # 0.17 / 0.28 m (fits 29-36 deg) no
  min_clearance: 0.5         # free height the body needs above the contact surface
  footprint_length: 0.6
  footprint_width: 0.5       # half of it is the hard obstacle inflation
  underbody_clearance: 0.0   # no underbody check: the graph's limits as tuned

world:
  step: 0.01                 # fixed step (s)
  iterations: 40             # QuickStep iterations (chain model)
  chain_substeps: 1          # ODE steps per step for the chain (2 closes its hinge gaps, 1.4x cost)
  surface_iterations: 20     # QuickStep iterations (surface model: one body, ~25 rows)
  erp: 0.2                   # joint error reduction (also the planar joint's correction)
  cfm: 1.0e-6                # constraint force mixing
  terrain_exposed_faces: true # chain model: keep exposed faces of pruned terrain leaves (rubble floor holes)
  terrain_fine_normals: true # contacts on pruned leaves take the normal of the finest cell under them
  gravity: -9.81
  surface_layer: 0.002       # tolerated penetration (m)
  max_correcting_vel: 2.0    # cap on penetration correction (m/s)
  max_contacts_per_geom: 4   # contacts kept per robot geom against the terrain
  settle_time: 1.0           # settling after placing the robot (s)
  deterministic: true        # seed every step: bitwise reproducible on any thread
  belt_slip: 3.5e-3          # surface model: longitudinal belt slip (m/s per N), matched to the chain
  materials:                 # mu along the track (fdir1), mu2 across
    track_terrain: {mu: 0.8, mu2: 0.6, soft_erp: 0.8, soft_cfm: 1.0e-5}
    wheel_track: {mu: 1.2, mu2: 1.2, soft_erp: 0.8, soft_cfm: 1.0e-6}
    sprocket_link: {mu: 3.0, mu2: 3.0, soft_erp: 0.8, soft_cfm: 1.0e-6}  # stands in for the teeth
    chassis_terrain: {mu: 0.5, mu2: 0.5, soft_erp: 0.2, soft_cfm: 1.0e-5}
    default: {mu: 0.6, mu2: 0.6, soft_erp: 0.2, soft_cfm: 1.0e-5}
