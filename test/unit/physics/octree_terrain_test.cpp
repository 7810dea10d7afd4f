#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "physics_test_utils.h"
#include "tracked_planner/physics/octree_terrain.h"
#include "tracked_planner/physics/ode_runtime.h"

namespace tracked_planner::physics {
namespace {

struct BoxProbe {
  BoxProbe() : geom(dCreateBox(nullptr, 0.1, 0.1, 0.1)) {}
  ~BoxProbe() { dGeomDestroy(geom); }
  BoxProbe(const BoxProbe&) = delete;
  BoxProbe& operator=(const BoxProbe&) = delete;
  dGeomID geom;
};

int collideAt(OctreeTerrain& terrain, dGeomID probe, double x, double y, double z) {
  dGeomSetPosition(probe, x, y, z);
  std::vector<dContactGeom> contacts(64);
  return dCollide(probe, terrain.geom(), static_cast<int>(contacts.size()), contacts.data(),
                  sizeof(dContactGeom));
}

// On builtin rubble the floor between the blocks (z < 0, x >= 2 m) is pruned into 0.2 m leaves
// whose surface normal points down: by default (the former contacts) a link-sized box sunk
// 1.25 cm into it gets no contact at all, and chain wheels and links fell through there (the
// shipped chain's ten-minute drive at 258.87 s; docs/findings.md, 2026-12-21 01:20). With
// setKeepExposedFaces() the exposed top face answers, as on the plain floor at x 1.5 m.
int upwardContactsAt(OctreeTerrain& terrain, dGeomID link, double x, double y) {
  std::vector<dContactGeom> contacts(8);
  dGeomSetPosition(link, x, y, 0.005);
  const int n = dCollide(link, terrain.geom(), static_cast<int>(contacts.size()), contacts.data(),
                         sizeof(dContactGeom));
  int up = 0;
  for (int c = 0; c < n; ++c)
    up += contacts[c].normal[2] > 0.7 ? 1 : 0;
  return up;
}

TEST(OctreeTerrain, RubbleFloorBetweenTheBlocksHasContactsWithExposedFaces) {
  ensureOdeThread();
  OctreeTerrain terrain(test::world("rubble"), nullptr);
  terrain.setMaxContacts(4);
  dGeomID link = dCreateBox(nullptr, 0.04, 0.05, 0.035);
  EXPECT_GT(upwardContactsAt(terrain, link, 1.5, 0.0), 0);  // plain floor
  // Where the drive's flipper wheels went in.
  const std::pair<double, double> holes[] = {
      {2.03, -0.31}, {2.105, -0.27}, {2.24, -0.93}, {3.265, -0.30}};
  for (const auto& [x, y] : holes) {
    ASSERT_TRUE(terrain.occupied({x, y, -0.01})) << x << ", " << y;
    ASSERT_FALSE(terrain.occupied({x, y, 0.02})) << x << ", " << y;
    EXPECT_EQ(upwardContactsAt(terrain, link, x, y), 0) << "former contacts at " << x << ", " << y;
  }
  terrain.setKeepExposedFaces(true);
  EXPECT_GT(upwardContactsAt(terrain, link, 1.5, 0.0), 0);
  for (const auto& [x, y] : holes)
    EXPECT_GT(upwardContactsAt(terrain, link, x, y), 0)
        << "no upward contact at " << x << ", " << y;
  dGeomDestroy(link);
}

// A floor two cells thick at 0.1 m prunes into 0.2 m leaves; one leaf-sized column is a hole
// (a scan's shadow). The leaf beside it takes its gradient over 0.2 m cells, which sees the hole
// and points sideways; its finest cells see a floor with a gap and point up.
TEST(OctreeTerrain, PrunedLeavesBesideAHoleTakeTheirFineCellsNormals) {
  ensureOdeThread();
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  for (double x = -0.95; x < 1.0; x += 0.1) {
    for (double y = -0.95; y < 1.0; y += 0.1) {
      if (x > 0.2 && x < 0.4 && y > 0.2 && y < 0.4) continue;
      for (double z : {-0.15, -0.05})
        tree->updateNode(x, y, z, true);
    }
  }
  tree->prune();
  OctreeTerrain terrain(tree, nullptr);
  ASSERT_GT(std::abs(terrain.surfaceNormal({0.1, 0.3, -0.1}, 0.2, 15).x()), 0.3)
      << "the 0.2 m leaf beside the hole is not tilted: the test shows nothing";
  dGeomID link = dCreateBox(nullptr, 0.04, 0.05, 0.035);
  dGeomSetPosition(link, 0.15, 0.3, 0.0175 - 0.005);  // 5 mm into the leaf's top
  const auto normalsZ = [&] {
    std::vector<dContactGeom> contacts(8);
    const int n = dCollide(link, terrain.geom(), static_cast<int>(contacts.size()), contacts.data(),
                           sizeof(dContactGeom));
    std::vector<double> z;
    for (int c = 0; c < n; ++c)
      z.push_back(contacts[c].normal[2]);
    return z;
  };
  // The former contacts: the top face disagrees with the tilted normal and is dropped.
  for (double z : normalsZ())
    EXPECT_LT(z, 0.9);
  terrain.setFineLeafNormals(true);
  const std::vector<double> fine = normalsZ();
  ASSERT_FALSE(fine.empty());
  for (double z : fine)
    EXPECT_GT(z, 0.999);
  dGeomDestroy(link);
}

// The same for the pruned floor between builtin rubble's blocks, without keeping exposed faces.
TEST(OctreeTerrain, RubbleFloorBetweenTheBlocksHasContactsWithFineNormals) {
  ensureOdeThread();
  OctreeTerrain terrain(test::world("rubble"), nullptr);
  terrain.setMaxContacts(4);
  terrain.setFineLeafNormals(true);
  dGeomID link = dCreateBox(nullptr, 0.04, 0.05, 0.035);
  for (const auto& [x, y] :
       {std::pair{1.5, 0.0}, {2.03, -0.31}, {2.105, -0.27}, {2.24, -0.93}, {3.265, -0.30}})
    EXPECT_GT(upwardContactsAt(terrain, link, x, y), 0)
        << "no upward contact at " << x << ", " << y;
  dGeomDestroy(link);
}

// The bench's chain check crashed when a chain robot replaying a surface plan drove off the map
// and fell below the octree's key range (-1638 m at 5 cm): octomap's bbx leaf iterator is then
// neither a leaf nor end(), and dereferencing it crashed. Such queries (and NaN or infinite
// boxes) must find nothing.
TEST(OctreeTerrain, GeomsOutsideTheKeyRangeOrNotFiniteTouchNothing) {
  ensureOdeThread();
  OctreeTerrain terrain(test::world("flat"), nullptr);
  BoxProbe probe;
  // Sanity: resting on the floor gives contacts.
  EXPECT_GT(collideAt(terrain, probe.geom, 0.0, 0.0, 0.03), 0);
  // At 5 cm the tree addresses +-1638 m; beyond that (and half in, half out) no contacts.
  const double far = 1e4, inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& p : std::vector<Eigen::Vector3d>{{far, 0, 0},
                                                    {0, -far, 0},
                                                    {0, 0, far},
                                                    {1638.4, 0, 0},
                                                    {nan, 0, 0},
                                                    {0, inf, 0},
                                                    {0, 0, -inf}}) {
    EXPECT_EQ(collideAt(terrain, probe.geom, p.x(), p.y(), p.z()), 0) << p.transpose();
  }
  // A box huge enough to span the whole key range still collides only with the map's leaves.
  dGeomBoxSetLengths(probe.geom, 4000.0, 4000.0, 0.1);
  EXPECT_GT(collideAt(terrain, probe.geom, 0.0, 0.0, 0.03), 0);
}

// The separating-axis pre-test and the per-geom leaf cache must not change a single contact:
// random boxes and cylinders, at random poses over rubble and moved in small steps (the cache
// hits), give bitwise the same contacts as the plain loop, with and without merged leaves.
TEST(OctreeTerrain, QueryShortcutsLeaveContactsBitwiseUnchanged) {
  ensureOdeThread();
  const auto map = test::world("rubble");
  for (const bool merge : {false, true}) {
    OctreeTerrain fast(map, nullptr), plain(map, nullptr);
    plain.setQueryShortcuts(false);
    fast.setMergeCoplanarLeaves(merge);
    plain.setMergeCoplanarLeaves(merge);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(1.5, 5.0), y(-2.0, 2.0), z(-0.02, 0.25), unit(-1, 1),
        len(0.02, 0.4);
    std::vector<dContactGeom> a(64), b(64);
    int touching = 0;
    for (int shape = 0; shape < 200; ++shape) {
      dGeomID g = shape % 2 ? dCreateCylinder(nullptr, 0.5 * len(rng), len(rng))
                            : dCreateBox(nullptr, len(rng), len(rng), len(rng));
      dQuaternion q = {unit(rng), unit(rng), unit(rng), unit(rng)};
      dNormalize4(q);
      dGeomSetQuaternion(g, q);
      Eigen::Vector3d p(x(rng), y(rng), z(rng));
      for (int move = 0; move < 10; ++move) {
        dGeomSetPosition(g, p.x(), p.y(), p.z());
        const int na = fast.collide(g, 64, a.data(), sizeof(dContactGeom));
        const int nb = plain.collide(g, 64, b.data(), sizeof(dContactGeom));
        ASSERT_EQ(na, nb) << "shape " << shape << " move " << move;
        for (int i = 0; i < na; ++i) {
          for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a[i].pos[k], b[i].pos[k]);
            EXPECT_EQ(a[i].normal[k], b[i].normal[k]);
          }
          EXPECT_EQ(a[i].depth, b[i].depth);
        }
        touching += na > 0;
        p += 0.004 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      }
      dGeomDestroy(g);
    }
    // The poses must exercise contacts, and the pre-test must actually skip leaves.
    EXPECT_GT(touching, 300);
    EXPECT_LT(fast.stats().leaves_tested, plain.stats().leaves_tested);
  }
}

