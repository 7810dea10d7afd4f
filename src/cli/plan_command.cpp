#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/cli_parsing.h"
#include "cli/commands.h"
#include "cli/plan_json.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::cli {
namespace {

std::atomic<bool> g_interrupted{false};

void onInterrupt(int) {
  g_interrupted = true;
}

struct PlanArgs {
  std::string map;
  std::string start;
  std::string goal;
  std::optional<double> goal_yaw;
  std::string planner;
  // Unset: the planner config's value. A given value is used as given (and validated).
  std::optional<int> k;
  bool no_heuristic = false;
  std::string model;
  std::string flippers;
  std::optional<double> time_limit;
  std::optional<long long> seed;
  std::optional<int> workers;
  std::string out = "plan_out";
  double resolution = 0.05;
  std::string robot_config = configPath("robot.yaml");
  std::string planner_config = configPath("planner.yaml");
  std::string traversability_config = configPath("traversability.yaml");
  bool json = false;
  bool raw = false;
  bool no_png = false;
};

// Defaults come from config/planner.yaml; flags given on the command line override them, and
// the planner's validation refuses impossible values with their valid range.
planning::PlannerSettings settingsFrom(const PlanArgs& a) {
  planning::PlannerSettings s = planning::loadPlannerSettings(a.planner_config);
  if (!a.planner.empty()) s.planner = a.planner;
  if (a.k) s.controls_per_step = *a.k;
  if (a.no_heuristic) s.use_heuristic = false;
  if (!a.model.empty()) s.model = physics::modelTypeFromString(a.model);
  if (!a.flippers.empty()) s.flipper_control = planning::flipperControlFromString(a.flippers);
  if (a.time_limit) s.time_limit = *a.time_limit;
  if (a.seed) s.seed = seedFrom(*a.seed, "--seed");
  if (a.workers) s.workers = *a.workers;
  return s;
}

// The top of the first occupied cell below `p` within 2 m (the profile's terrain line), or
// null over a hole.
nlohmann::json groundBelow(const octomap::OcTree& tree, const Eigen::Vector3d& p) {
  const double res = tree.getResolution();
  for (double z = p.z(); z > p.z() - 2.0; z -= res) {
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(p.x(), p.y(), z, key)) return nullptr;
    const octomap::OcTreeNode* node = tree.search(key);
    if (node != nullptr && tree.isNodeOccupied(node)) return tree.keyToCoord(key[2]) + 0.5 * res;
  }
  return nullptr;
}

void writePng(const planning::PlanResult& result, planning::TrackedPlanner& planner,
              const std::string& png, const std::string& title) {
  nlohmann::json data = plotData(result);
  // Terrain under the chassis along the dense trajectory, else along the planned states.
  nlohmann::json ground = nlohmann::json::array();
  if (!result.trajectory.empty()) {
    for (const auto& pose : result.trajectory)
      ground.push_back(groundBelow(*planner.map(), pose.translation()));
    data["trajectory_ground"] = ground;
  } else {
    for (const auto& p : result.path)
      ground.push_back(groundBelow(*planner.map(), p.pose.translation()));
    data["states_ground"] = ground;
  }
  const traversability::Heuristic h(planner.graph(), result.goal, result.settings.goal_radius);
  const auto& positions = h.graph().positions();
  nlohmann::json vertices = nlohmann::json::array();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double label = h.labels()[i];
    vertices.push_back({positions[i].x(), positions[i].y(), std::isfinite(label) ? label : -1.0});
  }
  data["vertices"] = vertices;
  data["resolution"] = planner.map()->getResolution();
  data["title"] = title;
  const std::string path = png + ".data.json";
  std::ofstream(path) << data.dump();
  runScript("plot_plan.py", "--data " + shellQuote(path) + " --out " + shellQuote(png));
  std::remove(path.c_str());
}

