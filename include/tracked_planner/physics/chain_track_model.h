#pragma once

#include <memory>
#include <vector>

#include "tracked_planner/physics/planar_joint.h"
#include "tracked_planner/physics/track_path.h"
#include "tracked_planner/physics/vehicle_model.h"

namespace tracked_planner::physics {

/// @brief The faithful model: per track a side frame carrying the wheels on hinges and a closed
/// chain of identical grousered elements (plate box + grouser box) joined by hinges, each held
/// on the track plane by a PlanarJoint. Idlers sit on spring tensioners (hinge2 suspension)
/// that keep the chain pretensioned. The sprocket's hinge motor (velocity target from the
/// commanded speed, torque limited) drives the chain through wheel-element friction contacts.
class ChainTrackModel : public VehicleModel {
 public:
  /// @brief Builds all bodies and joints in `world` in the rest configuration.
  ChainTrackModel(OdeWorld& world, OctreeTerrain& terrain, const VehicleParams& params);

  void prepareStep() override;
  double achievedTrackSpeed(int side) const override;
  void planarErrors(double* offset, double* angle) const override;
  double maxHingeError() const override;
  bool isWheel(dBodyID body) const override;

  /// @brief Sprocket radius that converts track speed to sprocket rate (m).
  double driveRadius() const { return drive_radius_; }
  /// @brief Chain pitch (hinge-to-hinge distance) after closing the loop (m).
  double pitch() const { return pitch_; }
  /// @brief Planar joints of both tracks (left first).
  const std::vector<std::unique_ptr<PlanarJoint>>& planarJoints() const { return planar_; }
  /// @brief Element bodies of one side in chain order.
  const std::vector<dBodyID>& elements(int side) const { return elements_[side]; }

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

  double pitch_ = 0.0;
  double drive_radius_ = 0.0;
  OctreeTerrain::NormalMode grouser_mode_ = OctreeTerrain::NormalMode::kSurface;
  OctreeTerrain::NormalMode plate_mode_ =
      OctreeTerrain::NormalMode::kKeepRobotFaces;  ///< Wheel contact radius: track speed = sprocket
                                                   ///< rate x this.
  std::vector<Wheel> wheels_[2];
  std::vector<Element> chain_[2];
  std::vector<dBodyID> elements_[2];
  std::vector<dJointID> hinges_;
  std::vector<dJointID> tensioners_;
  std::vector<std::unique_ptr<PlanarJoint>> planar_;
  dJointID sprocket_[2] = {nullptr, nullptr};
};

}  // namespace tracked_planner::physics
