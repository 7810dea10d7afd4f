#pragma once

#include <vector>

#include "tracked_planner/physics/track_path.h"
#include "tracked_planner/physics/vehicle_model.h"

namespace tracked_planner::physics {

/// @brief The fast model: the same chassis; each track is one rigid belt shaped like its
/// envelope (a cylinder per hull wheel, a box per straight run) whose contacts with the terrain
/// move at the track speed (ODE contact motion along the belt direction, dContactMotion1 with
/// dContactFDir1), so traction is limited by friction only. The belts are rigidly fixed to the
/// chassis, so their geoms sit on the chassis body (with the tracks' mass lumped into it)
/// rather than on two bodies held by fixed joints: the same rigid body without the joints'
/// solver rows.
class SurfaceTrackModel : public VehicleModel {
 public:
  /// @brief Builds the chassis with both belts' geoms in the rest configuration.
  SurfaceTrackModel(OdeWorld& world, OctreeTerrain& terrain, const VehicleParams& params);

  void prepareStep() override;
  double achievedTrackSpeed(int side) const override { return setpoint_[side]; }

 private:
  TrackPath path_;
  std::vector<dGeomID> belt_geoms_[2];
  /// One belt contact standing for `copies` coincident ones.
  struct MergedContact {
    dContactGeom geom;
    int copies;
  };
  std::vector<MergedContact> merged_;  // this step's contacts of one belt (scratch)
};

}  // namespace tracked_planner::physics
