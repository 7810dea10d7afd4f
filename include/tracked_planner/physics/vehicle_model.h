#pragma once

#include <string>
#include <vector>

#include <ode/ode.h>
#include <Eigen/Geometry>

#include "tracked_planner/physics/health.h"
#include "tracked_planner/physics/octree_terrain.h"
#include "tracked_planner/physics/ode_body.h"
#include "tracked_planner/physics/ode_world.h"
#include "tracked_planner/physics/vehicle_params.h"

namespace tracked_planner::physics {

/// @brief Which track model a Simulation runs.
enum class ModelType { kChain, kSurface };

/// @brief "chain" or "surface".
std::string toString(ModelType model);
/// @brief Parses "chain" / "surface"; throws Error(kInvalidInput) otherwise.
ModelType modelTypeFromString(const std::string& word);

/// @brief A tracked vehicle built into an OdeWorld: bodies, joints, its contacts per step.
///
/// Bodies are created once in a rest configuration around base_link at the origin; placing the
/// robot moves all of them rigidly. bodies() is the fixed order used by snapshots.
class VehicleModel {
 public:
  virtual ~VehicleModel() = default;
  VehicleModel(const VehicleModel&) = delete;
  VehicleModel& operator=(const VehicleModel&) = delete;

  /// @brief Stores the commanded track speeds (m/s, already clamped); applied in prepareStep().
  void setTrackSpeeds(double left, double right) {
    speed_[0] = left;
    speed_[1] = right;
  }
  /// @brief Commanded left (0) / right (1) track speed.
  double trackSpeed(int side) const { return speed_[side]; }
  /// @brief Drive setpoint (the command after the acceleration ramp) of one side.
  double setpoint(int side) const { return setpoint_[side]; }
  /// @brief Restores the drive setpoints (snapshot state).
  void setSetpoints(double left, double right) {
    setpoint_[0] = left;
    setpoint_[1] = right;
  }
  /// @brief Number of flippers (0 or 4), indexed [fl, fr, rl, rr].
  int flipperCount() const { return static_cast<int>(flippers_.size()); }
  /// @brief Sets a flipper's servo target (rad), clamped to 0.005 rad inside its joint limits;
  /// NaN keeps it.
  void setFlipperTarget(int index, double angle);
  /// @brief A flipper's servo target (rad).
  double flipperTarget(int index) const { return flippers_[index].target; }
  /// @brief A flipper's joint angle (rad, the convention of FlipperParams).
  double flipperAngle(int index) const;
  /// @brief Torque the servo and the joint stops applied about the flipper axis in the last
  /// step (N m).
  double flipperTorque(int index) const;
  /// @brief The joint limits of a flipper (rad).
  const FlipperParams& flipperParams(int index) const { return *flippers_[index].params; }
  /// @brief A flipper's body (its frame, carrying its wheels or belt).
  dBodyID flipperBody(int index) const { return flippers_[index].body; }

  /// @brief Collides, creates this step's contacts and constraint rows, sets motors.
  virtual void prepareStep() = 0;
  /// @brief Called after each ODE step (substep) that prepareStep() prepared.
  virtual void finishStep() {}
  /// @brief Called once per step, after its last substep's finishStep().
  virtual void endStep() {}
  /// @brief Doubles of solver state (warm-start forces) that snapshots carry after the bodies.
  virtual size_t solverStateSize() const { return 0; }
  /// @brief Writes solverStateSize() doubles.
  virtual void saveSolverState(double*) const {}
  /// @brief Reads what saveSolverState() wrote.
  virtual void restoreSolverState(const double*) {}
  /// @brief Forgets the solver state (the bodies were moved by hand).
  virtual void clearSolverState() {}
  /// @brief Track surface speed actually achieved (m/s) for side 0 (left) / 1 (right).
  virtual double achievedTrackSpeed(int side) const = 0;
  /// @brief Largest planar-joint offset (m) and tilt (rad); 0 for models without elements.
  virtual void planarErrors(double* offset, double* angle) const {
    *offset = 0.0;
    *angle = 0.0;
  }
  /// @brief Largest hinge anchor separation (m).
  virtual double maxHingeError() const { return 0.0; }
  /// @brief Bodies whose spin is unbounded by design (wheels), excluded from angular limits.
  virtual bool isWheel(dBodyID) const { return false; }

