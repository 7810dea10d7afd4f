#include "tracked_planner/physics/octree_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>

#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/ode_runtime.h"

namespace tracked_planner::physics {
namespace {

OctreeTerrain* terrainOf(dGeomID geom) {
  return *static_cast<OctreeTerrain**>(dGeomGetClassData(geom));
}

int collideTerrain(dGeomID terrain, dGeomID other, int flags, dContactGeom* contacts, int skip) {
  OctreeTerrain* self = terrainOf(terrain);
  if (!self) return 0;
  return self->collide(other, flags & 0xffff, contacts, skip);
}

dColliderFn* terrainCollider(int other_class) {
  switch (other_class) {
    case dBoxClass:
    case dCylinderClass:
    case dSphereClass:
    case dCapsuleClass:
      return &collideTerrain;
    default:
      return nullptr;
  }
}

void terrainAabb(dGeomID geom, dReal aabb[6]) {
  OctreeTerrain* self = terrainOf(geom);
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  if (self) self->bounds(&lo, &hi);
  aabb[0] = lo.x();
  aabb[1] = hi.x();
  aabb[2] = lo.y();
  aabb[3] = hi.y();
  aabb[4] = lo.z();
  aabb[5] = hi.z();
}

// Registers the class once and fills ODE's lazy collider table for every class we handle
// while still single-threaded (ODE fills it on first use without locking).
int terrainClass() {
  static int cls = -1;
  static std::once_flag once;
  std::call_once(once, [] {
    ensureOdeThread();
    dGeomClass c{};
    c.bytes = sizeof(OctreeTerrain*);
    c.collider = &terrainCollider;
    c.aabb = &terrainAabb;
    c.aabb_test = nullptr;
    c.dtor = nullptr;
    cls = dCreateGeomClass(&c);
    dGeomID probe = dCreateGeom(cls);
    *static_cast<OctreeTerrain**>(dGeomGetClassData(probe)) = nullptr;
    dGeomID others[] = {dCreateBox(nullptr, 1, 1, 1), dCreateCylinder(nullptr, 1, 1),
                        dCreateSphere(nullptr, 1), dCreateCapsule(nullptr, 1, 1)};
    dContactGeom tmp[4];
    for (dGeomID o : others) {
      dCollide(probe, o, 4, tmp, sizeof(dContactGeom));
      dCollide(o, probe, 4, tmp, sizeof(dContactGeom));
      dGeomDestroy(o);
    }
    dGeomDestroy(probe);
  });
  return cls;
}

// The robot geom as far as the separation pre-test needs it: centre, unit axes, extents.
struct ShapeBound {
  enum Kind { kOther, kBox, kCylinder } kind = kOther;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis[3];           // box: its three axes; cylinder: axis[2] is the axis
  double half[3] = {0.0, 0.0, 0.0};  // box: half lengths; cylinder: radius, -, half length
};

ShapeBound shapeBound(dGeomID geom) {
  ShapeBound s;
  const int cls = dGeomGetClass(geom);
  if (cls != dBoxClass && cls != dCylinderClass) return s;
  const dReal* p = dGeomGetPosition(geom);
  const dReal* r = dGeomGetRotation(geom);
  s.centre = Eigen::Vector3d(p[0], p[1], p[2]);
  for (int k = 0; k < 3; ++k)
    s.axis[k] = Eigen::Vector3d(r[k], r[4 + k], r[8 + k]);
  if (cls == dBoxClass) {
    dVector3 l;
    dGeomBoxGetLengths(geom, l);
    for (int k = 0; k < 3; ++k)
      s.half[k] = 0.5 * l[k];
    s.kind = ShapeBound::kBox;
  } else {
    dReal radius = 0.0, length = 0.0;
    dGeomCylinderGetParams(geom, &radius, &length);
    s.half[0] = radius;
    s.half[2] = 0.5 * length;
    s.kind = ShapeBound::kCylinder;
  }
  return s;
}

// Half extent of an axis-aligned box of half extents h along unit direction u.
double boxSupport(const Eigen::Vector3d& u, const Eigen::Vector3d& h) {
  return h.x() * std::abs(u.x()) + h.y() * std::abs(u.y()) + h.z() * std::abs(u.z());
}

// True if some separating axis proves that the cube (centre c, half size h) and the shape are
// apart by more than a small margin: ODE's collider would then find no contact, so skipping it
// changes nothing (only exact separating axes are used: the shape's own axes and, for a
// cylinder, the radial direction towards the cube). The leaf iterator already bounds the world
// axes by the shape's AABB.
bool separated(const ShapeBound& s, const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  constexpr double kMargin = 1e-6;  // touching within rounding still goes to ODE
  const Eigen::Vector3d d = c - s.centre;
  if (s.kind == ShapeBound::kBox) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d.dot(s.axis[k])) > s.half[k] + boxSupport(s.axis[k], h) + kMargin) return true;
    }
    return false;
  }
  if (s.kind == ShapeBound::kCylinder) {
    const Eigen::Vector3d& a = s.axis[2];
    const double along = d.dot(a);
    if (std::abs(along) > s.half[2] + boxSupport(a, h) + kMargin) return true;
    const Eigen::Vector3d radial = d - along * a;
    const double dist = radial.norm();
    if (dist > 1e-12 && dist > s.half[0] + boxSupport(radial / dist, h) + kMargin) return true;
  }
  return false;
}