// A flat floor is a grid of leaves; a belt box resting across a seam got contacts at the seam
// instead of its own corners. With coplanar leaves merged it gets its four corners, as on a
// single leaf.
TEST(OctreeTerrain, MergedCoplanarLeavesGiveTheFootprintCorners) {
  ensureOdeThread();
  const auto map = test::world("flat");
  dGeomID box = dCreateBox(nullptr, 0.27, 0.12, 0.1);
  // Across the x = 2.0 seam of the floor's leaves, 1 mm deep.
  dGeomSetPosition(box, 2.01, 0.2, 0.049);
  std::vector<dContactGeom> c(64);
  for (int merge = 0; merge < 2; ++merge) {
    OctreeTerrain terrain(map, nullptr);
    terrain.setMergeCoplanarLeaves(merge == 1);
    const int n = terrain.collide(box, 64, c.data(), sizeof(dContactGeom));
    ASSERT_EQ(n, 4);
    int corners = 0;
    for (int i = 0; i < n; ++i) {
      const bool x_end =
          std::abs(c[i].pos[0] - 1.875) < 1e-9 || std::abs(c[i].pos[0] - 2.145) < 1e-9;
      const bool y_end = std::abs(c[i].pos[1] - 0.14) < 1e-9 || std::abs(c[i].pos[1] - 0.26) < 1e-9;
      corners += x_end && y_end;
      EXPECT_NEAR(c[i].depth, 0.001, 1e-9);
    }
    if (merge == 1) {
      EXPECT_EQ(corners, 4);
      EXPECT_EQ(terrain.stats().leaves_tested, 1u);
    } else {
      EXPECT_LT(corners, 4);  // the seam took two of them: what the merge is for
    }
  }
  dGeomDestroy(box);
}

