// Benchmark of the terrain heuristic (issue 4): per pipeline stage, Dijkstra per vertex, and h
// queries, on the real scan at 0.1 m and a builtin 40 x 40 m world at 0.05 m. Single-threaded.
// Also the alternatives the design rejected (PCL kd-tree normals and lookup), for comparison.
//
// Run: `make bench-heuristic` (figures go to bench/RESULTS.md by hand).

#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tp = tracked_planner;
namespace tv = tracked_planner::traversability;

namespace {

struct World {
  std::shared_ptr<octomap::OcTree> tree;
  Eigen::Vector3d goal;
  std::shared_ptr<const tv::TraversabilityGraph> graph;
  std::unique_ptr<tv::Heuristic> heuristic;
  std::vector<Eigen::Vector3d> contact;  // seeded query sets, fixed per world
  std::vector<Eigen::Vector3d> mixed;
};

const std::string kRealScan = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";

// Builds (once) the named world: "realscan", "flat40" or "rescue".
World* world(const std::string& name) {
  static std::map<std::string, std::unique_ptr<World>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  auto w = std::make_unique<World>();
  if (name == "realscan") {
    if (!std::ifstream(kRealScan).good()) return nullptr;
    tp::terrain::MapLoadOptions options;
    options.resolution = 0.1;
    w->tree = tp::terrain::loadMap(kRealScan, options);
    w->goal = {10.0, -5.0, -0.3};
  } else if (name == "flat40") {
    auto b = tp::terrain::makeBuiltinWorld("flat:xmin=-20,xmax=20,ymin=-20,ymax=20", 0.05);
    w->tree = b.tree;
    w->goal = b.goal;
  } else {
    auto b = tp::terrain::makeBuiltinWorld(name, 0.05);
    w->tree = b.tree;
    w->goal = b.goal;
  }
  w->graph = tv::TraversabilityGraph::build(*w->tree);
  w->heuristic = std::make_unique<tv::Heuristic>(w->graph, w->goal, 0.3);

  // Queries, seeded. "contact": ground-contact points as the planner sends them (a traversable
  // vertex moved up to 0.3 m horizontally and 0.05 m vertically). "mixed": 80 % such a vertex moved
  // up to 0.3 m in every axis, 20 % anywhere in the map's box.
  std::mt19937 rng(12345);
  const auto& pos = w->graph->lookup().points();  // traversable vertices
  std::uniform_int_distribution<size_t> pick(0, pos.size() - 1);
  std::uniform_real_distribution<double> noise(-0.3, 0.3), small(-0.05, 0.05);
  double min[3], max[3];
  w->tree->getMetricMin(min[0], min[1], min[2]);
  w->tree->getMetricMax(max[0], max[1], max[2]);
  for (int i = 0; i < 8192; ++i) {
    const Eigen::Vector3d v = pos[pick(rng)].cast<double>();
    w->contact.push_back(v + Eigen::Vector3d(noise(rng), noise(rng), small(rng)));
  }
  for (int i = 0; i < 8192; ++i) {
    if (i % 5 != 4) {
      const Eigen::Vector3d v = pos[pick(rng)].cast<double>();
      w->mixed.push_back(v + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    } else {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k)
        p[k] = std::uniform_real_distribution<double>(min[k], max[k])(rng);
      w->mixed.push_back(p);
    }
  }
  World* raw = w.get();
  cache[name] = std::move(w);
  return raw;
}

World* worldOrSkip(benchmark::State& state, const std::string& name) {
  World* w = world(name);
  if (w == nullptr) state.SkipWithError(("missing " + kRealScan).c_str());
  return w;
}

// The whole per-map pipeline plus one goal, with the stage times as counters (ms, mean).
void BM_Pipeline(benchmark::State& state, const std::string& name) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  tv::StageTimings sum;
  size_t vertices = 0, edges = 0;
  for (auto _ : state) {
    auto g = tv::TraversabilityGraph::build(*w->tree);
    tv::Heuristic h(g, w->goal, 0.3);
    const auto t = h.timings();
    sum.surface += t.surface;
    sum.normals += t.normals;
    sum.classify += t.classify;
    sum.graph += t.graph;
    sum.kdtree += t.kdtree;
    sum.dijkstra += t.dijkstra;
    sum.total += t.total;
    vertices = g->numVertices();
    edges = g->numEdges();
    benchmark::DoNotOptimize(h.labels().data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["surface_ms"] = 1e3 * sum.surface / n;
  state.counters["normals_ms"] = 1e3 * sum.normals / n;
  state.counters["classify_ms"] = 1e3 * sum.classify / n;
  state.counters["graph_ms"] = 1e3 * sum.graph / n;
  state.counters["kdtree_ms"] = 1e3 * sum.kdtree / n;
  state.counters["dijkstra_ms"] = 1e3 * sum.dijkstra / n;
  state.counters["total_ms"] = 1e3 * sum.total / n;
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["edges"] = static_cast<double>(edges);
}

// Dijkstra alone (Boost.Graph on the CSR graph) from the goal vertex.
void BM_Dijkstra(benchmark::State& state, const std::string& name) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  const auto& graph = w->graph->graph();
  const std::vector<uint32_t> sources{w->heuristic->goalVertex()};
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto labels = tv::computeCostToGo(graph, sources);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(labels.data());
  }
  // CPU time per vertex (rate counters use CPU time; robust to other load on the machine),
  // and the wall-clock figure next to it.
  const auto per = benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;
  const double vertices = static_cast<double>(graph.numVertices());
  const double reached = static_cast<double>(w->heuristic->numReachable());
  state.counters["cpu_s_per_vertex"] = benchmark::Counter(vertices, per);
  state.counters["cpu_s_per_reached"] = benchmark::Counter(reached, per);
  state.counters["wall_us_per_vertex"] =
      1e6 * seconds / static_cast<double>(state.iterations()) / vertices;
  state.counters["vertices"] = static_cast<double>(graph.numVertices());
  state.counters["reached"] = static_cast<double>(w->heuristic->numReachable());
}