// Both undefined (a slab one leaf thick), or the same direction.
bool sameNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (a.squaredNorm() == 0.0 || b.squaredNorm() == 0.0)
    return a.squaredNorm() == 0.0 && b.squaredNorm() == 0.0;
  return a.dot(b) >= 1.0 - 1e-12;
}

bool alignedWithAny(const Eigen::Vector3d& n, const Eigen::Vector3d axes[3]) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(n.dot(axes[k])) > 0.9999) return true;
  }
  return false;
}

}  // namespace

OctreeTerrain::OctreeTerrain(std::shared_ptr<const octomap::OcTree> tree, dSpaceID space)
    : tree_(std::move(tree)) {
  if (!tree_) throw Error(Status::kInvalidInput, "terrain octree is null");
  ensureOdeThread();
  geom_ = dCreateGeom(terrainClass());
  *static_cast<OctreeTerrain**>(dGeomGetClassData(geom_)) = this;
  if (space) dSpaceAdd(space, geom_);
  scratch_ = dCreateBox(nullptr, 1, 1, 1);
  // The const OcTree recomputes its metric bounds by visiting every leaf on each call: once.
  has_leaves_ = tree_->size() > 0;
  if (has_leaves_) {
    double x0, y0, z0, x1, y1, z1;
    tree_->getMetricMin(x0, y0, z0);
    tree_->getMetricMax(x1, y1, z1);
    min_ = Eigen::Vector3d(x0, y0, z0);
    max_ = Eigen::Vector3d(x1, y1, z1);
  }
}

OctreeTerrain::~OctreeTerrain() {
  dGeomDestroy(scratch_);
  if (dGeomGetSpace(geom_)) dSpaceRemove(dGeomGetSpace(geom_), geom_);
  dGeomDestroy(geom_);
}

void OctreeTerrain::bounds(Eigen::Vector3d* min, Eigen::Vector3d* max) const {
  *min = min_;
  *max = max_;
}

bool OctreeTerrain::queryKeys(const dReal aabb[6], octomap::OcTreeKey* lo,
                              octomap::OcTreeKey* hi) const {
  if (!has_leaves_) return false;
  // octomap's bbx iterator built from coordinates outside the tree's key range is neither a
  // leaf nor end() (it keeps the root on its stack with a null tree, and dereferencing it
  // crashes), and its (int) cast of a huge or NaN coordinate is undefined: clip the box to
  // the map's own bounds here and hand the iterator keys, which are always valid.
  const double inv = 1.0 / tree_->getResolution();  // octomap's resolution_factor
  const double centre = static_cast<double>(1u << (tree_->getTreeDepth() - 1));
  const double top = 2.0 * centre - 1.0;
  // Coordinates go through float as octomap's point3d does, so in-range queries visit exactly
  // the leaves they always did.
  auto key = [&](double x) {
    return std::clamp(std::floor(inv * static_cast<double>(static_cast<float>(x))) + centre, 0.0,
                      top);
  };
  for (int k = 0; k < 3; ++k) {
    const double a = aabb[2 * k], b = aabb[2 * k + 1];
    if (!(a <= b)) return false;                   // NaN (a flung or broken body)
    if (b < min_[k] || a > max_[k]) return false;  // no leaf there (also +-infinity)
    const double ka = key(std::max(a, min_[k]));
    const double kb = key(std::min(b, max_[k]));
    (*lo)[k] = static_cast<octomap::key_type>(ka);
    (*hi)[k] = static_cast<octomap::key_type>(kb);
  }
  return true;
}

