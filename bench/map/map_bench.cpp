// Benchmark of the map pipeline (issue 15's performance targets): the real scan and a large
// synthetic scan, each as the planner takes it: PCD read, octree, conditioning, traversability
// graph with the default robot's limits. Single-threaded; the counters are thread CPU time.
//
// Run: `make bench-map` (figures go to bench/RESULTS.md by hand).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/terrain/map_conditioning.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/scan_simulator.h"
#include "tracked_planner/terrain/scan_source.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tp = tracked_planner;
namespace tv = tracked_planner::traversability;

namespace {

// CPU time of this thread (s): the machine is shared, and wall-clock figures move with load.
double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double since(double t0) {
  return cpuNow() - t0;
}

// A map source as a PCD file on disk (the real scan, or a synthetic scan written once).
struct Source {
  std::string pcd;
  double resolution = 0.1;
  std::size_t points = 0;
};

const std::string kRealScan = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";
// About 1.1e6 points: rubble sampled every 1 cm with lidar-like noise, dropout and strays.
const char* kSyntheticScan =
    "scan:spacing=0.01,noise=0.01,dropout=0.1,stray=0.002,seed=3:"
    "builtin:rubble";

const Source* source(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Source>> cache;
  const auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto s = std::make_unique<Source>();
  if (name == "realscan") {
    if (!std::ifstream(kRealScan).good()) return nullptr;
    s->pcd = kRealScan;
    s->resolution = 0.1;
  } else {
    s->pcd = "/tmp/tracked_planner_bench_map_rubble.pcd";
    s->resolution = 0.05;
    const auto cloud = tp::terrain::loadScanCloud(kSyntheticScan);
    pcl::io::savePCDFileBinaryCompressed(s->pcd, cloud);
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::io::loadPCDFile(s->pcd, cloud);
  s->points = cloud.size();
  const Source* raw = s.get();
  cache[name] = std::move(s);
  return raw;
}

const Source* sourceOrSkip(benchmark::State& state, const std::string& name) {
  const Source* s = source(name);
  if (s == nullptr) state.SkipWithError(("missing " + kRealScan).c_str());
  return s;
}

tp::terrain::MapLoadOptions loadOptions(const Source& s, bool condition) {
  tp::terrain::MapLoadOptions options;
  options.resolution = s.resolution;
  options.condition = condition;
  return options;
}

// The graph settings the planner uses: defaults with the default robot's limits.
const tv::TraversabilitySettings& plannerGraphSettings() {
  static const tv::TraversabilitySettings settings = tv::withRobotLimits(
      {}, tp::physics::loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot.yaml").limits);
  return settings;
}

void setPerPoint(benchmark::State& state, const Source& s, double seconds) {
  const double n = static_cast<double>(state.iterations());
  state.counters["points"] = static_cast<double>(s.points);
  state.counters["s_per_1e6_points"] = seconds / n / (static_cast<double>(s.points) * 1e-6);
}

// PCL's PCD reader alone.
void BM_PcdRead(benchmark::State& state, const std::string& name) {
  const Source* s = sourceOrSkip(state, name);
  if (s == nullptr) return;
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::io::loadPCDFile(s->pcd, cloud);
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["points"] = static_cast<double>(s->points);
}

// loadMap without conditioning: header checks, PCL's reader, octree insertion, prune.
void BM_LoadRaw(benchmark::State& state, const std::string& name) {
  const Source* s = sourceOrSkip(state, name);
  if (s == nullptr) return;
  double seconds = 0.0;
  std::size_t leaves = 0;
  for (auto _ : state) {
    const double t0 = cpuNow();
    const auto tree = tp::terrain::loadMap(s->pcd, loadOptions(*s, false));
    seconds += since(t0);
    leaves = tree->getNumLeafNodes();
  }
  setPerPoint(state, *s, seconds);
  state.counters["leaves"] = static_cast<double>(leaves);
}

// conditionMap alone, on a fresh copy of the raw tree each time; `full_median`: the later
// median passes over every column (the reference the incremental ones must equal).
void conditionCase(benchmark::State& state, const std::string& name, bool full_median) {
  const Source* s = sourceOrSkip(state, name);
  if (s == nullptr) return;
  tp::terrain::ConditioningSettings settings;
  settings.incremental_median = !full_median;
  const auto raw = tp::terrain::loadMap(s->pcd, loadOptions(*s, false));
  double seconds = 0.0;
  tp::terrain::ConditioningReport report;
  std::unique_ptr<octomap::OcTree> tree;
  for (auto _ : state) {
    state.PauseTiming();
    tree = std::make_unique<octomap::OcTree>(*raw);  // the last copy is freed here, untimed
    state.ResumeTiming();
    const double t0 = cpuNow();
    report = tp::terrain::conditionMap(*tree, settings);
    seconds += since(t0);
  }
  setPerPoint(state, *s, seconds);
  state.counters["cells_before"] = static_cast<double>(report.cells_before);
  state.counters["cells_after"] = static_cast<double>(report.cells_after);
  state.counters["s_per_1e6_cells"] =
      seconds / static_cast<double>(state.iterations()) / (report.cells_before * 1e-6);
}
void BM_Condition(benchmark::State& state, const std::string& name) {
  conditionCase(state, name, false);
}
void BM_ConditionFullMedian(benchmark::State& state, const std::string& name) {
  conditionCase(state, name, true);
}

// The traversability graph alone, as the planner builds it, on the conditioned map.
void BM_Graph(benchmark::State& state, const std::string& name) {
  const Source* s = sourceOrSkip(state, name);
  if (s == nullptr) return;
  const auto tree = tp::terrain::loadMap(s->pcd, loadOptions(*s, true));
  for (auto _ : state) {
    const auto graph = tv::TraversabilityGraph::build(*tree, plannerGraphSettings());
    benchmark::DoNotOptimize(graph.get());
  }
}

// The whole map pipeline of the planner, with each step's CPU time (ms, mean) as a counter:
// file -> raw octree -> conditioned octree -> traversability graph.
void BM_Pipeline(benchmark::State& state, const std::string& name) {
  const Source* s = sourceOrSkip(state, name);
  if (s == nullptr) return;
  double load = 0.0, condition = 0.0, graph = 0.0;
  std::size_t vertices = 0;
  for (auto _ : state) {
    double t0 = cpuNow();
    const auto tree = tp::terrain::loadMap(s->pcd, loadOptions(*s, false));
    load += since(t0);
    t0 = cpuNow();
    tp::terrain::conditionMap(*tree, {});
    condition += since(t0);
    t0 = cpuNow();
    const auto g = tv::TraversabilityGraph::build(*tree, plannerGraphSettings());
    graph += since(t0);
    vertices = g->numVertices();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["load_ms"] = 1e3 * load / n;
  state.counters["condition_ms"] = 1e3 * condition / n;
  state.counters["graph_ms"] = 1e3 * graph / n;
  state.counters["total_ms"] = 1e3 * (load + condition + graph) / n;
  state.counters["vertices"] = static_cast<double>(vertices);
  setPerPoint(state, *s, load + condition);
}

}  // namespace

#define TP_MAP_BENCH(fn, world, iterations)         \
  BENCHMARK_CAPTURE(fn, world, std::string(#world)) \
      ->Unit(benchmark::kMillisecond)               \
      ->Iterations(iterations)

TP_MAP_BENCH(BM_PcdRead, realscan, 10);
TP_MAP_BENCH(BM_LoadRaw, realscan, 10);
TP_MAP_BENCH(BM_Condition, realscan, 10);
TP_MAP_BENCH(BM_ConditionFullMedian, realscan, 10);
TP_MAP_BENCH(BM_Graph, realscan, 5);
TP_MAP_BENCH(BM_Pipeline, realscan, 5);
TP_MAP_BENCH(BM_PcdRead, rubble, 3);
TP_MAP_BENCH(BM_LoadRaw, rubble, 3);
TP_MAP_BENCH(BM_Condition, rubble, 3);
TP_MAP_BENCH(BM_ConditionFullMedian, rubble, 3);
TP_MAP_BENCH(BM_Pipeline, rubble, 2);

BENCHMARK_MAIN();
