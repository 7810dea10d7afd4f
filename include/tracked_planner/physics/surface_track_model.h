#pragma once

#include <vector>

#include "tracked_planner/physics/track_path.h"
#include "tracked_planner/physics/vehicle_model.h"

namespace tracked_planner::physics {

/// @brief The fast model: the same chassis; each track is one rigid belt shaped like its
/// envelope (a cylinder per hull wheel, a box per straight run) whose contacts with the terrain
/// move at the track speed (ODE contact motion along the belt direction, dContactMotion1 with
/// dContactFDir1), so traction is limited by friction only. The main belts are rigidly fixed to
/// the chassis, so their geoms sit on the chassis body (with the tracks' mass lumped into it)
/// rather than on two bodies held by fixed joints: the same rigid body without the joints'
/// solver rows. Each flipper is a body on its servoed hinge carrying its own tapering belt,
/// which runs at its side's track speed.
class SurfaceTrackModel : public VehicleModel {
 public:
  /// @brief Builds the chassis with both belts' geoms (and the flippers) at rest.
  SurfaceTrackModel(OdeWorld& world, OctreeTerrain& terrain, const VehicleParams& params);

  void prepareStep() override;
  double achievedTrackSpeed(int side) const override { return setpoint_[side]; }

 private:
  /// One belt: its loop in the carrier's (x, z) frame and its geoms on the carrier.
  struct Belt {
    dBodyID body;
    int side;
    TrackPath path;
    std::vector<dGeomID> geoms;
  };
  /// @brief Adds the geoms of a belt `width` wide around `centres` (carrier frame, pitch radii
  /// `radii`), its plane at `y`.
  void addBelt(dBodyID body, int side, double y, double width,
               const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& radii);
  /// @brief This step's terrain contacts of one belt, merged and moving at its track speed.
  void beltContacts(const Belt& belt, const ContactMaterial& material);

  std::vector<Belt> belts_;  ///< left main, right main, then the flippers in index order
  /// One belt contact standing for `copies` coincident ones.
  struct MergedContact {
    dContactGeom geom;
    int copies;
  };
  std::vector<MergedContact> merged_;  // this step's contacts of one belt (scratch)
};

}  // namespace tracked_planner::physics
