#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <octomap/OcTree.h>
#include <ode/ode.h>
#include <Eigen/Core>

namespace tracked_planner::physics {

/// @brief The terrain as one custom ODE geom over a shared, read-only OcTree.
///
/// Colliding a robot geom with it visits only the occupied leaves inside that geom's AABB
/// (octomap's bbx leaf iterator, O(log n + k)), skips those a separating axis proves apart,
/// collides a scratch box of each remaining leaf's size (or of a merged run of coplanar leaves,
/// setMergeCoplanarLeaves()) against the geom with ODE's own box/cylinder/sphere colliders, and
/// keeps the deepest contacts. Contacts on voxel faces get the leaf's surface normal estimated from
/// its 26-neighbourhood occupancy (cached), so the voxel staircase of a ramp acts as the ramp, and
/// contacts on faces buried in the solid are dropped, so seams between floor voxels do not
/// snag. A robot box face resting on a voxel edge keeps its own normal (a belt on a step edge
/// is pushed along its face normal). The octree is shared, never copied.
class OctreeTerrain {
 public:
  /// @brief How contact normals are chosen (set before colliding a geom).
  enum class NormalMode {
    kKeepRobotFaces,  ///< Robot box faces keep their normal, voxel faces get the surface normal.
    kSurface,         ///< Always the surface normal: small features (grousers) see a smooth map.
    /// The surface normal, except on the nosing of a riser at least kEdgeRiserCells tall, where
    /// the collider's own normal stays (the tread's or riser's face, or the robot box's): a
    /// grouser on a step's nosing meets its faces, on a ramp's voxel staircase the ramp.
    kSurfaceExceptEdges,
  };
  /// @brief Riser height (cells, the nosing's own included) that makes a voxel edge a real
  /// edge for NormalMode::kSurfaceExceptEdges: a 30 or 45 degree ramp's voxel steps are one.
  static constexpr int kEdgeRiserCells = 3;
  /// @brief Counters for the benchmark.
  struct Stats {
    std::uint64_t queries = 0;
    std::uint64_t leaves_visited = 0;  ///< Occupied leaves (or merged boxes) in the query boxes.
    std::uint64_t leaves_tested = 0;   ///< Of those, handed to ODE's collider (not separated).
    std::uint64_t contacts = 0;
  };

  /// @brief Wraps `tree` (must be non-null) as a geom in `space` (may be null).
  OctreeTerrain(std::shared_ptr<const octomap::OcTree> tree, dSpaceID space);
  ~OctreeTerrain();
  OctreeTerrain(const OctreeTerrain&) = delete;
  OctreeTerrain& operator=(const OctreeTerrain&) = delete;

  /// @brief The custom geom (its body is always 0).
  dGeomID geom() const { return geom_; }
  /// @brief The shared octree.
  const octomap::OcTree& tree() const { return *tree_; }
  /// @brief Metric bounds of the map (min, max); zero for an empty map.
  void bounds(Eigen::Vector3d* min, Eigen::Vector3d* max) const;
  /// @brief True if the point lies inside an occupied leaf.
  bool occupied(const Eigen::Vector3d& point) const;
  /// @brief Collides `other` with the occupied leaves in its AABB (normal points into the terrain).
  int collide(dGeomID other, int max_contacts, dContactGeom* contacts, int skip);
  /// @brief Normal mode for the next collide() calls.
  void setNormalMode(NormalMode mode) { normal_mode_ = mode; }
  /// @brief Maximum contacts kept per collide() call.
  void setMaxContacts(int max_contacts) { max_contacts_ = max_contacts; }
  /// @brief Query shortcuts (default on): a separating-axis pre-test skips leaves that cannot
  /// touch the geom, and each geom's leaf list is reused while its AABB covers the same leaf
  /// keys. Both leave every contact bitwise unchanged; off is the plain loop (tests, bench).
  void setQueryShortcuts(bool on) { shortcuts_ = on; }
  /// @brief Merge neighbouring leaves of a query box that share a surface normal and a layer
  /// into one box before colliding (default off): a flat floor is then one box instead of a
  /// grid of leaves whose seams split every line contact into more, arbitrary points.
  void setMergeCoplanarLeaves(bool on) {
    merge_ = on;
    leaf_cache_.clear();
  }
  /// @brief Keep a voxel face whose normal disagrees with the leaf's surface normal when the
  /// cell just outside it, where the robot touches it, is free (off: every such face is
  /// dropped as buried). A pruned leaf's normal is taken over its whole size: under builtin
  /// rubble the 0.2 m floor leaves' point down and their exposed tops gave no contact.
  void setKeepExposedFaces(bool on) { keep_exposed_ = on; }
  /// @brief Take a contact's normal on a pruned leaf from the finest cell under the contact
  /// point (off: from the leaf over its own size). A 0.2 m floor leaf beside a scan's hole or
  /// under rubble blocks has a gradient over 0.2 m cells that points sideways or down.
  void setFineLeafNormals(bool on) { fine_normals_ = on; }
  /// @brief Query counters since construction.
  const Stats& stats() const { return stats_; }
  /// @brief Outward surface normal of the leaf at `centre` with edge `size` (zero if undefined).
  Eigen::Vector3d surfaceNormal(const Eigen::Vector3d& centre, double size, unsigned depth);