bool OctreeTerrain::occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  return node && tree_->isNodeOccupied(node);
}

bool OctreeTerrain::atRiserEdge(const dReal pos[3], const Eigen::Vector3d& surface) const {
  // The riser faces the grid axis nearest the normal's horizontal part; a flat top has none.
  const int axis = std::abs(surface.x()) >= std::abs(surface.y()) ? 0 : 1;
  if (std::abs(surface[axis]) < 0.2) return false;
  const double r = tree_->getResolution();
  // The cell the contact lies on: a quarter cell into the solid along the normal.
  const octomap::OcTreeKey key =
      tree_->coordToKey(pos[0] - 0.25 * r * surface.x(), pos[1] - 0.25 * r * surface.y(),
                        pos[2] - 0.25 * r * surface.z());
  const Eigen::Vector3d cell(tree_->keyToCoord(key[0]), tree_->keyToCoord(key[1]),
                             tree_->keyToCoord(key[2]));
  if (!occupied(cell) || occupied(cell + Eigen::Vector3d(0.0, 0.0, r))) return false;
  Eigen::Vector3d front = cell;
  front[axis] += std::copysign(r, surface[axis]);
  for (int k = 0; k < kEdgeRiserCells; ++k) {
    if (occupied(front - Eigen::Vector3d(0.0, 0.0, k * r))) return false;
  }
  return true;
}

Eigen::Vector3d OctreeTerrain::surfaceNormal(const Eigen::Vector3d& centre, double size,
                                             unsigned depth) {
  return cachedNormal(centre, size, depth);
}

std::optional<Eigen::Vector3d> OctreeTerrain::floorNormal(const Eigen::Vector3d& centre,
                                                          double size) const {
  // Only a single-cell top leaf with free space above it and a floor around it whose column
  // tops lie within one cell of its own: a floor up to one cell of noise.
  if (size > tree_->getResolution() * 1.5) return std::nullopt;
  const Eigen::Vector3d up(0.0, 0.0, size);
  if (occupied(centre + up)) return std::nullopt;
  constexpr int kRadius = 2;
  double sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, sxy = 0, sxz = 0, syz = 0;
  int count = 0;
  bool differs = false;
  for (int dx = -kRadius; dx <= kRadius; ++dx) {
    for (int dy = -kRadius; dy <= kRadius; ++dy) {
      const Eigen::Vector3d c = centre + Eigen::Vector3d(dx * size, dy * size, 0.0);
      if (occupied(c + 2.0 * up)) return std::nullopt;  // a wall or a step: not a floor
      double top;
      if (occupied(c + up)) {
        top = 1.0;
      } else if (occupied(c)) {
        top = 0.0;
      } else if (occupied(c - up)) {
        top = -1.0;
      } else {
        for (int k = 2; k <= 4; ++k) {
          if (occupied(c - k * up)) return std::nullopt;  // a step down: not a floor
        }
        continue;  // a gap in the scan, or the map's edge
      }
      differs = differs || top != 0.0;
      const double x = dx, y = dy;
      sx += x;
      sy += y;
      sz += top;
      sxx += x * x;
      syy += y * y;
      sxy += x * y;
      sxz += x * top;
      syz += y * top;
      ++count;
    }
  }
  if (count < 13) return std::nullopt;  // too little floor around
  if (!differs) return Eigen::Vector3d::UnitZ();
  // Least squares z = a x + b y + c in cell units, centred.
  const double mx = sx / count, my = sy / count, mz = sz / count;
  const double cxx = sxx / count - mx * mx, cyy = syy / count - my * my,
               cxy = sxy / count - mx * my;
  const double cxz = sxz / count - mx * mz, cyz = syz / count - my * mz;
  const double det = cxx * cyy - cxy * cxy;
  if (det <= 1e-9) return std::nullopt;
  const double a = (cxz * cyy - cyz * cxy) / det;
  const double b = (cyz * cxx - cxz * cxy) / det;
  return Eigen::Vector3d(-a, -b, 1.0).normalized();
}