int runPlan(const PlanArgs& a) {
  planning::PlanRequest request;
  request.settings = settingsFrom(a);
  const terrain::MapLoadOptions options = mapLoadOptions(a.resolution, !a.raw);
  std::shared_ptr<octomap::OcTree> map;
  // Builtin worlds know their conventional start and goal, used when none is given.
  if (a.map.rfind("builtin:", 0) == 0) {
    const terrain::BuiltinWorld world = terrain::makeBuiltinWorld(a.map.substr(8), a.resolution);
    map = world.tree;
    request.start = world.start;
    request.goal = world.goal;
  } else {
    map = terrain::loadMap(a.map, options);
    if (a.start.empty() || a.goal.empty()) {
      throw Error(Status::kInvalidInput, "--start and --goal are required for map files");
    }
  }
  if (!a.start.empty()) {
    const auto v = parseNumbers(a.start, 4, "--start", /*optional_last=*/true);
    request.start = Eigen::Vector4d(v[0], v[1], v[2], v.size() > 3 ? v[3] : 0.0);
  }
  if (!a.goal.empty()) {
    const auto v = parseNumbers(a.goal, 4, "--goal", /*optional_last=*/true);
    request.goal = Eigen::Vector3d(v[0], v[1], v[2]);
    if (v.size() > 3) request.settings.goal_radius = v[3];
  }
  request.goal_yaw = a.goal_yaw;
  planning::TrackedPlanner planner(
      map, physics::loadRobotConfig(a.robot_config),
      traversability::loadTraversabilitySettings(a.traversability_config));

  planning::PlanCallbacks callbacks;
  callbacks.cancel = &g_interrupted;
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (tty) {
    callbacks.progress = [](const planning::PlanProgress& p) {
      std::fprintf(stderr, "\r  %6.1f s  expansions %7zu  propagations %8zu  best h %s   ",
                   p.elapsed_s, p.expansions, p.propagations,
                   std::isfinite(p.best_h) ? std::to_string(p.best_h).c_str() : "-");
      std::fflush(stderr);
    };
  }
  auto previous = std::signal(SIGINT, onInterrupt);
  const planning::PlanResult result = planner.plan(request, callbacks);
  std::signal(SIGINT, previous);
  if (tty) std::fprintf(stderr, "\r%80s\r", "");

  if (std::system(("mkdir -p " + shellQuote(a.out)).c_str()) != 0) {
    throw Error(Status::kError, "cannot create output folder " + a.out);
  }
  const nlohmann::json j = toJson(result);
  std::ofstream(a.out + "/result.json") << j.dump(2) << '\n';
  if (!a.no_png && !result.path.empty()) writePng(result, planner, a.out + "/plan.png", a.map);

  if (a.json) {
    printJson(j);
  } else {
    std::printf("%s: %s in %.2f s, %zu propagations, %zu tree states, path %.1f s, %s -> %s/\n",
                toString(result.status).c_str(), a.map.c_str(), result.planning_time_s,
                result.propagations, result.tree_states, j["path_duration_s"].get<double>(),
                result.validated ? "validated" : "not validated", a.out.c_str());
  }
  if (result.status == Status::kExactSolution) return 0;
  std::cerr << "error (" << toString(result.status) << "): " << result.message << '\n';
  switch (result.status) {
    case Status::kApproximateSolution:
    case Status::kTimeout:
      return 1;
    default:
      return 2;
  }
}

}  // namespace

void registerPlanCommand(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan start -> goal by simulating the robot; writes OUT/result.json and OUT/plan.png");
  cmd->add_option("--map", a->map, "map file (.bt .ot .pcd .ply .stl) or builtin:NAME")->required();
  cmd->add_option("--start", a->start,
                  "x,y,z,yaw of the ground contact point (builtin default: its start)");
  cmd->add_option("--goal", a->goal, "x,y,z[,radius] (builtin default: its goal)");
  cmd->add_option_function<double>(
      "--goal-yaw", [a](double yaw) { a->goal_yaw = yaw; },
      "heading to arrive with (rad, like the start's yaw), within the config's "
      "goal_yaw_tolerance_deg (default: any heading)");
  // Numeric flags: unset means the planner config's value; a given value is used as given and
  // refused with its valid range when impossible (0 is never "the default").
  cmd->add_option("--planner", a->planner, "kpiece | rrt | sst | est | pdst (default from config)");
  cmd->add_option_function<int>(
      "--controls-per-step", [a](int k) { a->k = k; },
      "k candidates ranked by the heuristic per expansion, in [1, 1024] (default from config)");
  cmd->add_flag("--no-heuristic", a->no_heuristic, "use OMPL's own control samplers");
  cmd->add_option("--model", a->model, "chain | surface (default from config)");
  cmd->add_option("--flippers", a->flippers,
                  "flipper control: pairs | independent | fixed (default from config)");
  cmd->add_option_function<double>(
      "--time-limit", [a](double t) { a->time_limit = t; },
      "planning time limit in s, in (0, 86400] (default from config)");
  cmd->add_option_function<long long>(
      "--seed", [a](long long seed) { a->seed = seed; },
      "random seed in [1, 4294967295]; same seed, same plan (default from config)");
  cmd->add_option_function<int>(
      "--workers", [a](int w) { a->workers = w; },
      "threads simulating the k candidates, in [1, 64] (default from config)");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--resolution", a->resolution, "voxel size for clouds, meshes, builtin worlds")
      ->capture_default_str();
  cmd->add_option("--robot-config", a->robot_config, "robot YAML")->capture_default_str();
  cmd->add_option("--planner-config", a->planner_config, "planner YAML")->capture_default_str();
  cmd->add_option("--traversability-config", a->traversability_config, "heuristic YAML")
      ->capture_default_str();
  cmd->add_flag("--no-png", a->no_png, "skip plan.png");
  cmd->add_flag("--json", a->json, "print result.json on stdout");
  cmd->add_flag("--raw", a->raw,
                "use a sensor map as recorded, without conditioning (docs/architecture.md)");
  cmd->callback([a] {
    const int rc = runPlan(*a);
    if (rc != 0) throw ExitCode{rc};
  });
}

}  // namespace tracked_planner::cli