 private:
  /// One occupied leaf of a query box (or a box of coplanar leaves merged, see
  /// setMergeCoplanarLeaves); `normal` points into normal_cache_ once looked up.
  struct Leaf {
    Eigen::Vector3d centre;
    Eigen::Vector3d half;  // half extents (a leaf: half its size on every axis)
    double size;           // the (first) leaf's edge, for its surface normal
    unsigned depth;
    const Eigen::Vector3d* normal;
  };
  /// The normal of the finest cell of the pruned `leaf` under `pos`; null for a buried cell.
  const Eigen::Vector3d* fineNormal(const Leaf& leaf, const dReal pos[3]);
  /// The occupied leaves between two keys (inclusive), in the tree iterator's order.
  struct LeafRange {
    octomap::OcTreeKey lo, hi;
    bool filled = false;
    std::vector<Leaf> leaves;
  };

  /// Keys of the leaves `aabb` (ODE layout) can touch, clipped to the map; false if none.
  bool queryKeys(const dReal aabb[6], octomap::OcTreeKey* lo, octomap::OcTreeKey* hi) const;
  /// The leaves in [lo, hi] for `geom`: its cached list if the keys are unchanged.
  std::vector<Leaf>& leavesIn(dGeomID geom, const octomap::OcTreeKey& lo,
                              const octomap::OcTreeKey& hi);
  /// The cached surface normal of a leaf (computed on first use; the reference stays valid).
  const Eigen::Vector3d& cachedNormal(const Eigen::Vector3d& centre, double size, unsigned depth);
  /// True if the finest cell under the contact point `pos` (surface normal `surface`) is the
  /// nosing of a riser of at least kEdgeRiserCells cells facing the normal's horizontal part.
  bool atRiserEdge(const dReal pos[3], const Eigen::Vector3d& surface) const;
  // The normal of the plane fitted to the column tops around a floor leaf, if it is one.
  std::optional<Eigen::Vector3d> floorNormal(const Eigen::Vector3d& centre, double size) const;

  std::shared_ptr<const octomap::OcTree> tree_;
  bool has_leaves_ = false;
  Eigen::Vector3d min_ = Eigen::Vector3d::Zero();  // metric bounds of the leaves
  Eigen::Vector3d max_ = Eigen::Vector3d::Zero();
  dGeomID geom_ = nullptr;
  dGeomID scratch_ = nullptr;
  int max_contacts_ = 4;
  NormalMode normal_mode_ = NormalMode::kKeepRobotFaces;
  Stats stats_;
  std::unordered_map<std::uint64_t, Eigen::Vector3d>
      normal_cache_;  // exact: results must not depend on it
  bool shortcuts_ = true;
  bool merge_ = false;
  bool keep_exposed_ = false;
  bool fine_normals_ = false;
  /// Merges touching leaves of `leaves` along x, then y (same layer, same normal).
  void mergeCoplanar(std::vector<Leaf>* leaves);
  // Per robot geom: the leaves of its last query box. The tree is const, so a list depends
  // only on its keys and is exact whenever they match (after a restore too).
  std::unordered_map<dGeomID, LeafRange> leaf_cache_;
  LeafRange scratch_range_;  // the list when shortcuts are off
  std::vector<dContactGeom> buffer_;
  std::vector<dContactGeom> kept_;  // contact reduction scratch (no allocation per call)
  std::vector<char> taken_;
  std::vector<double> gap_;
};

}  // namespace tracked_planner::physics
