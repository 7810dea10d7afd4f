#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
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
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::cli {
namespace {

struct BenchArgs {
  std::string scenarios = "flat-far,step,stairs,ramp-to-platform,rubble,two-level";
  std::string planners = "kpiece";
  std::string ks = "none,8";  // "none" = OMPL's own sampler (no heuristic)
  std::string models = "surface";
  std::string workers = "1";
  int seeds = 3;
  double time_limit = 60.0;
  std::string out = "bench/results.json";
  std::string robot_config = configPath("robot.yaml");
  std::string planner_config = configPath("planner.yaml");
  std::string traversability_config = configPath("traversability.yaml");
  bool chain_check = true;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

struct Cell {
  std::string planner;
  int k = 0;  // 0: no heuristic
  std::string model;
  int workers = 1;
  std::string label() const {
    return planner + (k == 0 ? " no-heuristic" : " h k=" + std::to_string(k)) + " " + model +
           (workers > 1 ? " w=" + std::to_string(workers) : "");
  }
};

// One plan in a child process: peak memory is the child's own, and nothing a run does can
// disturb the next one.
nlohmann::json runIsolated(const BenchArgs& a, const planning::LoadedScenario& sc, const Cell& c,
                           std::uint32_t seed) {
  int fds[2];
  if (pipe(fds) != 0) throw Error(Status::kError, "pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw Error(Status::kError, "fork failed");
  if (pid == 0) {
    close(fds[0]);
    nlohmann::json out;
    try {
      planning::PlanRequest request;
      request.start = sc.scenario.start;
      request.goal = sc.scenario.goal;
      request.settings = planning::loadPlannerSettings(a.planner_config);
      request.settings.planner = c.planner;
      request.settings.use_heuristic = c.k > 0;
      request.settings.controls_per_step = std::max(c.k, 1);
      request.settings.model = physics::modelTypeFromString(c.model);
      request.settings.workers = c.workers;
      request.settings.time_limit = a.time_limit;
      request.settings.seed = seed;
      request.settings.goal_radius = sc.scenario.goal_radius;
      const physics::RobotConfig robot = physics::loadRobotConfig(a.robot_config);
      planning::TrackedPlanner planner(
          sc.map, robot, traversability::loadTraversabilitySettings(a.traversability_config));
      planner.graph();  // the per-map graph is built once per map, not per plan: not timed
      planning::PlanCallbacks callbacks;
      callbacks.record_motions = false;
      const planning::PlanResult r = planner.plan(request, callbacks);
      double length = 0.0;
      for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
        length += (r.trajectory[i].translation() - r.trajectory[i - 1].translation()).norm();
      }
      out = {{"status", toString(r.status)},
             {"time_s", r.planning_time_s},
             {"propagations", r.propagations},
             {"tree_states", r.tree_states},
             {"path_duration_s", r.path.empty() ? 0.0 : r.path.back().t},
             {"path_length_m", length},
             {"validated", r.validated},
             {"simulated_time_s", r.simulated_time_s}};
      if (a.chain_check && c.model == "surface" && r.status == Status::kExactSolution) {
        const planning::ValidationResult v = planning::validatePlan(
            sc.map, robot, physics::ModelType::kChain, request.start, r.path, r.goal,
            request.settings.goal_radius, request.settings.propagation_step);
        out["chain_valid"] = v.reached;
        out["chain_goal_distance_m"] = v.goal_distance_m;
      }
    } catch (const std::exception& e) {
      out = {{"status", "error"}, {"message", e.what()}};
    }
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    out["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
    const std::string text = out.dump();
    const ssize_t written = write(fds[1], text.data(), text.size());
    _exit(written == static_cast<ssize_t>(text.size()) ? 0 : 1);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  ssize_t n = 0;
  while ((n = read(fds[0], buf, sizeof(buf))) > 0)
    text.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (text.empty()) {
    return {{"status", "error"},
            {"message", "benchmark child died (status " + std::to_string(status) + ")"}};
  }
  return nlohmann::json::parse(text);
}

std::string hostDescription() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

void runBench(const BenchArgs& a, const std::string& command) {
  std::vector<Cell> cells;
  for (const auto& planner : split(a.planners)) {
    for (const auto& k : split(a.ks)) {
      for (const auto& model : split(a.models)) {
        for (const auto& w : split(a.workers)) {
          Cell c{planner, k == "none" ? 0 : std::stoi(k), model, std::stoi(w)};
          if (c.k == 0 && c.workers > 1) continue;  // workers only split the k candidates
          cells.push_back(c);
        }
      }
    }
  }
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& name : split(a.scenarios)) {
    const planning::LoadedScenario sc = planning::loadScenario(name);
    for (const Cell& c : cells) {
      for (int seed = 1; seed <= a.seeds; ++seed) {
        nlohmann::json r = runIsolated(a, sc, c, static_cast<std::uint32_t>(seed));
        r["scenario"] = name;
        r["cell"] = c.label();
        r["planner"] = c.planner;
        r["k"] = c.k;
        r["model"] = c.model;
        r["workers"] = c.workers;
        r["seed"] = seed;
        std::fprintf(stderr, "%-18s %-32s seed %d: %-20s %7.2f s %8d propagations\n", name.c_str(),
                     c.label().c_str(), seed, r["status"].get<std::string>().c_str(),
                     r.value("time_s", 0.0), r.value("propagations", 0));
        runs.push_back(r);
      }
    }
  }
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const nlohmann::json report = {
      {"command", command},
      {"date", date},
      {"host", hostDescription() + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores"},
      {"time_limit_s", a.time_limit},
      {"runs", runs}};
  std::ofstream(a.out) << report.dump(1) << '\n';
  std::fprintf(stderr, "wrote %s (%zu runs)\n", a.out.c_str(), runs.size());
}

}  // namespace

void registerBenchCommand(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Side-by-side planning benchmark over the scenario suite (one child process per "
      "run); writes raw results as JSON for scripts/bench_report.py");
  cmd->add_option("--scenarios", a->scenarios, "comma-separated scenario names")
      ->capture_default_str();
  cmd->add_option("--planners", a->planners, "kpiece,rrt,sst,est,pdst")->capture_default_str();
  cmd->add_option("--k", a->ks, "controls per step; 'none' = no heuristic")->capture_default_str();
  cmd->add_option("--models", a->models, "surface,chain")->capture_default_str();
  cmd->add_option("--workers", a->workers, "worker counts for the k candidates")
      ->capture_default_str();
  cmd->add_option("--seeds", a->seeds, "seeds 1..N per cell")->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit, "per plan (s)")->capture_default_str();
  cmd->add_option("--out", a->out, "raw results (JSON)")->capture_default_str();
  cmd->add_option("--robot-config", a->robot_config, "robot YAML")->capture_default_str();
  cmd->add_option("--planner-config", a->planner_config, "planner YAML")->capture_default_str();
  cmd->add_option("--traversability-config", a->traversability_config, "heuristic YAML")
      ->capture_default_str();
  cmd->add_flag("!--no-chain-check", a->chain_check,
                "skip re-simulating surface-model plans with the chain model");
  cmd->callback([a, cmd] {
    std::string text = "tracked_planner_cli bench";
    for (const auto* opt : cmd->get_options()) {
      if (opt->count() == 0 || opt->get_name() == "--help") continue;
      text += " " + opt->get_name();
      if (opt->get_type_size() == 0) continue;  // a flag: its name says it all
      for (const auto& r : opt->results())
        text += " " + r;
    }
    runBench(*a, text);
  });
}

}  // namespace tracked_planner::cli
