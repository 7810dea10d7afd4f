#pragma once

#include <string>

namespace tracked_planner::physics {

/// @brief Friction and softness of one material pair (ODE surface parameters).
struct ContactMaterial {
  double mu = 0.8;         ///< Coulomb friction along the first direction (along the track).
  double mu2 = 0.8;        ///< Friction along the second direction (across the track).
  double soft_erp = 0.2;   ///< Penetration correction per step (fraction).
  double soft_cfm = 1e-5;  ///< Contact softness (m/N, scaled by ODE per step).
  double slip1 = 0.0;      ///< Force-dependent slip along the first direction (m/s per N).
};

/// @brief ODE world parameters: fixed step, solver and contact materials.
struct WorldSettings {
  double step = 0.01;   ///< Fixed integration step (s).
  int iterations = 40;  ///< QuickStep iterations per step (chain model).
  /// QuickStep iterations per step for the surface model: its ~25 rows on one body converge in
  /// far fewer sweeps than the chain's ~1 100 (see bench/RESULTS.md).
  int surface_iterations = 20;
  /// ODE steps per `step` for the chain model (each of step / chain_substeps s, contacts and
  /// planar rows rebuilt every substep). 2 holds its hinges to 0.3 cm instead of 3 cm under
  /// reversals (the chain is no longer slack) for about 1.4-2x the chain's cost, but the drive
  /// radius and the surface model's belt_slip were calibrated on the slack chain at 1 (see
  /// docs/findings.md, "Chain replays of surface plans, and chain substeps").
  int chain_substeps = 1;
  /// Chain model: each step starts the solver from the previous step's hinge forces (applied
  /// as body forces, the solve adds the correction). QuickStep starts every row at zero, and
  /// 40 sweeps do not carry the tension round a light 40-link loop: it then runs slack.
  bool chain_warm_start = false;
  /// The chain model's solver: "quickstep" (ODE's) or "loop_blocks" (WorldStepper: every
  /// sweep solves each loop's hinges directly, so fewer substeps keep them closed).
  std::string chain_solver = "quickstep";
  double erp = 0.2;  ///< Global error reduction (joints, planar joint correction).
  /// Error reduction of the chain model's world instead of `erp` (0: `erp`). The light links'
  /// hinges open by what one step's unconverged solve leaves, and ERP is the part of it the
  /// next step takes back (see docs/architecture.md, chain model).
  double chain_erp = 0.0;
  /// Chain model post-stabilisation (LoopProjection): 0 off; 1 after each step every loop's
  /// links are projected back onto their track plane and their hinges closed (positions);
  /// 2 the velocities as well (no hinge-separating or out-of-plane link velocity left, the
  /// carrier taking the opposite impulse); 3 the velocities only (the positions left to the
  /// Baumgarte terms). Moving links that the ground holds every step undoes their friction
  /// (flat drift, turns and climbs worsen): see chain_projection_threshold.
  int chain_projection = 0;
  /// Project after every substep instead of once per step.
  bool chain_projection_every_substep = false;
  /// With chain_projection 1 or 2: a loop's link positions are projected only when its largest
  /// hinge gap or planar offset exceeds this (m; 0 = every step). Moving links that the ground
  /// holds undoes their friction, so projecting every step slows turns and stalls climbs.
  double chain_projection_threshold = 0.0;
  /// With chain_projection 2: a link's turn rate relative to its carrier is capped here first
  /// (rad/s, 0 = no cap). Wrapping the smallest wheel (0.04 m) at full speed (1 m/s) is
  /// 25 rad/s; contacts squeezing a 0.04 kg link flick it to hundreds.
  double chain_link_max_rate = 0.0;
  /// The chain model's terrain contacts keep exposed voxel faces of pruned leaves
  /// (OctreeTerrain::setKeepExposedFaces); off reproduces the former contacts, which let
  /// wheels and links fall through the rubble floor between the blocks. The surface model
  /// never keeps them: on scans the kept riser faces stall its belt.
  bool terrain_exposed_faces = true;
  /// Contacts on pruned terrain leaves take the normal of the finest cell under them
  /// (OctreeTerrain::setFineLeafNormals).
  bool terrain_fine_normals = false;
  double cfm = 1e-6;                ///< Global constraint force mixing.
  double gravity = -9.81;           ///< Gravity along world z (m/s^2).
  double surface_layer = 0.002;     ///< Allowed penetration before correction (m).
  double max_correcting_vel = 2.0;  ///< Cap on penetration correction velocity (m/s).
  int max_contacts_per_geom = 4;    ///< Contacts kept per robot geom against the terrain.
  double settle_time = 1.0;         ///< Time the robot settles after placeRobot (s).
  /// Serialise stepping across threads so ODE's global solver seed can be reset each step:
  /// required for bitwise determinism when several Simulation instances run in parallel.
  bool deterministic = true;
  /// Track grousers/elements (and the surface model's belt) against the terrain: anisotropic.
  ContactMaterial track_terrain{0.8, 0.6, 0.8, 1e-5};
  /// Wheels against the track elements (the sprocket drives the chain through it).
  ContactMaterial wheel_track{1.2, 1.2, 0.8, 1e-6};
  /// Sprocket against the links: stands in for the teeth. Unbounded friction (dInfinity) was
  /// tried and glued lifting links to the sprocket, stretching the chain in pivot turns.
  ContactMaterial sprocket_link{3.0, 3.0, 0.8, 1e-6};
  /// Chassis against the terrain.
  ContactMaterial chassis_terrain{0.5, 0.5, 0.2, 1e-5};
  /// Surface model: longitudinal force-dependent slip of the belt (m/s per N), calibrated so
  /// that its skid-steer turns match the chain model on flat ground (the chain's links and
  /// grousers slip under the turning moment; a rigid belt with motion contacts would not).
  double belt_slip = 3.5e-3;
  /// Everything else (e.g. wheel rims touching the terrain).
  ContactMaterial default_material{0.6, 0.6, 0.2, 1e-5};
};

/// @brief The settings for an ODE world stepping at step / substeps that keep the stiffness
/// and damping the ERP/CFM pairs mean at `step`.
///
/// ODE's ERP and CFM are per step: a spring k with damper c is ERP = h k / (h k + c),
/// CFM = 1 / (h k + c). Keeping the numbers at a smaller h would make every joint and contact
/// `substeps` times stiffer; this recomputes them from k and c for the global pair and every
/// material. `substeps` = 1 returns the settings unchanged.
WorldSettings substepSettings(const WorldSettings& settings, int substeps);

/// @brief Throws Error(kInvalidInput) naming the first bad value.
void validate(const WorldSettings& settings);

}  // namespace tracked_planner::physics
