#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_parsing.h"
#include "cli/commands.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::cli {
namespace {

using traversability::Heuristic;
using traversability::TerrainClass;

struct HeuristicArgs {
  std::string map;
  std::string goal;
  std::string start;
  std::string samples;
  std::string png;
  std::string csv;
  std::string config;
  std::string robot_config = configPath("robot.yaml");
  double goal_radius = 0.3;
  double resolution = 0.05;
  bool json = false;
  bool raw = false;
};

Eigen::Vector3d parsePoint(const std::string& text, const std::string& what) {
  const auto v = parseNumbers(text, 3, what);
  return {v[0], v[1], v[2]};
}

nlohmann::json pointJson(const Eigen::Vector3d& p) {
  return {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}};
}

// JSON has no infinity or NaN: unknown and unreachable both print as null (contract).
nlohmann::json valueJson(double h) {
  return std::isfinite(h) ? nlohmann::json(h) : nlohmann::json(nullptr);
}

std::string stateOf(double h) {
  return Heuristic::isUnknown(h) ? "unknown" : std::isinf(h) ? "unreachable" : "finite";
}

std::string describeH(double h) {
  if (Heuristic::isUnknown(h)) return "unknown";
  if (std::isinf(h)) return "unreachable";
  std::ostringstream os;
  os.precision(4);
  os << h;
  return os.str();
}

void writePng(const Heuristic& h, const HeuristicArgs& args, const Eigen::Vector3d* start) {
  const auto& g = h.graph();
  char tmpl[] = "/tmp/tp_heuristic_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw Error(Status::kError, "cannot create a temporary file for the PNG data");
  close(fd);
  const std::string data = tmpl;
  bool multilevel = false;
  {
    std::ofstream out(data, std::ios::binary);
    const auto& pos = g.positions();
    const auto& cls = g.classes();
    for (size_t i = 0; i < pos.size(); ++i) {
      const float row[5] = {pos[i].x(), pos[i].y(), pos[i].z(), static_cast<float>(h.labels()[i]),
                            static_cast<float>(cls[i])};
      out.write(reinterpret_cast<const char*>(row), sizeof(row));
    }
    if (!out) throw Error(Status::kError, "cannot write the PNG data to " + data);
    // Multi-level: some column holds two traversable floors.
    const auto& s = g.surface();
    for (size_t c = 0; c + 1 < s.column_begin.size() && !multilevel; ++c) {
      int floors = 0;
      for (uint32_t i = s.column_begin[c]; i < s.column_begin[c + 1]; ++i) {
        floors += g.attributes().traversable(i) ? 1 : 0;
      }
      multilevel = floors > 1;
    }
  }
  auto csv = [](const Eigen::Vector3d& p) {
    std::ostringstream os;
    os.precision(9);
    os << p.x() << "," << p.y() << "," << p.z();
    return os.str();
  };
  std::string args_line = "--data " + shellQuote(data) + " --out " + shellQuote(args.png) +
                          " --resolution " + std::to_string(g.columns().resolution()) +
                          " --goal=" + shellQuote(csv(h.goal())) + " --title " +
                          shellQuote(args.map);
  if (start != nullptr) args_line += " --start=" + shellQuote(csv(*start));
  if (multilevel) args_line += " --multilevel";
  try {
    runScript("plot_heuristic.py", args_line);
  } catch (...) {
    std::remove(data.c_str());
    throw;
  }
  std::remove(data.c_str());
}

// One row per vertex with every attribute and its label (none: the goal was refused, every
// label inf), for offline analysis.
void writeCsv(const traversability::TraversabilityGraph& g, const std::vector<double>* labels,
              const std::string& path) {
  std::ofstream out(path);
  out << "x,y,z,class,cost,label,slope_deg,step_height,obstacle_distance,support,roughness,"
         "clearance,neighbours\n";
  const auto& a = g.attributes();
  for (size_t i = 0; i < g.numVertices(); ++i) {
    const auto& p = g.positions()[i];
    out << p.x() << ',' << p.y() << ',' << p.z() << ',' << static_cast<int>(a.classes[i]) << ','
        << a.cost[i] << ',' << (labels ? (*labels)[i] : HUGE_VAL) << ',' << a.slope_deg[i] << ','
        << a.step_height[i] << ',' << a.obstacle_distance[i] << ',' << a.support[i] << ','
        << g.surfaceNormals().roughness[i] << ',' << g.surface().clearance[i] << ','
        << g.surfaceNormals().neighbours[i] << '\n';
  }
  if (!out) throw Error(Status::kError, "cannot write " + path);
}

