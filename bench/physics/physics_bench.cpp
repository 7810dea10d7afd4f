// Physics benchmark (`make bench-physics`): real-time factor of both track models on flat and
// rubble with 20/40/80 elements per track, snapshot size, and the cost of a terrain query on
// maps from 10^3 to 10^6 occupied leaves. Prints a Markdown report on stdout.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "tracked_planner/physics/octree_terrain.h"
#include "tracked_planner/physics/ode_runtime.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/terrain/builtin_worlds.h"

using namespace tracked_planner;
using namespace tracked_planner::physics;

namespace {

using Clock = std::chrono::steady_clock;

// CPU time of this thread (s): on a shared machine the wall clock also counts the time other
// processes hold the core, the thread's CPU time only what the simulation costs.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Run {
  double rtf = 0.0;       // simulated time / CPU time
  double wall_rtf = 0.0;  // simulated time / wall time
  double ms_per_step = 0.0;
  double contacts = 0.0;
  size_t snapshot_bytes = 0;
};

// Steps only (placement and settling excluded), on one core.
Run measure(const std::shared_ptr<const octomap::OcTree>& map, ModelType model, int elements,
            double x0, double seconds,
            int surface_iterations = WorldSettings().surface_iterations) {
  VehicleParams vp;
  vp.track.element_count = elements;
  WorldSettings ws;
  ws.surface_iterations = surface_iterations;
  Simulation sim(map, vp, model, ws);
  sim.placeRobot(x0, 0.0, 0.0, 0.0);
  sim.setTrackSpeeds(0.5, 0.4);
  const int steps = static_cast<int>(seconds / sim.stepTime());
  long contacts = 0;
  const auto t0 = Clock::now();
  const double c0 = cpuSeconds();
  for (int i = 0; i < steps; ++i) {
    sim.step();
    contacts += sim.lastStepContacts();
  }
  const double cpu = cpuSeconds() - c0;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  Run r;
  r.rtf = steps * sim.stepTime() / cpu;
  r.wall_rtf = steps * sim.stepTime() / wall;
  r.ms_per_step = 1e3 * cpu / steps;
  r.contacts = static_cast<double>(contacts) / steps;
  r.snapshot_bytes = sim.snapshotSize() * sizeof(double);
  return r;
}

// A rough height field of side n columns, `layers` voxels deep, never pruned: about
// n * n * layers occupied leaves.
std::shared_ptr<octomap::OcTree> roughField(int n, int layers, double res, unsigned seed) {
  auto tree = std::make_shared<octomap::OcTree>(res);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> bump(0, 2);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int top = bump(rng);
      for (int k = -layers + 1 + top; k <= top; ++k) {
        tree->updateNode(
            octomap::point3d((i - n / 2 + 0.5) * res, (j - n / 2 + 0.5) * res, (k - 0.5) * res),
            true, true);
      }
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

// Mean time of colliding one track-element-sized box resting on the field.
void terrainQueries() {
  ensureOdeThread();
  std::printf("\n### Terrain geom: one element box against the octree\n\n");
  std::printf(
      "| occupied leaves | tree build (s) | query (CPU us) | leaves in box / query | "
      "collided / query |\n|---:|---:|---:|---:|---:|\n");
  for (int n : {20, 100, 316}) {
    const auto b0 = Clock::now();
    const auto tree = roughField(n, 10, 0.05, 1);
    const double build = std::chrono::duration<double>(Clock::now() - b0).count();
    OctreeTerrain terrain(tree, nullptr);
    dGeomID box = dCreateBox(nullptr, 0.04, 0.12, 0.035);
    dContactGeom contacts[16];
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-0.4 * n * 0.05, 0.4 * n * 0.05);
    const int queries = 20000;
    const double t0 = cpuSeconds();
    for (int q = 0; q < queries; ++q) {
      dGeomSetPosition(box, u(rng), u(rng), 0.1);
      dCollide(box, terrain.geom(), 16, contacts, sizeof(dContactGeom));
    }
    const double us = 1e6 * (cpuSeconds() - t0) / queries;
    std::printf("| %zu | %.2f | %.2f | %.1f | %.1f |\n", tree->getNumLeafNodes(), build, us,
                static_cast<double>(terrain.stats().leaves_visited) / queries,
                static_cast<double>(terrain.stats().leaves_tested) / queries);
    dGeomDestroy(box);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const auto flat = terrain::makeBuiltinWorld("flat", 0.05).tree;
  const auto rubble = terrain::makeBuiltinWorld("rubble", 0.05).tree;
  std::printf(
      "### Real-time factor (%.0f s simulated per run, one core, step %.3f s, %d iterations "
      "chain / %d surface)\n\n",
      seconds, WorldSettings().step, WorldSettings().iterations,
      WorldSettings().surface_iterations);
  std::printf(
      "| model | world | elements/track | real-time factor (CPU) | (wall) | CPU ms/step | "
      "contacts/step | snapshot bytes |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
  double chain40[2] = {0, 0}, surface[2] = {0, 0};
  for (int w = 0; w < 2; ++w) {
    const auto& map = w == 0 ? flat : rubble;
    const char* name = w == 0 ? "flat" : "rubble";
    // On rubble the robot starts just before the field (x = 2 m) and drives into it.
    const double x0 = w == 0 ? 0.0 : 1.2;
    for (int n : {20, 40, 80}) {
      const Run r = measure(map, ModelType::kChain, n, x0, seconds);
      if (n == 40) chain40[w] = r.rtf;
      std::printf("| chain | %s | %d | %.1f | %.1f | %.3f | %.0f | %zu |\n", name, n, r.rtf,
                  r.wall_rtf, r.ms_per_step, r.contacts, r.snapshot_bytes);
      std::fflush(stdout);
    }
    const Run s = measure(map, ModelType::kSurface, 40, x0, seconds);
    surface[w] = s.rtf;
    std::printf("| surface | %s | - | %.1f | %.1f | %.3f | %.0f | %zu |\n", name, s.rtf, s.wall_rtf,
                s.ms_per_step, s.contacts, s.snapshot_bytes);
    // The same with the chain's iteration count, for comparison (the setting before it had
    // its own).
    const Run s40 = measure(map, ModelType::kSurface, 40, x0, seconds, WorldSettings().iterations);
    std::printf("| surface, %d iterations | %s | - | %.1f | %.1f | %.3f | %.0f | %zu |\n",
                WorldSettings().iterations, name, s40.rtf, s40.wall_rtf, s40.ms_per_step,
                s40.contacts, s40.snapshot_bytes);
    std::fflush(stdout);
  }
  std::printf("\nsurface / chain(2x40) speed-up (CPU): flat %.1fx, rubble %.1fx\n",
              surface[0] / chain40[0], surface[1] / chain40[1]);
  terrainQueries();
  return 0;
}
