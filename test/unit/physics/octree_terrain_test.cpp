#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

}  // namespace
}  // namespace tracked_planner::physics
