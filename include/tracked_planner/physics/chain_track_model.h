#pragma once

#include <memory>
#include <vector>

#include "tracked_planner/physics/loop_projection.h"
#include "tracked_planner/physics/planar_joint.h"
#include "tracked_planner/physics/track_path.h"
#include "tracked_planner/physics/vehicle_model.h"

namespace tracked_planner::physics {

/// @brief The faithful model: per track a side frame carrying the wheels on hinges and a closed
/// chain of identical grousered elements (plate box + grouser box) joined by hinges, each held
/// on the track plane by a PlanarJoint. Idlers sit on tensioners that keep the chain
/// pretensioned: a spring (hinge2 suspension) or, with tensioner_stiffness 0, a constant force
/// along a slider with stops. The sprocket's hinge motor (velocity target from the
/// commanded speed, torque limited) drives the chain through wheel-element friction contacts.
/// Each flipper is a body on its servoed hinge carrying a loop of the same kind: its big wheel
/// on the main axle is its sprocket (driven at its side's track speed), its tip wheel its
/// tensioned idler.
class ChainTrackModel : public VehicleModel {
 public:
  /// @brief Builds all bodies and joints in `world` in the rest configuration.
  ChainTrackModel(OdeWorld& world, OctreeTerrain& terrain, const VehicleParams& params);

  void prepareStep() override;
  double achievedTrackSpeed(int side) const override;
  void planarErrors(double* offset, double* angle) const override;
  double maxHingeError() const override;
  bool isWheel(dBodyID body) const override;
  void finishStep() override;
  void endStep() override;
  size_t solverStateSize() const override;
  void saveSolverState(double* out) const override;
  void restoreSolverState(const double* in) override;
  void clearSolverState() override;

  /// @brief Sprocket radius that converts the main track speed to sprocket rate (m).
  double driveRadius() const { return pairs_.front().loop[0].drive_radius; }
  /// @brief Main chain pitch (hinge-to-hinge distance) after closing the loop (m).
  double pitch() const { return pairs_.front().loop[0].pitch; }
  /// @brief Planar joints of every loop.
  const std::vector<std::unique_ptr<PlanarJoint>>& planarJoints() const { return planar_; }
  /// @brief Element bodies of one main track in chain order.
  const std::vector<dBodyID>& elements(int side) const { return pairs_.front().loop[side].links; }
  /// @brief Force in the tensioner spring of loop `loop` (0 left main, 1 right main, then the
  /// flippers in index order) after the last step (N, positive when it pushes the idler out).
  double tensionerForce(int loop) const;
  /// @brief Travel of loop `loop`'s idler from its built position along the tensioner axis (m,
  /// positive outward: the chain got longer or sank into the wheels).
  double tensionerTravel(int loop) const;
  /// @brief How far inside its built position an idler's inner stop is (m): a chain of the
  /// built length leaves its idler floating, the pretension carried by the links (a stop at
  /// the built position would share the load with them in any proportion).
  static constexpr double kInnerStopClearance = 0.003;
  /// @brief Every hinge anchor separation of one loop in chain order (m).
  std::vector<double> loopHingeGaps(int loop) const;
  /// @brief Sum of the hinge anchor separations of one loop (m).
  double loopHingeGapSum(int loop) const;
  /// @brief Largest hinge anchor separation of one loop (m; loops numbered as above).
  double loopHingeError(int loop) const;
  /// @brief Number of chain loops (2 main tracks plus one per flipper).
  int loopCount() const { return 2 * static_cast<int>(pairs_.size()); }
  /// @brief With world.chain_projection: the largest hinge gap and planar offset (m) the ODE
  /// solve left in the last step, before the projection closed them (0 without projection).
  double unprojectedHingeGap() const { return last_raw_hinge_; }
  double unprojectedPlanarOffset() const { return last_raw_planar_; }