void runHeuristic(const HeuristicArgs& args) {
  const auto tree = terrain::loadMap(args.map, mapLoadOptions(args.resolution, !args.raw));

  Eigen::Vector3d goal;
  double goal_radius = args.goal_radius;
  if (!args.goal.empty()) {
    const auto v = parseNumbers(args.goal, 4, "--goal", /*optional_last=*/true);
    goal = Eigen::Vector3d(v[0], v[1], v[2]);
    if (v.size() == 4) goal_radius = v[3];
  } else if (args.map.rfind("builtin:", 0) == 0) {
    goal = terrain::makeBuiltinWorld(args.map.substr(8), args.resolution).goal;
  } else {
    throw Error(Status::kInvalidInput, "--goal is required for map files");
  }
  // The robot limits are the robot's; the heuristic file tunes the rest.
  const traversability::TraversabilitySettings settings = traversability::withRobotLimits(
      args.config.empty() ? traversability::TraversabilitySettings{}
                          : traversability::loadTraversabilitySettings(args.config),
      physics::loadRobotConfig(args.robot_config).limits);

  const auto graph = traversability::TraversabilityGraph::build(*tree, settings);
  // The graph's CSV is what tells why a goal is refused, so it is written then too.
  const Heuristic h = [&] {
    try {
      return Heuristic(graph, goal, goal_radius);
    } catch (const Error&) {
      if (!args.csv.empty()) writeCsv(*graph, nullptr, args.csv);
      throw;
    }
  }();
  const auto& g = *graph;

  std::unique_ptr<Eigen::Vector3d> start;
  if (!args.start.empty())
    start = std::make_unique<Eigen::Vector3d>(parsePoint(args.start, "--start"));
  std::vector<Eigen::Vector3d> samples;
  if (!args.samples.empty()) {
    std::stringstream ss(args.samples);
    std::string item;
    while (std::getline(ss, item, ';')) {
      if (!item.empty()) samples.push_back(parsePoint(item, "--samples"));
    }
  } else if (start) {
    for (double f : {0.25, 0.5, 0.75})
      samples.push_back(*start + f * (h.goal() - *start));
  }
  const std::vector<double> sample_h = h.h(samples);
  const double h_start = start ? h.h(*start) : Heuristic::kUnknown;

  if (!args.png.empty()) writePng(h, args, start.get());
  if (!args.csv.empty()) writeCsv(g, &h.labels(), args.csv);

  size_t counts[4] = {0, 0, 0, 0};
  for (TerrainClass c : g.classes())
    ++counts[static_cast<int>(c)];
  const auto t = h.timings();
  if (args.json) {
    nlohmann::json j;
    j["status"] = "ok";
    j["map"] = args.map;
    j["resolution"] = g.columns().resolution();
    j["vertices"] = g.numVertices();
    j["edges"] = g.numEdges();
    j["traversable_vertices"] = g.numTraversable();
    j["reachable_vertices"] = h.numReachable();
    j["classes"] = {{"flat", counts[0]},
                    {"slope", counts[1]},
                    {"step_edge", counts[2]},
                    {"obstacle", counts[3]}};
    j["timings_s"] = {{"surface", t.surface}, {"normals", t.normals},   {"classify", t.classify},
                      {"graph", t.graph},     {"dijkstra", t.dijkstra}, {"kdtree", t.kdtree},
                      {"total", t.total}};
    j["goal"] = pointJson(h.goal());
    j["requested_goal"] = pointJson(h.requestedGoal());
    j["goal_radius"] = h.goalRadius();
    j["goal_sources"] = h.numSources();
    j["start"] = start ? pointJson(*start) : nlohmann::json(nullptr);
    j["h_start"] = start ? valueJson(h_start) : nlohmann::json(nullptr);
    j["h_start_state"] = start ? stateOf(h_start) : std::string("not_given");
    nlohmann::json js = nlohmann::json::array();
    for (size_t i = 0; i < samples.size(); ++i) {
      nlohmann::json s = pointJson(samples[i]);
      s["h"] = valueJson(sample_h[i]);
      s["state"] = stateOf(sample_h[i]);
      js.push_back(s);
    }
    j["samples"] = js;
    j["png"] = args.png.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.png);
    printJson(j);
  } else {
    std::cout << args.map << ": " << g.numVertices() << " vertices (" << g.numTraversable()
              << " traversable, " << h.numReachable() << " reachable), " << g.numEdges()
              << " edges, goal (" << h.goal().transpose() << "), " << t.total << " s";
    if (start) std::cout << ", h_start " << describeH(h_start);
    std::cout << '\n';
    for (size_t i = 0; i < samples.size(); ++i) {
      std::cout << "  h(" << samples[i].transpose() << ") = " << describeH(sample_h[i]) << '\n';
    }
  }
}

}  // namespace

void registerHeuristicCommand(CLI::App& app) {
  auto args = std::make_shared<HeuristicArgs>();
  CLI::App* cmd = app.add_subcommand(
      "heuristic",
      "Build the traversability graph and the cost-to-go to a goal; report sizes, "
      "timings and h at the start/sample points");
  cmd->add_option("--map", args->map, "map file (.bt/.ot/.pcd/.ply/.stl) or builtin:NAME[:k=v,...]")
      ->required();
  cmd->add_option("--goal", args->goal,
                  "goal x,y,z[,radius] (ground contact; snapped to the surface); default: the "
                  "builtin world's goal");
  cmd->add_option("--goal-radius", args->goal_radius,
                  "goal radius in m, >= 0 (vertices within it are labelled 0; 0: the snapped "
                  "goal vertex only)")
      ->capture_default_str();
  cmd->add_option("--start", args->start, "start x,y,z: report h_start");
  cmd->add_option("--samples", args->samples,
                  "extra query points \"x,y,z;x,y,z;...\" (default with --start: 3 points on "
                  "the straight line to the goal)");
  cmd->add_option("--resolution", args->resolution,
                  "voxel size in m for clouds, meshes and builtin worlds")
      ->capture_default_str();
  cmd->add_option("--config", args->config, "traversability YAML (config/traversability.yaml)");
  cmd->add_option("--robot-config", args->robot_config,
                  "robot YAML: the graph's footprint, clearance, max step and slopes")
      ->capture_default_str();
  cmd->add_option("--png", args->png,
                  "write a top view coloured by cost-to-go (and a side view for multi-level maps)");
  cmd->add_option("--csv", args->csv,
                  "write every vertex with its attributes and label as CSV (also when the "
                  "goal is refused: every label inf)");
  cmd->add_flag("--json", args->json, "print a JSON report on stdout");
  cmd->add_flag("--raw", args->raw,
                "use a sensor map as recorded, without conditioning (docs/architecture.md)");
  cmd->callback([args] { runHeuristic(*args); });
}

}  // namespace tracked_planner::cli
