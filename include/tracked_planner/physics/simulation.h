#pragma once

#include <memory>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Geometry>

#include "tracked_planner/physics/contact_force.h"
#include "tracked_planner/physics/health.h"
#include "tracked_planner/physics/vehicle_model.h"
#include "tracked_planner/physics/vehicle_params.h"
#include "tracked_planner/physics/world_settings.h"

namespace tracked_planner::physics {

class OdeWorld;
class OctreeTerrain;

/// @brief One ODE world, the terrain geom over a shared octree and one tracked vehicle.
///
/// Cheap enough to build one per planner thread (the octree is shared, never copied); used by
/// one thread at a time. Snapshots are flat arrays of snapshotSize() doubles:
/// [time, left command, right command, left and right drive setpoints (after the acceleration
/// ramp), then per body: position(3), quaternion w,x,y,z (4),
/// linear velocity(3), angular velocity(3), then the flipper servo targets (one per flipper;
/// the flippers' angles and rates are their bodies')]. restore() + step() is a pure function of the
/// snapshot and the control, bitwise, in this or any freshly built Simulation with the same
/// map, parameters, model and settings.
class Simulation {
 public:
  /// @brief Builds the world; throws Error(kInvalidInput) for bad parameters or a null map.
  Simulation(std::shared_ptr<const octomap::OcTree> map, const VehicleParams& vehicle,
             ModelType model, const WorldSettings& world = WorldSettings());
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// @brief Puts the robot with its ground contact point at (x, y, ground_z), heading `yaw`, its
  /// flippers at their targets, and lets it settle for WorldSettings::settle_time with the
  /// tracks stopped. A level pose that penetrates the terrain (higher ground under the
  /// footprint: a step's edge, a scan's bump) is raised in 1 cm steps, at most 0.2 m, until no
  /// geom penetrates more than 2 cm, and the robot drops from there while settling.
  ///
  /// Throws Error(kInvalidStart) if the pose is not finite, off the map, inside the terrain
  /// (deeper than that), or the robot finds no ground / becomes unstable while settling.
  void placeRobot(double x, double y, double ground_z, double yaw);

  /// @brief Doubles before the first body in a snapshot.
  static constexpr size_t kSnapshotHeader = 5;
  /// @brief Doubles per body in a snapshot.
  static constexpr size_t kSnapshotPerBody = 13;
  /// @brief Offset of the chassis position in a snapshot (the chassis is body 0; its
  /// quaternion w, x, y, z follows at +3).
  static constexpr size_t kSnapshotChassis = kSnapshotHeader;

  /// @brief Doubles per snapshot (fixed for the model).
  size_t snapshotSize() const;
  /// @brief Offset of the flipper servo targets [fl, fr, rl, rr] in a snapshot.
  size_t snapshotFlipperTargets() const;
  /// @brief The full state.
  std::vector<double> snapshot() const;
  /// @brief Writes the full state into `out` (snapshotSize() doubles).
  void snapshot(double* out) const;
  /// @brief Restores a state written by snapshot() (of this or an identical Simulation).
  void restore(const double* state);

  /// @brief Commands track speeds (m/s, + forward), clamped to the motor limit.
  void setTrackSpeeds(double left, double right);
  /// @brief Number of flippers (0 or 4), indexed [fl, fr, rl, rr].
  int flipperCount() const;
  /// @brief Sets the servo targets (rad) of the front pair and the rear pair (clamped to the
  /// joint limits; NaN keeps a target). No effect without flippers.
  void setFlipperTargets(double front, double rear);
  /// @brief Sets one flipper's servo target (rad; index as flipperTargets(), clamped to the
  /// joint limits). Throws Error(kInvalidInput) for an index out of range.
  void setFlipperTarget(int flipper, double target);
  /// @brief Servo targets [fl, fr, rl, rr] (rad).
  std::vector<double> flipperTargets() const;
  /// @brief Joint angles [fl, fr, rl, rr] (rad; 0 in line with the main track, + tip up).
  std::vector<double> flipperAngles() const;
  /// @brief Commanded (clamped) left and right speeds.
  Eigen::Vector2d trackSpeeds() const;
  /// @brief Track surface speeds achieved by the drive (m/s).
  Eigen::Vector2d achievedTrackSpeeds() const;
  /// @brief Advances one fixed step.
  void step();
  /// @brief Advances by whole steps covering `seconds`.
  void run(double seconds);
  /// @brief The fixed step (s).
  double stepTime() const;
  /// @brief Simulated time since construction, restored with snapshots (s).
  double time() const { return time_; }

  /// @brief Chassis (base_link) pose in the map frame.
  Eigen::Isometry3d chassisPose() const;
  /// @brief Chassis linear velocity (world frame, m/s).
  Eigen::Vector3d chassisLinearVelocity() const;
  /// @brief Chassis angular velocity (world frame, rad/s).
  Eigen::Vector3d chassisAngularVelocity() const;
  /// @brief Validity signals of the current state.
  Health health(const HealthLimits& limits = HealthLimits()) const;
  /// @brief True if the chassis or a wheel centre lies inside an occupied voxel.
  bool robotInsideTerrain() const;
  /// @brief Number of track links whose origin lies inside an occupied voxel (a link pressed
  /// more than half its plate plus grouser into the ground).
  int linksInsideTerrain() const;

  /// @brief The model type.
  ModelType model() const { return model_type_; }
  /// @brief Vehicle parameters in use.
  const VehicleParams& vehicle() const { return vehicle_; }
  /// @brief World settings in use.
  const WorldSettings& settings() const { return settings_; }
  /// @brief The vehicle (for inspection and tests).
  const VehicleModel& vehicleModel() const { return *vehicle_model_; }
  /// @brief The terrain geom (statistics).
  const OctreeTerrain& terrain() const { return *terrain_; }
  /// @brief ODE steps per step(): chain_substeps for the chain model, 1 for the surface model.
  int substeps() const { return substeps_; }
  /// @brief Contacts (terrain and wheel-chain) used by the last step.
  int lastStepContacts() const;
  /// @brief Records the solved force of every contact from now on (off by default; the motion
  /// stays bitwise the same).
  void setRecordContactForces(bool on);
  /// @brief The contacts of every ODE step (each chain substep) since the last clear.
  const std::vector<ContactForce>& contactForces() const;
  /// @brief Forgets the recorded contacts.
  void clearContactForces();

 private:
  void setBaseline(const Eigen::Isometry3d& base);

  VehicleParams vehicle_;
  WorldSettings settings_;
  ModelType model_type_;
  std::unique_ptr<OdeWorld> world_;
  std::unique_ptr<OctreeTerrain> terrain_;
  std::unique_ptr<VehicleModel> vehicle_model_;
  double time_ = 0.0;
  int substeps_ = 1;                   ///< ODE steps per step() (chain_substeps for the chain)
  bool step_chassis_contact_ = false;  ///< chassis contact in any substep of the last step
  bool step_wheel_contact_ = false;    ///< wheel contact in any substep of the last step
};

}  // namespace tracked_planner::physics
