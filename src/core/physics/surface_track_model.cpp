#include "tracked_planner/physics/surface_track_model.h"

#include <algorithm>
#include <cmath>

namespace tracked_planner::physics {
namespace {

double beltMass(const VehicleParams& p) {
  double mass = p.track.track_body_mass + p.track.element_count * p.track.element_mass;
  for (const WheelParams& w : p.wheels)
    mass += w.mass;
  return mass;
}

// Two belt contacts closer than this with normals within ~8 degrees are one contact.
constexpr double kMergeDistance = 0.002;
constexpr double kMergeCos = 0.99;

void setOffsetRotation(dGeomID geom, const Eigen::Matrix3d& rot) {
  dMatrix3 r;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col)
      r[row * 4 + col] = rot(row, col);
    r[row * 4 + 3] = 0.0;
  }
  dGeomSetOffsetRotation(geom, r);
}

}  // namespace

SurfaceTrackModel::SurfaceTrackModel(OdeWorld& world, OctreeTerrain& terrain,
                                     const VehicleParams& params)
    : VehicleModel(world, terrain, params) {
  const VehicleParams& p = params_;
  // The belts are rigid with the chassis: their geoms sit on the chassis body itself. Two belt
  // bodies held by fixed joints were the same rigid body to within the solver's residual, and
  // their 12 joint rows were a quarter of the rows swept every step.
  buildChassisAndFrames(beltMass(p), true);
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> radii;
  for (const WheelParams& w : p.wheels) {
    centres.emplace_back(w.x, w.z);
    radii.push_back(p.pitchRadius());
  }
  for (int side = 0; side < 2; ++side)
    addBelt(frame_[side], side, sideSign(side) * p.track_y, p.track.width, centres, radii);
  // A flipper body carries its belt's elements in its mass.
  const double belt_elements = p.flipper.element_count * p.flipper.element_mass;
  buildFlippers([belt_elements](const FlipperParams& f) { return f.mass + belt_elements; });
  const double half_plate = 0.5 * p.track.element_thickness;
  for (int index = 0; index < flipperCount(); ++index) {
    const FlipperParams& f = flipperParams(index);
    const Eigen::Vector3d o = flipperRest(index).translation();
    addBelt(flipperBody(index), index % 2, 0.0, f.width,
            {Eigen::Vector2d(f.pivot_x - o.x(), f.pivot_z - o.z()),
             Eigen::Vector2d(f.tip_x - o.x(), f.tip_z - o.z())},
            {f.base_radius + half_plate, f.tip_radius + half_plate});
  }
}

void SurfaceTrackModel::addBelt(dBodyID body, int side, double y, double width,
                                const std::vector<Eigen::Vector2d>& centres,
                                const std::vector<double>& radii) {
  const VehicleParams& p = params_;
  Belt belt{body, side, TrackPath(centres, radii), {}};
  // Outer belt surface: pitch line plus half a plate plus the grousers.
  const double rim = 0.5 * p.track.element_thickness + p.track.grouser_height;
  const std::vector<int>& hull = belt.path.hull();
  const Eigen::Matrix3d cyl_rot =
      Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (size_t i = 0; i < hull.size(); ++i) {
    const int w0 = hull[i];
    const int w1 = hull[(i + 1) % hull.size()];
    const double r0 = radii[w0] + rim;
    const double r1 = radii[w1] + rim;
    dGeomID cyl = addCylinder(body, r0, width);
    setOffsetRotation(cyl, cyl_rot);
    dGeomSetOffsetPosition(cyl, centres[w0].x(), y, centres[w0].y());
    belt.geoms.push_back(cyl);
    // The straight run to the next wheel: a box under the outer common tangent, as thick as the
    // smaller wheel, so the run's outer face is the belt there.
    const Eigen::Vector2d delta = centres[w1] - centres[w0];
    const double a = (r0 - r1) / delta.norm();
    const Eigen::Vector2d u = delta.normalized();
    const Eigen::Vector2d out = a * u + std::sqrt(1.0 - a * a) * Eigen::Vector2d(u.y(), -u.x());
    const Eigen::Vector2d t0 = centres[w0] + r0 * out;
    const Eigen::Vector2d t1 = centres[w1] + r1 * out;
    const double thickness = std::min(r0, r1);
    const Eigen::Vector2d c = 0.5 * (t0 + t1) - 0.5 * thickness * out;
    const Eigen::Vector2d d = (t1 - t0).normalized();
    dGeomID box = addBox(body, Eigen::Vector3d((t1 - t0).norm(), width, thickness),
                         Eigen::Vector3d(c.x(), y, c.y()));
    setOffsetRotation(
        box,
        Eigen::AngleAxisd(-std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitY()).toRotationMatrix());
    belt.geoms.push_back(box);
  }
  belts_.push_back(std::move(belt));
}

void SurfaceTrackModel::prepareStep() {
  const WorldSettings& ws = world_.settings();
  rampSetpoints();
  driveFlippers();
  ContactMaterial material = ws.track_terrain;
  material.slip1 = ws.belt_slip;
  const int chassis_hits = terrainContacts(chassis_geom_);
  chassis_contact_ = chassis_hits > 0;
  addTerrainContacts(chassis_hits, chassis_, ws.chassis_terrain, nullptr);
  wheel_contact_ = false;
  for (const Belt& belt : belts_)
    beltContacts(belt, material);
}

void SurfaceTrackModel::beltContacts(const Belt& belt, const ContactMaterial& belt_material) {
  // The belt is a union of overlapping geoms and a voxel edge is shared by two leaves, so the
  // same belt point often comes back twice (the box and the cylinder of one corner, or two
  // leaves). Coincident copies are merged into one contact standing for all of them: k
  // parallel rows with compliance c (soft CFM, slip) act as one row with c / k (the friction
  // bound mu * N adds up the same), so the solve is unchanged while the sweeps have fewer rows
  // (on flat ground a third of the belt contacts were copies).
  merged_.clear();
  for (dGeomID g : belt.geoms) {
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
  const Eigen::Matrix3d r = bodyRotation(belt.body);
  const Eigen::Vector3d origin = bodyPosition(belt.body);
  const double speed = setpoint_[belt.side];
  for (const MergedContact& m : merged_) {
    const dContactGeom& c = m.geom;
    ContactMaterial material = belt_material;
    material.soft_cfm /= m.copies;
    material.slip1 /= m.copies;
    const Eigen::Vector3d local =
        r.transpose() * (Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]) - origin);
    const TrackPath::Sample s = belt.path.nearest(Eigen::Vector2d(local.x(), local.z()));
    // No slip of the belt: the body moves along the loop tangent at the track speed there.
    const Eigen::Vector3d tangent = r * Eigen::Vector3d(s.tangent.x(), 0.0, s.tangent.y());
    const Eigen::Vector3d normal(c.normal[0], c.normal[1], c.normal[2]);
    Eigen::Vector3d t = tangent - tangent.dot(normal) * normal;
    const double len = t.norm();
    if (len > 1e-3) {
      t /= len;
      world_.addContact(c, belt.body, nullptr, material, &t, speed * tangent.dot(t));
    } else {
      world_.addContact(c, belt.body, nullptr, material);
    }
  }
}

}  // namespace tracked_planner::physics