 private:
  struct Wheel {
    dBodyID body;
    dGeomID geom;
    dJointID hinge;
    WheelRole role;
  };
  struct Element {
    dBodyID body;
    dGeomID plate;
    dGeomID grouser;
  };
  /// One wheel of a loop to build: base_link coordinates at rest, wheel radius, mass.
  struct WheelSpec {
    WheelRole role;
    double x, z, radius, mass;
  };
  /// Everything a loop is built from.
  struct LoopSpec {
    dBodyID carrier;
    int flipper = -1;              ///< the flipper carrying the loop, -1 for a main track
    Eigen::Vector3d carrier_rest;  ///< carrier origin at rest (base_link frame)
    double y;                      ///< the loop's plane at rest
    std::vector<WheelSpec> wheels;
    int element_count;
    double element_mass, width, tension, tensioner_stiffness, drive_torque;
  };
  struct Loop {
    int side = 0;
    dBodyID carrier = nullptr;
    std::vector<Wheel> wheels;
    std::vector<Element> chain;
    std::vector<dBodyID> links;
    std::vector<dJointID> hinges;  ///< link i to link i + 1
    dJointID sprocket = nullptr;
    dJointID tensioner = nullptr;
    dBodyID idler = nullptr;
    double tension = 0.0;  ///< constant force pushing the idler out (N; constant-force tensioner)
    double preload = 0.0;  ///< spring tensioner: its rest point outside the built idler (m)
    dJointFeedback tensioner_feedback{};
    Eigen::Vector3d tensioner_axis = Eigen::Vector3d::Zero();  ///< carrier frame
    double pitch = 0.0;
    double drive_radius = 0.0;
    double plane_y = 0.0;  ///< the loop's plane: y in the carrier frame
    double link_inv_mass = 0.0, link_inv_inertia = 0.0;  ///< inertia about the hinge axis
  };
  /// The left and right loops of one kind (main tracks, front or rear flippers).
  struct LoopPair {
    Loop loop[2];
  };
  /// A bilateral joint whose solve starts from the previous step's force (warm start): its
  /// accumulated force on body 1 at body 1's anchor and its constraint torque on body 1 normal
  /// to the hinge axis (the axis carries the motor and the backbend stop, one-sided rows the
  /// solve could not undo); body 2 gets the opposite at its anchor.
  struct WarmJoint {
    dJointID joint = nullptr;
    dBodyID body1 = nullptr, body2 = nullptr;
    dJointFeedback feedback{};
    double force[3] = {0.0, 0.0, 0.0};
    double torque[3] = {0.0, 0.0, 0.0};
    double arm[3] = {0.0, 0.0, 0.0};   ///< body 1's anchor from its origin at prepareStep()
    double axis[3] = {0.0, 0.0, 0.0};  ///< hinge axis at prepareStep()
    /// Link hinges keep only the force in the track plane: the planar joints hold the links'
    /// tilt and lateral place as well, and a warm start on such shared (redundant) rows drifts.
    bool in_plane = false;
  };
  static constexpr size_t kWarmDoubles = 6;
  /// @brief Applies the accumulated forces of every warm-started joint to its bodies.
  void applyWarmStart();
  /// @brief Pushes every tensioned idler out along its travel with the loop's pretension.
  void applyPretension();
  /// @brief The spring tensioners' inner stops (track.tensioner_inner_stop): a frictionless
  /// contact row pushing each idler that stands inside its built position back out.
  void addInnerStops();
  /// @brief How far `loop`'s idler stands out of its built position along its travel (m).
  static double travelOf(const Loop& loop);
  /// @brief Post-stabilisation (world.chain_projection) of every loop.
  void projectLoops();
  /// @brief Links of `loop` onto its plane with their hinges closed (`positions`), their
  /// velocities hinge- and plane-consistent (`velocities`), the carrier held.
  void projectLoop(const Loop& loop, bool positions, bool velocities);
  /// @brief Builds a left/right pair of loops; bodies side by side, joints interleaved.
  void buildPair(const LoopSpec spec[2]);
  /// @brief Bodies (wheels, elements) of one loop; returns its hinge points.
  std::vector<Eigen::Vector2d> buildLoopBodies(const LoopSpec& spec, Loop* loop);

  std::vector<LoopPair> pairs_;  ///< main tracks, then front and rear flippers
  std::vector<std::unique_ptr<PlanarJoint>> planar_;
  std::vector<WarmJoint> warm_;
  LoopProjection projection_;
  std::vector<LoopProjection::Link> projected_;   ///< scratch
  std::vector<Eigen::Vector3d> projected_rates_;  ///< scratch
  double raw_hinge_ = 0.0, raw_planar_ = 0.0;     ///< this step's, before projection
  double last_raw_hinge_ = 0.0, last_raw_planar_ = 0.0;
  ///< never reallocates: ODE points into the feedback
};

}  // namespace tracked_planner::physics