// The normals a grouser-sized box sunk 5 mm into the terrain's top at (x, 0) gets.
std::vector<Eigen::Vector3d> grouserNormals(OctreeTerrain& terrain, double x,
                                            OctreeTerrain::NormalMode mode) {
  double top = -1.0;
  for (double z = 2.0; z > -0.5; z -= 0.005) {
    if (terrain.occupied({x, 0.0, z})) {
      top = z;
      break;
    }
  }
  dGeomID grouser = dCreateBox(nullptr, 0.008, 0.097, 0.02);
  dGeomSetPosition(grouser, x, 0.0, top + 0.01 - 0.005);
  terrain.setNormalMode(mode);
  std::vector<dContactGeom> contacts(8);
  const int n = dCollide(grouser, terrain.geom(), static_cast<int>(contacts.size()),
                         contacts.data(), sizeof(dContactGeom));
  dGeomDestroy(grouser);
  std::vector<Eigen::Vector3d> out;
  for (int c = 0; c < n; ++c)
    out.emplace_back(contacts[c].normal[0], contacts[c].normal[1], contacts[c].normal[2]);
  return out;
}

// A grouser on a stair's nosing (a riser of 0.17 m, three cells and more) touches the tread's
// top face there: kSurfaceExceptEdges keeps that face's normal where kSurface takes the
// nosing's 45 degree gradient (mu 0.8 < tan 45: the chain stalled at the first nosing). On the
// voxel staircase of a 30 or 45 degree ramp both give the ramp's normal.
TEST(OctreeTerrain, GrousersTakeTheTreadsFaceAtARealNosingOnly) {
  ensureOdeThread();
  {
    OctreeTerrain terrain(test::world("stairs:n=5,rise=0.17,run=0.28"), nullptr);
    const double nosing = 2.325;  // the middle of the second step's nosing cell (x 2.30-2.35)
    const auto smooth = grouserNormals(terrain, nosing, OctreeTerrain::NormalMode::kSurface);
    const auto edge =
        grouserNormals(terrain, nosing, OctreeTerrain::NormalMode::kSurfaceExceptEdges);
    ASSERT_FALSE(smooth.empty());
    ASSERT_EQ(edge.size(), smooth.size());
    for (size_t c = 0; c < edge.size(); ++c) {
      EXPECT_LT(std::abs(smooth[c].z()), 0.8) << "contact " << c;  // the 45 degree gradient
      EXPECT_GT(std::abs(edge[c].z()), 0.999) << "contact " << c;  // the tread's top face
    }
  }
  for (const char* ramp : {"ramp:angle=30,length=2", "ramp:angle=45,length=2"}) {
    OctreeTerrain terrain(test::world(ramp), nullptr);
    int compared = 0;
    for (double x = 2.1; x < 3.3; x += 0.013) {
      const auto smooth = grouserNormals(terrain, x, OctreeTerrain::NormalMode::kSurface);
      const auto edge = grouserNormals(terrain, x, OctreeTerrain::NormalMode::kSurfaceExceptEdges);
      ASSERT_EQ(edge.size(), smooth.size()) << ramp << " at x " << x;
      for (size_t c = 0; c < edge.size(); ++c, ++compared)
        EXPECT_NEAR((edge[c] - smooth[c]).norm(), 0.0, 1e-12) << ramp << " at x " << x;
    }
    EXPECT_GT(compared, 50) << ramp;
  }
}

}  // namespace
}  // namespace tracked_planner::physics