  /// @brief The chassis body.
  dBodyID chassis() const { return chassis_; }
  /// @brief Every body in snapshot order.
  const std::vector<dBodyID>& bodies() const { return bodies_; }
  /// @brief For every body (same order), the flipper it belongs to, or -1.
  const std::vector<int>& flipperOfBody() const { return flipper_of_body_; }
  /// @brief Rigid motion of a flipper's bodies (base_link frame) from angle 0 to `angle`.
  Eigen::Isometry3d flipperMotion(int index, double angle) const;
  /// @brief Rest pose of every body relative to base_link (same order as bodies()).
  const std::vector<Eigen::Isometry3d>& restPoses() const { return rest_; }
  /// @brief Every collision geom of the robot (for start-pose checks).
  const std::vector<dGeomID>& geoms() const { return geoms_; }
  /// @brief Contact flags of the last prepareStep().
  bool chassisContact() const { return chassis_contact_; }
  bool wheelContact() const { return wheel_contact_; }

 protected:
  VehicleModel(OdeWorld& world, OctreeTerrain& terrain, const VehicleParams& params);

  /// @brief Creates a body at `pose` (base_link frame = world at build time) with mass `m`.
  dBodyID addBody(const Eigen::Isometry3d& pose, const dMass& m);
  /// @brief Adds a box geom to `body` with an offset in the body frame.
  dGeomID addBox(dBodyID body, const Eigen::Vector3d& size, const Eigen::Vector3d& offset);
  /// @brief Adds a cylinder geom (axis = body z).
  dGeomID addCylinder(dBodyID body, double radius, double length);
  /// @brief Builds the chassis box and both track side frames.
  ///
  /// With `merge_frames` the side frames are the chassis body itself (their mass lumped in):
  /// a separate light frame held by a fixed joint is the softest spot of a PGS solve, it sagged
  /// 2 cm under the robot's weight. Otherwise each frame is its own body fixed to the chassis.
  void buildChassisAndFrames(double frame_mass, bool merge_frames);
  /// @brief Builds the four flipper bodies (each `mass_of(params)` kg, origin midway between
  /// axle and tip) on hinges to the chassis at angle 0, with their servos and joint stops.
  /// Call after buildChassisAndFrames().
  template <typename MassOf>
  void buildFlippers(MassOf mass_of) {
    flippers_.reserve(params_.flipperCount());  // ODE points into their feedback structs
    for (int index = 0; index < params_.flipperCount(); ++index)
      addFlipper(index, mass_of(params_.flippers[index / 2]));
  }
  /// @brief Sets the servos' speed targets from the angle errors; call in prepareStep().
  void driveFlippers();
  /// @brief Rest pose (base_link frame) of a flipper's body.
  const Eigen::Isometry3d& flipperRest(int index) const { return flippers_[index].rest; }
  /// @brief Contacts of `geom` against the terrain into contact_buffer_ (g1 = geom, normal
  /// pointing into the robot geom); returns the count.
  int terrainContacts(dGeomID geom);
  /// @brief Adds contact_buffer_[0, count) between `body` and the terrain with friction
  /// direction `axis_world` projected into each contact plane (isotropic if null), surface
  /// motion `motion` along it.
  void addTerrainContacts(int count, dBodyID body, const ContactMaterial& material,
                          const Eigen::Vector3d* axis_world, double motion = 0.0);

  OdeWorld& world_;
  OctreeTerrain& terrain_;
  VehicleParams params_;
  dBodyID chassis_ = nullptr;
  dGeomID chassis_geom_ = nullptr;
  /// Track side frames (left, right); may both be the chassis body (see buildChassisAndFrames).
  dBodyID frame_[2] = {nullptr, nullptr};
  std::vector<dBodyID> bodies_;
  std::vector<Eigen::Isometry3d> rest_;
  std::vector<int> flipper_of_body_;
  int building_flipper_ = -1;  ///< addBody() marks new bodies as this flipper's
  std::vector<dGeomID> geoms_;
  /// @brief Moves the drive setpoints towards the commands by at most max_acceleration * dt.
  void rampSetpoints();

  struct Flipper {
    dBodyID body = nullptr;
    dJointID hinge = nullptr;
    dJointFeedback feedback{};
    const FlipperParams* params = nullptr;
    double target = 0.0;
    Eigen::Isometry3d rest = Eigen::Isometry3d::Identity();
  };
  void addFlipper(int index, double mass);
  std::vector<Flipper> flippers_;

  double speed_[2] = {0.0, 0.0};
  double setpoint_[2] = {0.0, 0.0};
  bool chassis_contact_ = false;
  bool wheel_contact_ = false;
  std::vector<dContactGeom> contact_buffer_;
};

/// @brief Side sign: +1 for the left track (y > 0), -1 for the right.
inline double sideSign(int side) {
  return side == 0 ? 1.0 : -1.0;
}

}  // namespace tracked_planner::physics
