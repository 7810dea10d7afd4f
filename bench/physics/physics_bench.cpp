// Physics benchmark (`make bench-physics`): real-time factor of both track models for both
// shipped robots (four flippers, flipper-less) on flat, rubble and stairs side by side, the
// flipper-less chain with 20/40/80 elements per track, the cost per link and substep, snapshot
// size, and the cost of a terrain query on maps from 10^3 to 10^6 occupied leaves. Prints a
// Markdown report on stdout.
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
#include "tracked_planner/physics/robot_config.h"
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
  int links = 0;     // chain elements of all loops
  int substeps = 1;  // ODE steps per step
};

int chainLinks(const VehicleParams& vp) {
  return 2 * vp.track.element_count + vp.flipperCount() * vp.flipper.element_count;
}

// Steps only (placement and settling excluded), on one core.
Run measure(const std::shared_ptr<const octomap::OcTree>& map, const RobotConfig& robot,
            ModelType model, double x0, double seconds, double left = 0.5, double right = 0.4) {
  Simulation sim(map, robot.vehicle, model, robot.world);
  sim.placeRobot(x0, 0.0, 0.0, 0.0);
  sim.setTrackSpeeds(left, right);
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
  r.links = model == ModelType::kChain ? chainLinks(robot.vehicle) : 0;
  r.substeps = model == ModelType::kChain ? robot.world.chain_substeps : 1;
  return r;
}

RobotConfig shipped(const std::string& name) {
  return loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/" + name);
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
  struct World {
    const char* name;
    std::shared_ptr<const octomap::OcTree> map;
    double x0;  // rubble and stairs: the robot starts before the feature (x = 2 m)
    double left, right;
  };
  const std::vector<World> worlds{
      {"flat", terrain::makeBuiltinWorld("flat", 0.05).tree, 0.0, 0.5, 0.4},
      {"rubble", terrain::makeBuiltinWorld("rubble", 0.05).tree, 1.2, 0.5, 0.4},
      {"stairs", terrain::makeBuiltinWorld("stairs:n=5,rise=0.17,run=0.28", 0.05).tree, 0.5, 0.4,
       0.4},
  };
  struct Robot {
    const char* name;
    RobotConfig config;
  };
  const std::vector<Robot> robots{{"flippers", shipped("robot.yaml")},
                                  {"flipper-less", shipped("robot_flipperless.yaml")}};
  std::printf(
      "### Real-time factor (%.0f s simulated per run, one core, shipped robots side by side)\n\n",
      seconds);
  std::printf(
      "| robot | model | world | links | substeps | real-time factor (CPU) | (wall) | CPU ms/step "
      "| us per link and substep | contacts/step | snapshot bytes |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const World& w : worlds) {
    for (const Robot& robot : robots) {
      for (ModelType model : {ModelType::kSurface, ModelType::kChain}) {
        const Run r = measure(w.map, robot.config, model, w.x0, seconds, w.left, w.right);
        const double per_link = r.links > 0 ? 1e3 * r.ms_per_step / (r.links * r.substeps) : 0.0;
        std::printf("| %s | %s | %s | %d | %d | %.1f | %.1f | %.3f | %s | %.0f | %zu |\n",
                    robot.name, toString(model).c_str(), w.name, r.links, r.substeps, r.rtf,
                    r.wall_rtf, r.ms_per_step,
                    r.links > 0 ? std::to_string(per_link).substr(0, 5).c_str() : "-", r.contacts,
                    r.snapshot_bytes);
        std::fflush(stdout);
      }
    }
  }
  std::printf("\n### Flipper-less chain by elements per track (flat and rubble)\n\n");
  std::printf(
      "| world | elements/track | real-time factor (CPU) | CPU ms/step |\n|---|---:|---:|---:|\n");
  for (int wi = 0; wi < 2; ++wi) {
    for (int n : {20, 40, 80}) {
      RobotConfig robot = robots[1].config;
      robot.vehicle.track.element_count = n;
      const Run r = measure(worlds[wi].map, robot, ModelType::kChain, worlds[wi].x0, seconds);
      std::printf("| %s | %d | %.1f | %.3f |\n", worlds[wi].name, n, r.rtf, r.ms_per_step);
      std::fflush(stdout);
    }
  }
  terrainQueries();
  return 0;
}
