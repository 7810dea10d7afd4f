// Physics benchmark (`make bench-physics`): real-time factor of both track models for both
// shipped robots (four flippers, flipper-less; the flippered chain also with the loop-block
// solver at 4 substeps beside QuickStep's 6) on flat, rubble, stairs and scanned floors (a
// simulated lidar scan of flat ground, conditioned as the planner loads sensor maps, and the
// shared real scan when present) side by side, the terrain queries per step, the flipper-less
// chain with 20/40/80 elements per track, the cost per link and substep, snapshot size, the
// traction each model delivers against a riser, and the cost of a terrain query on maps from
// 10^3 to 10^6 occupied leaves. Prints a Markdown report on stdout.
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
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
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/surface_placement.h"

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
  double queries = 0.0;  // terrain geom queries per step (robot geoms near the map)
  double leaves = 0.0;   // leaves (or merged boxes) in the query boxes per step
  double tested = 0.0;   // of those, handed to ODE's colliders per step
  size_t snapshot_bytes = 0;
  int links = 0;     // chain elements of all loops
  int substeps = 1;  // ODE steps per step
};

int chainLinks(const VehicleParams& vp) {
  return 2 * vp.track.element_count + vp.flipperCount() * vp.flipper.element_count;
}

// Steps only (placement and settling excluded), on one core. The robot is put on the surface
// nearest z = 0 at (x0, y0) as the planner places a start. `warm`: the same drive is simulated
// once untimed and restored, so the terrain's per-leaf normals and leaf lists are cached as in
// a plan, whose propagations cover the same ground again and again.
Run measure(const std::shared_ptr<const octomap::OcTree>& map, const RobotConfig& robot,
            ModelType model, double x0, double seconds, double left = 0.5, double right = 0.4,
            double y0 = 0.0, bool warm = false) {
  Simulation sim(map, robot.vehicle, model, robot.world);
  const double z0 = terrain::placeOnSurface(*map, Eigen::Vector3d(x0, y0, 0.0), {}).position.z();
  sim.placeRobot(x0, y0, z0, 0.0);
  sim.setTrackSpeeds(left, right);
  const int steps = static_cast<int>(seconds / sim.stepTime());
  if (warm) {
    const std::vector<double> start = sim.snapshot();
    for (int i = 0; i < steps; ++i)
      sim.step();
    sim.restore(start.data());
  }
  long contacts = 0;
  const OctreeTerrain::Stats q0 = sim.terrain().stats();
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
  const OctreeTerrain::Stats& q1 = sim.terrain().stats();
  r.queries = static_cast<double>(q1.queries - q0.queries) / steps;
  r.leaves = static_cast<double>(q1.leaves_visited - q0.leaves_visited) / steps;
  r.tested = static_cast<double>(q1.leaves_tested - q0.leaves_tested) / steps;
  r.snapshot_bytes = sim.snapshotSize() * sizeof(double);
  r.links = model == ModelType::kChain ? chainLinks(robot.vehicle) : 0;
  r.substeps = sim.substeps();
  return r;
}

// Traction against a riser: the robot drives into a 0.5 m step (its front flippers raised
// against it hold it off the riser) until every track slips, then the floor's friction over the
// floor's load, from the solved contact forces over two seconds. The material's mu along the track
// bounds it.
void traction(const char* name, const RobotConfig& robot, bool chain_only) {
  const auto map =
      std::shared_ptr<const octomap::OcTree>(terrain::makeBuiltinWorld("step:h=0.5", 0.05).tree);
  for (ModelType model : {ModelType::kSurface, ModelType::kChain}) {
    if (chain_only && model != ModelType::kChain) continue;
    Simulation sim(map, robot.vehicle, model, robot.world);
    sim.setFlipperTargets(1.2, 0.0);
    sim.placeRobot(1.0, 0.0, 0.0, 0.0);
    sim.setTrackSpeeds(0.4, 0.4);
    sim.run(4.0);
    sim.setRecordContactForces(true);
    sim.run(2.0);
    Eigen::Vector3d floor = Eigen::Vector3d::Zero();
    const double floor_top = 0.03;  // contacts on the floor, not on the riser or the step
    for (const ContactForce& c : sim.contactForces()) {
      if (!c.other && c.position.z() < floor_top) floor += c.force;
    }
    const int ode_steps = static_cast<int>(std::lround(2.0 / sim.stepTime())) * sim.substeps();
    floor /= ode_steps;
    std::printf("| %s | %s | %.1f | %.1f | %.3f | %.2f |\n", name, toString(model).c_str(),
                floor.z(), floor.x(), floor.x() / floor.z(), robot.world.track_terrain.mu);
    std::fflush(stdout);
  }
}

