#include "tracked_planner/physics/surface_track_model.h"

#include <algorithm>
#include <cmath>

namespace tracked_planner::physics {
namespace {

TrackPath pathOf(const VehicleParams& p) {
  std::vector<Eigen::Vector2d> centres;
  for (const WheelParams& w : p.wheels)
    centres.emplace_back(w.x, w.z);
  return TrackPath(centres, p.pitchRadius());
}

double beltMass(const VehicleParams& p) {
  double mass = p.track.track_body_mass + p.track.element_count * p.track.element_mass;
  for (const WheelParams& w : p.wheels)
    mass += w.mass;
  return mass;
}

// Two belt contacts closer than this with normals within ~8 degrees are one contact.
constexpr double kMergeDistance = 0.002;
constexpr double kMergeCos = 0.99;

}  // namespace

SurfaceTrackModel::SurfaceTrackModel(OdeWorld& world, OctreeTerrain& terrain,
                                     const VehicleParams& params)
    : VehicleModel(world, terrain, params), path_(pathOf(params)) {
  const VehicleParams& p = params_;
  // The belts are rigid with the chassis: their geoms sit on the chassis body itself. Two belt
  // bodies held by fixed joints were the same rigid body to within the solver's residual, and
  // their 12 joint rows were a quarter of the rows swept every step.
  buildChassisAndFrames(beltMass(p), true);
  // Outer belt surface: pitch line plus half a plate plus the grousers.
  const double outer = p.pitchRadius() + 0.5 * p.track.element_thickness + p.track.grouser_height;
  const std::vector<int>& hull = path_.hull();
  const Eigen::Matrix3d cyl_rot =
      Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int side = 0; side < 2; ++side) {
    const double y = sideSign(side) * p.track_y;
    for (size_t i = 0; i < hull.size(); ++i) {
      const WheelParams& w = p.wheels[hull[i]];
      dGeomID cyl = addCylinder(frame_[side], outer, p.track.width);
      dMatrix3 r;
      for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col)
          r[row * 4 + col] = cyl_rot(row, col);
        r[row * 4 + 3] = 0.0;
      }
      dGeomSetOffsetRotation(cyl, r);
      dGeomSetOffsetPosition(cyl, w.x, y, w.z);
      belt_geoms_[side].push_back(cyl);
      const WheelParams& next = p.wheels[hull[(i + 1) % hull.size()]];
      const Eigen::Vector2d a(w.x, w.z), b(next.x, next.z);
      const Eigen::Vector2d d = (b - a).normalized();
      const Eigen::Vector2d out(d.y(), -d.x());
      // Outer half of the run between the two axles (the belt's straight part).
      const Eigen::Vector2d c = 0.5 * (a + b) + 0.5 * outer * out;
      dGeomID box = addBox(frame_[side], Eigen::Vector3d((b - a).norm(), p.track.width, outer),
                           Eigen::Vector3d(c.x(), y, c.y()));
      const Eigen::Matrix3d box_rot =
          Eigen::AngleAxisd(-std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitY()).toRotationMatrix();
      for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col)
          r[row * 4 + col] = box_rot(row, col);
        r[row * 4 + 3] = 0.0;
      }
      dGeomSetOffsetRotation(box, r);
      belt_geoms_[side].push_back(box);
    }
  }
}

void SurfaceTrackModel::prepareStep() {
  const WorldSettings& ws = world_.settings();
  rampSetpoints();
  ContactMaterial belt = ws.track_terrain;
  belt.slip1 = ws.belt_slip;
  const int chassis_hits = terrainContacts(chassis_geom_);
  chassis_contact_ = chassis_hits > 0;
  addTerrainContacts(chassis_hits, chassis_, ws.chassis_terrain, nullptr);
  wheel_contact_ = false;
  for (int side = 0; side < 2; ++side) {
    // The belt is a union of overlapping geoms and a voxel edge is shared by two leaves, so
    // the same belt point often comes back twice (the box and the cylinder of one corner, or
    // two leaves). Coincident copies are merged into one contact standing for all of them:
    // k parallel rows with compliance c (soft CFM, slip) act as one row with c / k (the
    // friction bound mu * N adds up the same), so the solve is unchanged while the sweeps
    // have fewer rows (on flat ground a third of the belt contacts were copies).
    merged_.clear();
    for (dGeomID g : belt_geoms_[side]) {
      const int n = terrainContacts(g);
      for (int i = 0; i < n; ++i) {
        const dContactGeom& c = contact_buffer_[i];
        MergedContact* same = nullptr;
        for (MergedContact& k : merged_) {
          const double d2 = (c.pos[0] - k.geom.pos[0]) * (c.pos[0] - k.geom.pos[0]) +
                            (c.pos[1] - k.geom.pos[1]) * (c.pos[1] - k.geom.pos[1]) +
                            (c.pos[2] - k.geom.pos[2]) * (c.pos[2] - k.geom.pos[2]);
          const double agree = c.normal[0] * k.geom.normal[0] + c.normal[1] * k.geom.normal[1] +
                               c.normal[2] * k.geom.normal[2];
          if (d2 < kMergeDistance * kMergeDistance && agree > kMergeCos) {
            same = &k;
            break;
          }
        }
        if (same) {
          // The mean depth: k rows of compliance c with targets b_i solve as one row of c / k
          // with the mean target (their sum J v + (c / k) sum(lambda) = mean(b) is the same).
          same->geom.depth += (c.depth - same->geom.depth) / (same->copies + 1);
          ++same->copies;
        } else {
          merged_.push_back({c, 1});
        }
      }
    }
    const Eigen::Matrix3d r = bodyRotation(frame_[side]);
    const Eigen::Vector3d origin = bodyPosition(frame_[side]);
    for (const MergedContact& m : merged_) {
      const dContactGeom& c = m.geom;
      ContactMaterial material = belt;
      material.soft_cfm /= m.copies;
      material.slip1 /= m.copies;
      const Eigen::Vector3d local =
          r.transpose() * (Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]) - origin);
      const TrackPath::Sample s = path_.nearest(Eigen::Vector2d(local.x(), local.z()));
      // No slip of the belt: the body moves along the loop tangent at the track speed there.
      const Eigen::Vector3d tangent = r * Eigen::Vector3d(s.tangent.x(), 0.0, s.tangent.y());
      const Eigen::Vector3d normal(c.normal[0], c.normal[1], c.normal[2]);
      Eigen::Vector3d t = tangent - tangent.dot(normal) * normal;
      const double len = t.norm();
      if (len > 1e-3) {
        t /= len;
        world_.addContact(c, frame_[side], nullptr, material, &t, setpoint_[side] * tangent.dot(t));
      } else {
        world_.addContact(c, frame_[side], nullptr, material);
      }
    }
  }
}

}  // namespace tracked_planner::physics