const Eigen::Vector3d& OctreeTerrain::cachedNormal(const Eigen::Vector3d& centre, double size,
                                                   unsigned depth) {
  const octomap::OcTreeKey key = tree_->coordToKey(centre.x(), centre.y(), centre.z());
  const std::uint64_t id =
      static_cast<std::uint64_t>(key[0]) | (static_cast<std::uint64_t>(key[1]) << 16) |
      (static_cast<std::uint64_t>(key[2]) << 32) | (static_cast<std::uint64_t>(depth) << 48);
  auto it = normal_cache_.find(id);
  if (it != normal_cache_.end()) return it->second;
  if (const auto fitted = floorNormal(centre, size))
    return normal_cache_.emplace(id, *fitted).first->second;
  // Occupancy gradient over the 26-neighbourhood: points from solid to empty.
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const Eigen::Vector3d o(dx, dy, dz);
        if (occupied(centre + size * o)) n -= o / o.norm();
      }
    }
  }
  const double len = n.norm();
  n = len > 1e-6 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  // unordered_map never moves its elements: the reference outlives rehashing.
  return normal_cache_.emplace(id, n).first->second;
}

const Eigen::Vector3d* OctreeTerrain::fineNormal(const Leaf& leaf, const dReal pos[3]) {
  // The finest cell of the leaf under the contact point: a pruned leaf is solid, so its cells
  // are there, and their normals see the map at its own resolution, not at the leaf's size.
  const double res = tree_->getResolution();
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    const double margin = leaf.half[k] - 0.5 * res;
    p[k] =
        std::clamp(static_cast<double>(pos[k]), leaf.centre[k] - margin, leaf.centre[k] + margin);
  }
  const octomap::OcTreeKey key = tree_->coordToKey(p.x(), p.y(), p.z());
  const unsigned depth = tree_->getTreeDepth();
  const Eigen::Vector3d cell(tree_->keyToCoord(key[0], depth), tree_->keyToCoord(key[1], depth),
                             tree_->keyToCoord(key[2], depth));
  const Eigen::Vector3d& n = cachedNormal(cell, res, depth);
  return n.squaredNorm() > 0.0 ? &n : nullptr;
}

std::vector<OctreeTerrain::Leaf>& OctreeTerrain::leavesIn(dGeomID geom,
                                                          const octomap::OcTreeKey& lo,
                                                          const octomap::OcTreeKey& hi) {
  // A robot has a few hundred geoms; a world whose geoms come and go (tests building many
  // robots in one terrain) would grow the cache without bound, so it starts again when it is
  // full. A dropped or reused entry costs one fresh scan: a list depends only on its keys.
  constexpr std::size_t kMaxCachedGeoms = 2048;
  if (shortcuts_ && leaf_cache_.size() >= kMaxCachedGeoms && leaf_cache_.count(geom) == 0) {
    leaf_cache_.clear();
  }
  LeafRange& range = shortcuts_ ? leaf_cache_[geom] : scratch_range_;
  if (shortcuts_ && range.filled && range.lo == lo && range.hi == hi) return range.leaves;
  range.lo = lo;
  range.hi = hi;
  range.filled = true;
  range.leaves.clear();
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    // The centre in double straight from the key: through octomap's float point3d, GCC 12
    // kept the float rounding for some coordinates and dropped it for others depending on
    // inlining, so the contacts changed with unrelated edits.
    const octomap::OcTreeKey& key = it.getKey();
    const unsigned depth = it.getDepth();
    const double size = it.getSize();
    range.leaves.push_back(
        {Eigen::Vector3d(tree_->keyToCoord(key[0], depth), tree_->keyToCoord(key[1], depth),
                         tree_->keyToCoord(key[2], depth)),
         Eigen::Vector3d::Constant(0.5 * size), size, depth, nullptr});
  }
  if (merge_) mergeCoplanar(&range.leaves);
  return range.leaves;
}