RobotConfig shipped(const std::string& name) {
  return loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/" + name);
}

// A sensor map as the planner's commands load it (voxelised, conditioned).
std::shared_ptr<const octomap::OcTree> sensorMap(const std::string& source, double resolution) {
  terrain::MapLoadOptions options;
  options.resolution = resolution;
  options.condition = true;
  return terrain::loadMap(source, options);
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
  // bench_physics [SECONDS [WORLD [MODEL [REPEATS]]]]: a world name part and a model keep only
  // those runs of the first table, and skip the rest; REPEATS runs each that often (a profile of
  // the steps: the worlds are only some metres wide) and reports the last. WORLD `traction`
  // runs the traction table alone.
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const std::string only_world = argc > 2 ? argv[2] : "";
  const std::string only_model = argc > 3 ? argv[3] : "";
  const int repeats = argc > 4 ? std::max(1, std::atoi(argv[4])) : 1;
  struct World {
    std::string name;
    std::function<std::shared_ptr<const octomap::OcTree>()> make;  // built when first run
    double x0;  // rubble and stairs: the robot starts before the feature (x = 2 m)
    double left, right;
    double y0 = 0.0;
    std::shared_ptr<const octomap::OcTree> built = nullptr;
    const std::shared_ptr<const octomap::OcTree>& map() {
      if (!built) built = make();
      return built;
    }
  };
  const auto builtin = [](const std::string& spec) {
    return [spec] {
      return std::shared_ptr<const octomap::OcTree>(terrain::makeBuiltinWorld(spec, 0.05).tree);
    };
  };
  const auto sensor = [](const std::string& source, double resolution) {
    return [source, resolution] { return sensorMap(source, resolution); };
  };
  std::vector<World> worlds{
      {"flat", builtin("flat"), 0.0, 0.5, 0.4},
      {"rubble", builtin("rubble"), 1.2, 0.5, 0.4},
      {"stairs", builtin("stairs:n=5,rise=0.17,run=0.28"), 0.5, 0.4, 0.4},
      // The scanned twins' scan (planning/scenarios.cpp) and the acceptance's noisiest floor.
      {"flat scan 10 mm", sensor("scan:noise=0.01,dropout=0.1,seed=1:builtin:flat", 0.05), 0.0, 0.5,
       0.4},
      {"flat scan 20 mm", sensor("scan:noise=0.02,dropout=0.1,seed=1:builtin:flat", 0.05), 0.0, 0.5,
       0.4},
  };
  // The shared real scan at 0.1 m from open ground at (2, 0) (issue 15's start).
  const std::string real_scan = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";
  if (access(real_scan.c_str(), R_OK) == 0) {
    worlds.push_back({"real scan 0.1 m", sensor(real_scan, 0.1), 2.0, 0.5, 0.4});
  } else {
    std::fprintf(stderr, "bench_physics: %s absent, no real-scan rows\n", real_scan.c_str());
  }
  struct Robot {
    const char* name;
    RobotConfig config;
    bool chain_only = false;  // a chain solver variant: its surface rows are the robot's own
  };
  // The flippered chain stepped by ODE's QuickStep at the 6 substeps it needs for the
  // pretension, beside the shipped loop-block solver's 4.
  RobotConfig quickstep = shipped("robot.yaml");
  quickstep.world.chain_solver = "quickstep";
  quickstep.world.chain_substeps = 6;
  const std::vector<Robot> robots{{"flippers", shipped("robot.yaml")},
                                  {"flippers, QuickStep 6 x 20", quickstep, true},
                                  {"flipper-less", shipped("robot_flipperless.yaml")}};
  // The flipper-less robot rears up the riser and falls back: only the flippered one's.
  const auto tractionTable = [&robots](const Robot& robot) {
    std::printf(
        "\n### Traction against a riser (tracks slipping: floor friction over floor load)\n\n");
    std::printf("| robot | model | floor load (N) | floor friction (N) | ratio | mu |\n");
    std::printf("|---|---|---:|---:|---:|---:|\n");
    traction(robot.name, robot.config, false);
    traction(robots[1].name, robots[1].config, true);
  };
  if (only_world == "traction") {
    tractionTable(robots[0]);
    return 0;
  }
  std::printf(
      "### Real-time factor (%.0f s simulated per run, one core, shipped robots side by side)\n\n",
      seconds);
  std::printf(
      "| robot | model | world | links | substeps | real-time factor (CPU) | (wall) | CPU ms/step "
      "| us per link and substep | contacts/step | terrain queries/step | leaves/step | "
      "collided/step | snapshot bytes |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (World& w : worlds) {
    if (w.name.find(only_world) == std::string::npos) continue;
    for (const Robot& robot : robots) {
      for (ModelType model : {ModelType::kSurface, ModelType::kChain}) {
        if (!only_model.empty() && toString(model) != only_model) continue;
        if (robot.chain_only && model != ModelType::kChain) continue;
        Run r;
        for (int i = 0; i < repeats; ++i)
          r = measure(w.map(), robot.config, model, w.x0, seconds, w.left, w.right, w.y0);
        const double per_link = r.links > 0 ? 1e3 * r.ms_per_step / (r.links * r.substeps) : 0.0;
        std::printf(
            "| %s | %s | %s | %d | %d | %.1f | %.1f | %.3f | %s | %.0f | %.0f | %.0f | %.0f | %zu "
            "|\n",
            robot.name, toString(model).c_str(), w.name.c_str(), r.links, r.substeps, r.rtf,
            r.wall_rtf, r.ms_per_step,
            r.links > 0 ? std::to_string(per_link).substr(0, 5).c_str() : "-", r.contacts,
            r.queries, r.leaves, r.tested, r.snapshot_bytes);
        std::fflush(stdout);
      }
    }
  }
  if (!only_world.empty() || !only_model.empty()) return 0;
  std::printf(
      "\n### Surface model, cold and warm (the same drive simulated once before: normals and "
      "leaf lists cached, as in a plan)\n\n");
  std::printf(
      "| robot | world | real-time factor cold (CPU) | warm (CPU) | CPU ms/step cold | warm "
      "|\n|---|---|---:|---:|---:|---:|\n");
  for (World& w : worlds) {
    if (w.name != "flat" && w.name.find("scan") == std::string::npos) continue;
    for (const Robot& robot : robots) {
      if (robot.chain_only) continue;
      const Run cold =
          measure(w.map(), robot.config, ModelType::kSurface, w.x0, seconds, w.left, w.right, w.y0);
      const Run warm = measure(w.map(), robot.config, ModelType::kSurface, w.x0, seconds, w.left,
                               w.right, w.y0, true);
      std::printf("| %s | %s | %.1f | %.1f | %.3f | %.3f |\n", robot.name, w.name.c_str(), cold.rtf,
                  warm.rtf, cold.ms_per_step, warm.ms_per_step);
      std::fflush(stdout);
    }
  }
  std::printf("\n### Flipper-less chain by elements per track (flat and rubble)\n\n");
  std::printf(
      "| world | elements/track | real-time factor (CPU) | CPU ms/step |\n|---|---:|---:|---:|\n");
  for (int wi = 0; wi < 2; ++wi) {
    for (int n : {20, 40, 80}) {
      RobotConfig robot = robots[2].config;
      robot.vehicle.track.element_count = n;
      const Run r = measure(worlds[wi].map(), robot, ModelType::kChain, worlds[wi].x0, seconds);
      std::printf("| %s | %d | %.1f | %.3f |\n", worlds[wi].name.c_str(), n, r.rtf, r.ms_per_step);
      std::fflush(stdout);
    }
  }
  tractionTable(robots[0]);
  terrainQueries();
  return 0;
}