const std::vector<Eigen::Vector3d>& querySet(const World& w, const std::string& set) {
  return set == "contact" ? w.contact : w.mixed;
}

// h(p) one query at a time (what the control sampler does).
void BM_Query(benchmark::State& state, const std::string& name, const std::string& set) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  const tv::Heuristic& h = *w->heuristic;
  const auto& q = querySet(*w, set);
  size_t i = 0, unknown = 0;
  for (auto _ : state) {
    const double v = h.h(q[i]);
    unknown += tv::Heuristic::isUnknown(v) ? 1 : 0;
    benchmark::DoNotOptimize(v);
    i = (i + 1) & 8191;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["unknown_fraction"] =
      static_cast<double>(unknown) / static_cast<double>(state.iterations());
}

// The kd-tree alone (no grid fast path), for comparison.
void BM_QueryKdTreeOnly(benchmark::State& state, const std::string& name, const std::string& set) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  const auto& lookup = w->graph->lookup();
  const double t = w->graph->settings().lookup_max_distance;
  const auto& q = querySet(*w, set);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lookup.nearest(q[i], t));
    i = (i + 1) & 8191;
  }
  state.SetItemsProcessed(state.iterations());
}

// The batch query over 8192 points.
void BM_BatchQuery(benchmark::State& state, const std::string& name, const std::string& set) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  const auto& q = querySet(*w, set);
  std::vector<double> out(q.size());
  for (auto _ : state) {
    w->heuristic->h(q.data(), q.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(q.size()));
}

pcl::PointCloud<pcl::PointXYZ>::Ptr surfaceCloud(const World& w) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : w.graph->positions())
    cloud->push_back({p.x(), p.y(), p.z()});
  return cloud;
}

// Rejected alternative: pcl::NormalEstimation with a kd-tree radius search.
void BM_NormalsPclKdTree(benchmark::State& state, const std::string& name) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  const auto cloud = surfaceCloud(*w);
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setRadiusSearch(w->graph->settings().normal_radius);
    ne.setViewPoint(0.0F, 0.0F, 1e6F);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    benchmark::DoNotOptimize(normals.data());
  }
  state.counters["grid_normals_ms"] = 1e3 * w->graph->timings().normals;
}

// Rejected alternative: pcl::KdTreeFLANN nearest neighbour with the same threshold (mixed set).
void BM_QueryPclKdTree(benchmark::State& state, const std::string& name) {
  World* w = worldOrSkip(state, name);
  if (w == nullptr) return;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : w->graph->lookup().points())
    cloud->push_back({p.x(), p.y(), p.z()});
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const float max_d2 = static_cast<float>(std::pow(w->graph->settings().lookup_max_distance, 2));
  pcl::Indices idx(1);
  std::vector<float> d2(1);
  size_t i = 0;
  for (auto _ : state) {
    const auto& q = w->mixed[i];
    const pcl::PointXYZ p(static_cast<float>(q.x()), static_cast<float>(q.y()),
                          static_cast<float>(q.z()));
    const bool hit = tree.nearestKSearch(p, 1, idx, d2) == 1 && d2[0] <= max_d2;
    benchmark::DoNotOptimize(hit);
    i = (i + 1) & 8191;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_Pipeline, realscan, std::string("realscan"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_Pipeline, flat40, std::string("flat40"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_Pipeline, rescue, std::string("rescue"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_Dijkstra, realscan, std::string("realscan"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Dijkstra, flat40, std::string("flat40"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Query, realscan_contact, std::string("realscan"), std::string("contact"));
BENCHMARK_CAPTURE(BM_Query, realscan_mixed, std::string("realscan"), std::string("mixed"));
BENCHMARK_CAPTURE(BM_Query, flat40_contact, std::string("flat40"), std::string("contact"));
BENCHMARK_CAPTURE(BM_Query, flat40_mixed, std::string("flat40"), std::string("mixed"));
BENCHMARK_CAPTURE(BM_QueryKdTreeOnly, realscan_contact, std::string("realscan"),
                  std::string("contact"));
BENCHMARK_CAPTURE(BM_QueryKdTreeOnly, realscan_mixed, std::string("realscan"),
                  std::string("mixed"));
BENCHMARK_CAPTURE(BM_QueryKdTreeOnly, flat40_contact, std::string("flat40"),
                  std::string("contact"));
BENCHMARK_CAPTURE(BM_QueryKdTreeOnly, flat40_mixed, std::string("flat40"), std::string("mixed"));
BENCHMARK_CAPTURE(BM_BatchQuery, realscan_contact, std::string("realscan"), std::string("contact"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BatchQuery, flat40_contact, std::string("flat40"), std::string("contact"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_NormalsPclKdTree, realscan, std::string("realscan"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_QueryPclKdTree, realscan, std::string("realscan"));

BENCHMARK_MAIN();