void OctreeTerrain::mergeCoplanar(std::vector<Leaf>* leaves) {
  for (Leaf& leaf : *leaves)
    leaf.normal = &cachedNormal(leaf.centre, leaf.size, leaf.depth);
  // Greedy in list order (deterministic): each box absorbs, one after another, the later boxes
  // touching it with the same cross section and surface normal along x; then the rows merge
  // along y. O(n^2) in the boxes of one query (an unpruned scan can put ~100 in a belt's box).
  for (int axis = 0; axis < 2; ++axis) {
    const int other = axis == 0 ? 1 : 0;  // the other horizontal axis
    for (size_t i = 0; i < leaves->size(); ++i) {
      Leaf& a = (*leaves)[i];
      for (size_t j = i + 1; j < leaves->size();) {
        const Leaf& b = (*leaves)[j];
        const double tol = 1e-9 * (a.size + b.size);
        const double gap = std::abs(a.centre[axis] - b.centre[axis]) - a.half[axis] - b.half[axis];
        if (a.half[other] != b.half[other] || a.half[2] != b.half[2] ||
            std::abs(a.centre[other] - b.centre[other]) > tol ||
            std::abs(a.centre[2] - b.centre[2]) > tol || std::abs(gap) > tol ||
            !sameNormal(*a.normal, *b.normal)) {
          ++j;
          continue;
        }
        const double lo = std::min(a.centre[axis] - a.half[axis], b.centre[axis] - b.half[axis]);
        const double hi = std::max(a.centre[axis] + a.half[axis], b.centre[axis] + b.half[axis]);
        a.centre[axis] = 0.5 * (lo + hi);
        a.half[axis] = 0.5 * (hi - lo);
        leaves->erase(leaves->begin() + static_cast<std::ptrdiff_t>(j));
        j = i + 1;  // a grew: earlier boxes may touch it now
      }
    }
  }
}

