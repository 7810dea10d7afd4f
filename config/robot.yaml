# The default robot: a rescue UGV of the Absolem class with four flippers (mirrors
# physics::TrackParams / FlipperDrive / WorldSettings). Chassis, wheel and flipper geometry come
# from the URDF named here (path relative to this file).
urdf: ../urdf/tracked_robot.urdf

track:
  element_count: 40          # chain elements per main track
  element_length: 0.0        # plate length along the track (m); 0 = 95 % of the chain pitch
  element_thickness: 0.015   # plate thickness (m)
  grouser_height: 0.02       # grouser height above the plate (m)
  grouser_thickness: 0.008   # grouser length along the track (m)
  width: 0.097               # track width (m)
  element_mass: 0.08         # one element with its grouser (kg)
  track_body_mass: 1.0       # side frame carrying the wheels (kg)
  max_speed: 1.0             # motor speed limit (m/s)
  max_torque: 60.0           # sprocket motor torque limit (N m)
  max_acceleration: 2.0      # drive controller ramp of the track speed (m/s^2); 0 = none
  max_backbend: 0.15         # largest backward bend between two links (rad)
  tension: 350.0             # chain pretension: the idler's tensioner force at its built position (N)
  tensioner_stiffness: 1.0e4 # tensioner spring (N/m); 0 = constant-force tensioner (docs/findings.md)
  tensioner_damping: 500.0   # tensioner damping (N s/m)
  tensioner_travel: 0.05     # constant-force tensioner only: idler travel out of its built position (m)
  tensioner_inner_stop: true # spring tensioner: stop the idler at its built position (ground loads push it in)
  wheel_clearance: -2.0e-3   # chain: wheel contact cylinder inside the wrapped plates (m); -surface_layer seats them on the pitch line

flippers:
  element_count: 24          # chain elements per flipper track
  element_mass: 0.04         # one element with its grouser (kg)
  tension: 200.0             # flipper chain pretension: the tip wheel's tensioner force (N)
  tensioner_stiffness: 3.0e3  # flipper tensioner spring (N/m); negative: the track's
  max_torque: 30.0           # servo torque limit (N m)
  max_speed: 0.8             # servo speed limit (rad/s)
  servo_gain: 8.0            # servo speed command per radian of error (1/s)
  default_front: 0.6         # front pair's target until commanded (rad, + raises the tip)
  default_rear: 0.3          # rear pair's target until commanded (rad)

# What the terrain graph plans with (mirrors RobotLimits). Footprint and clearance come from
# the URDF with the flippers at their default posture (1.20 x 0.62 m, 0.32 m high), and so do
# the chassis underside (underbody_clearance 0.104 m above the grouser tips, underbody_length
# x underbody_width 0.46 x 0.28 m, underbody_radius 0.269 m); set footprint_length,
# footprint_width, min_clearance or the underbody_* keys here only to override them
# (underbody_clearance 0: no underbody check; underbody_radius alone: a disc at every heading).
# The rest is what the robot can do, from its surface-model climbs
# (test/unit/physics/flipper_climbing_test):
limits:
  max_step: 0.25             # climbs a 0.25 m step head-on, not a 0.5 m one
  max_gap: 0.55              # longest edge over a gap: crosses 0.5 m with the flippers out
                             # (0.6 m only with them raised), at 0.05 m voxels an edge of 0.55
  max_slope_deg: 40.0        # ramp 30 deg yes, 45 no; the 31 deg flight's fitted tilt reaches 36
  max_stairs_slope_deg: 40.0 # 0.17 / 0.28 m stairs (31 deg) up and down

world:
  step: 0.01                 # fixed step (s)
  iterations: 20             # solver sweeps per substep (chain model)
  chain_solver: loop_blocks  # every sweep solves each loop's hinges directly (2x real time); quickstep: ODE's
  chain_substeps: 4          # solver steps per step for the chain: hinge stiffness grows as 1/substep^2
  chain_erp: 0.95            # the chain world's ERP at the full step (0.83 per substep after rescaling)
  chain_projection: 2        # chain loops projected after each step: 0 off, 1 positions, 2 and velocities, 3 velocities only
  chain_projection_threshold: 0.0025 # positions only of loops opened past this (m): moving links the ground
                             # holds every step undoes their friction (docs/findings.md)
  chain_link_max_rate: 0.0   # with chain_projection 2: cap on a link's turn rate relative to its carrier (rad/s, 0 none)
  surface_iterations: 20     # QuickStep iterations (surface model)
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
  belt_slip: 1.5e-3          # surface model: longitudinal belt slip (m/s per N), matched to the chain's arcs
  materials:                 # mu along the track (fdir1), mu2 across
    track_terrain: {mu: 0.8, mu2: 0.6, soft_erp: 0.8, soft_cfm: 1.0e-5}
    wheel_track: {mu: 0.0, mu2: 0.0, soft_erp: 0.8, soft_cfm: 1.0e-6}  # free wheels roll: no sliding friction
    sprocket_link: {mu: 3.0, mu2: 3.0, soft_erp: 0.8, soft_cfm: 1.0e-6}  # stands in for the teeth
    chassis_terrain: {mu: 0.5, mu2: 0.5, soft_erp: 0.2, soft_cfm: 1.0e-5}
    default: {mu: 0.6, mu2: 0.6, soft_erp: 0.2, soft_cfm: 1.0e-5}