int OctreeTerrain::collide(dGeomID other, int max_contacts, dContactGeom* contacts, int skip) {
  ++stats_.queries;
  if (max_contacts <= 0) return 0;
  dReal aabb[6];
  dGeomGetAABB(other, aabb);
  // Face normals of a box geom: a contact along one of them is the robot's flat face touching
  // a voxel edge, whose true normal is the robot face's, not the voxel's.
  const bool box_other = dGeomGetClass(other) == dBoxClass;
  const Eigen::Vector3d world_axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                         Eigen::Vector3d::UnitZ()};
  Eigen::Vector3d axes[3];
  if (box_other) {
    const dReal* r = dGeomGetRotation(other);
    for (int k = 0; k < 3; ++k)
      axes[k] = Eigen::Vector3d(r[k], r[4 + k], r[8 + k]);
  }
  buffer_.clear();
  octomap::OcTreeKey lo, hi;
  if (!queryKeys(aabb, &lo, &hi)) return 0;
  const ShapeBound bound = shortcuts_ ? shapeBound(other) : ShapeBound();
  for (Leaf& leaf : leavesIn(other, lo, hi)) {
    ++stats_.leaves_visited;
    const Eigen::Vector3d& c = leaf.centre;
    // Most leaves in a rotated geom's AABB miss the geom; ODE's cylinder-box test alone was a
    // quarter of a surface-model step.
    if (separated(bound, c, leaf.half)) continue;
    ++stats_.leaves_tested;
    dGeomBoxSetLengths(scratch_, 2.0 * leaf.half.x(), 2.0 * leaf.half.y(), 2.0 * leaf.half.z());
    dGeomSetPosition(scratch_, c.x(), c.y(), c.z());
    dContactGeom tmp[4];
    const int n = dCollide(scratch_, other, 4, tmp, sizeof(dContactGeom));
    if (n <= 0) continue;
    // A pruned leaf's contacts take their finest cells' normals; its own is not needed then.
    const bool pruned = fine_normals_ && leaf.size > 1.5 * tree_->getResolution();
    if (!pruned && !leaf.normal) leaf.normal = &cachedNormal(c, leaf.size, leaf.depth);
    for (int i = 0; i < n; ++i) {
      dContactGeom g = tmp[i];
      const Eigen::Vector3d* normal = pruned ? fineNormal(leaf, g.pos) : leaf.normal;
      if (!normal) continue;  // a buried cell of the pruned leaf
      const Eigen::Vector3d& surface = *normal;
      // ODE's normal points into the first geom (the leaf); its outward face normal is -normal.
      const Eigen::Vector3d face(-g.normal[0], -g.normal[1], -g.normal[2]);
      if (surface.squaredNorm() > 0.0) {
        const double agree = surface.dot(face);
        if (agree <= 0.05) {
          // A face inside the solid or against the surface: drop it, unless it is a voxel face
          // whose cell just outside is free where the robot touches it. A big (pruned) leaf's
          // normal is taken over its whole size and can point away from its exposed faces.
          int axis = -1;
          for (int k = 0; k < 3; ++k) {
            if (std::abs(face[k]) > 0.9999) axis = k;
          }
          if (!keep_exposed_ || axis < 0) continue;
          Eigen::Vector3d out(g.pos[0], g.pos[1], g.pos[2]);
          out[axis] = c[axis] + face[axis] * (leaf.half[axis] + 0.5 * tree_->getResolution());
          if (occupied(out)) continue;
          g.g1 = geom_;
          g.g2 = other;
          g.side1 = -1;
          buffer_.push_back(g);
          continue;
        }
        // A normal along a world axis is a voxel face's, unless it is also a face of the robot
        // box (flat ground); any other normal comes from the robot's shape (a cylinder, a box
        // face on a voxel edge) and is the true one there. On a real nosing any face is.
        const bool keep =
            normal_mode_ == NormalMode::kKeepRobotFaces
                ? !alignedWithAny(face, world_axes) || (box_other && alignedWithAny(face, axes))
                : normal_mode_ == NormalMode::kSurfaceExceptEdges && atRiserEdge(g.pos, surface);
        if (!keep) {
          // A voxel face or edge: use the surface it samples (a ramp, not a staircase).
          g.normal[0] = -surface.x();
          g.normal[1] = -surface.y();
          g.normal[2] = -surface.z();
          g.depth *= agree;
        }
      }
      g.g1 = geom_;
      g.g2 = other;
      g.side1 = -1;
      buffer_.push_back(g);
    }
  }
  int count = static_cast<int>(buffer_.size());
  if (count > max_contacts_ || count > max_contacts) {
    // Keep the deepest contact, then repeatedly the one farthest from those kept: the support
    // polygon stays as wide as the full set (keeping only the deepest would favour whichever
    // voxels the iterator visits first and make left and right tracks differ).
    const int keep = std::min(max_contacts_, max_contacts);
    // Scratch kept across calls: this runs for most robot geoms every step.
    std::vector<char>& taken = taken_;
    std::vector<double>& gap = gap_;
    std::vector<dContactGeom>& kept = kept_;
    taken.assign(buffer_.size(), 0);
    gap.assign(buffer_.size(), std::numeric_limits<double>::infinity());
    kept.clear();
    int next = 0;
    for (int i = 1; i < count; ++i) {
      if (buffer_[i].depth > buffer_[next].depth) next = i;
    }
    while (static_cast<int>(kept.size()) < keep) {
      taken[next] = 1;
      kept.push_back(buffer_[next]);
      const dReal* q = buffer_[next].pos;
      int best = -1;
      for (int i = 0; i < count; ++i) {
        if (taken[i]) continue;
        const dReal* p = buffer_[i].pos;
        const double d = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                         (p[2] - q[2]) * (p[2] - q[2]);
        gap[i] = std::min(gap[i], d);
        if (best < 0 || gap[i] > gap[best] + 1e-12) best = i;
      }
      if (best < 0) break;
      next = best;
    }
    buffer_.swap(kept);
    count = static_cast<int>(buffer_.size());
  }
  for (int i = 0; i < count; ++i) {
    *reinterpret_cast<dContactGeom*>(reinterpret_cast<char*>(contacts) +
                                     static_cast<size_t>(i) * skip) = buffer_[i];
  }
  stats_.contacts += count;
  return count;
}

}  // namespace tracked_planner::physics
