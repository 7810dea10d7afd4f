#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/bench_child.h"
#include "cli/bench_scenarios.h"
#include "cli/cli_parsing.h"
#include "cli/commands.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/planning/real_scan_scenarios.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/traversability/heuristic.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::string scenarios = "all";
  std::string planners = "kpiece";
  std::string ks = "none,16";  // "none" = OMPL's own sampler (no heuristic)
  std::string models = "surface";
  std::string workers = "1";
  int seeds = 3;
  int first_seed = 1;
  double time_limit = 60.0;
  int map_repeats = 1;
  std::string out = "bench/results.json";
  std::string real_scan = defaultRealScanPath();
  std::string robot_config = configPath("robot.yaml");
  std::string planner_config = configPath("planner.yaml");
  std::string traversability_config = configPath("traversability.yaml");
  bool chain_check = true;
};

/// The configuration files, read once when the benchmark starts: every run of the matrix uses
/// the same settings even if the files change while it runs (the working tree is shared).
struct BenchConfig {
  physics::RobotConfig robot;
  planning::PlannerSettings planner;
  traversability::TraversabilitySettings traversability;
};

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

// One entry of a list flag, refused with the valid range like every numeric flag.
int intInRange(const std::string& text, const std::string& what, int min, int max) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || v < min || v > max) {
    throw Error(Status::kInvalidInput, what + " must be in [" + std::to_string(min) + ", " +
                                           std::to_string(max) + "], got '" + text + "'");
  }
  return static_cast<int>(v);
}

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double load1() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

/// One configuration of the matrix; every scenario x seed runs it.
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

std::vector<Cell> matrixCells(const BenchArgs& a) {
  std::vector<Cell> cells;
  for (const auto& planner : split(a.planners)) {
    planning::PlannerSettings check;
    check.planner = planner;
    planning::validate(check);  // unknown planner names fail before any run
    for (const auto& k : split(a.ks)) {
      for (const auto& model : split(a.models)) {
        physics::modelTypeFromString(model);
        for (const auto& w : split(a.workers)) {
          // The planner settings' ranges (controls_per_step, workers).
          Cell c{planner, k == "none" ? 0 : intInRange(k, "--k", 1, 1024), model,
                 intInRange(w, "--workers", 1, 64)};
          // Workers split the k ranked candidates: nothing to split without a heuristic or
          // with a single candidate.
          if (c.workers > 1 && c.k < 2) continue;
          cells.push_back(c);
        }
      }
    }
  }
  if (cells.empty()) throw Error(Status::kInvalidInput, "the matrix is empty");
  return cells;
}

double pathLength(const std::vector<Eigen::Isometry3d>& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i)
    length += (trajectory[i].translation() - trajectory[i - 1].translation()).norm();
  return length;
}

// The child's work for one run: plan, report, then (surface plans) re-simulate the same
// controls with both models. The chain check is sent separately so that a crash in it keeps
// the plan's figures.
void planInChild(const BenchArgs& a, const BenchConfig& config, const planning::LoadedScenario& sc,
                 const Cell& c, std::uint32_t seed, ChildChannel& channel) {
  planning::PlanRequest request;
  request.start = sc.scenario.start;
  request.goal = sc.scenario.goal;
  request.settings = config.planner;
  request.settings.planner = c.planner;
  request.settings.use_heuristic = c.k > 0;
  request.settings.controls_per_step = std::max(c.k, 1);
  request.settings.model = physics::modelTypeFromString(c.model);
  request.settings.workers = c.workers;
  request.settings.time_limit = a.time_limit;
  request.settings.seed = seed;
  request.settings.goal_radius = sc.scenario.goal_radius;
  const physics::RobotConfig& robot = config.robot;
  planning::TrackedPlanner planner(sc.map, robot, config.traversability);
  // The per-map graph is built once per map, not per plan: timed apart from planning.
  const auto tg = Clock::now();
  planner.graph();
  const double graph_s = secondsSince(tg);
  planning::PlanCallbacks callbacks;
  callbacks.record_motions = false;
  const planning::PlanResult r = planner.plan(request, callbacks);
  const double path_s = r.path.empty() ? 0.0 : r.path.back().t;
  channel.send({{"stage", "plan"},
                {"status", toString(r.status)},
                {"message", r.message},
                {"time_s", r.planning_time_s},
                {"propagations", r.propagations},
                {"expansions", r.expansions},
                {"tree_states", r.tree_states},
                {"controls", r.path.empty() ? 0 : r.path.size() - 1},
                {"path_duration_s", path_s},
                {"path_length_m", pathLength(r.trajectory)},
                {"goal_distance_m", std::isfinite(r.goal_distance_m) ? r.goal_distance_m : -1.0},
                {"validated", r.validated},
                {"simulated_time_s", r.simulated_time_s},
                {"propagation_step_s", request.settings.propagation_step},
                {"graph_build_s", graph_s}});
  if (!a.chain_check || c.model != "surface" || r.status != Status::kExactSolution) return;
  // The same controls, open loop from the start, in both models: the chain check proper,
  // and a like-for-like physics cost per simulated second (no planner around it).
  // Both with the planner's validity: a replay that turns unhealthy (leaves the map, blows up)
  // stops there, with the reason, and only the simulated part counts for its real-time factor.
  const planning::ValidationChecks checks = planning::validationChecksFor(request.settings);
  const Eigen::Vector4d start = r.start ? *r.start : request.start;  // as the planner placed it
  const auto ts = Clock::now();
  const planning::ValidationResult vs = planning::validatePlan(
      sc.map, robot, physics::ModelType::kSurface, start, r.path, r.goal,
      request.settings.goal_radius, request.settings.propagation_step, checks);
  const double surface_replay_s = secondsSince(ts);
  channel.send({{"stage", "surface_replay"},
                {"surface_replay_s", surface_replay_s},
                {"surface_replayed_s", vs.failure.empty() ? path_s : vs.failure_time_s}});
  const auto tc = Clock::now();
  const planning::ValidationResult v = planning::validatePlan(
      sc.map, robot, physics::ModelType::kChain, start, r.path, r.goal,
      request.settings.goal_radius, request.settings.propagation_step, checks);
  const double chain_replay_s = secondsSince(tc);
  const double replayed_s = v.failure.empty() ? path_s : v.failure_time_s;
  channel.send(
      {{"stage", "chain"},
       {"chain_valid", v.reached},
       // -1 when not finite: JSON has no NaN (nlohmann writes null).
       {"chain_goal_distance_m", std::isfinite(v.goal_distance_m) ? v.goal_distance_m : -1.0},
       {"chain_failure", v.failure},
       {"chain_replayed_s", replayed_s},  // simulated seconds (less when it stopped)
       {"chain_replay_s", chain_replay_s}});
}

// Folds a plan child's messages and its resource use into one run record.
nlohmann::json runRecord(const ChildOutcome& o, bool chain_expected) {
  nlohmann::json run = {{"status", "error"}};
  bool planned = false;
  bool chained = false;
  for (const auto& m : o.messages) {
    const std::string stage = m.value("stage", "");
    if (stage == "plan") planned = true;
    if (stage == "chain") chained = true;
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (it.key() != "stage") run[it.key()] = it.value();
    }
  }
  const bool clean = o.exited && o.exit_code == 0 && !o.timed_out;
  if (!planned) {
    run["status"] = "error";
    if (!run.contains("message")) run["message"] = "benchmark child ended: " + o.describe();
  } else if (chain_expected && run["status"] == "exact_solution" && !chained) {
    // The plan stands; only its chain check is missing, and why is recorded.
    run["chain_check_error"] = clean ? "no chain-check result" : o.describe();
  }
  run["child"] = o.describe();
  run["peak_rss_mb"] = o.peak_rss_mb;
  run["cpu_s"] = o.user_cpu_s + o.system_cpu_s;
  run["wall_s"] = o.wall_s;
  return run;
}

// The per-map pipeline (the heuristic issue's stages) on the scenario's map and goal, in a
// child of its own so its peak memory is its own too.
nlohmann::json mapPipelineRecord(const BenchConfig& config, const planning::LoadedScenario& sc) {
  const ChildOutcome o = runInChild(
      [&](ChildChannel& channel) {
        const auto t0 = Clock::now();
        auto graph = traversability::TraversabilityGraph::build(*sc.map, config.traversability);
        const traversability::Heuristic h(graph, sc.scenario.goal, sc.scenario.goal_radius);
        const double wall = secondsSince(t0);
        const auto& t = h.timings();
        channel.send({{"status", "ok"},
                      {"wall_s", wall},
                      {"timings_s",
                       {{"surface", t.surface},
                        {"normals", t.normals},
                        {"classify", t.classify},
                        {"graph", t.graph},
                        {"dijkstra", t.dijkstra},
                        {"kdtree", t.kdtree},
                        {"total", t.total}}},
                      {"vertices", graph->numVertices()},
                      {"edges", graph->numEdges()},
                      {"traversable_vertices", graph->numTraversable()},
                      {"reachable_vertices", h.numReachable()}});
      },
      /*timeout_s=*/600.0);
  nlohmann::json record = o.messages.empty()
                              ? nlohmann::json{{"status", "error"}, {"message", o.describe()}}
                              : o.messages.front();
  record["peak_rss_mb"] = o.peak_rss_mb;
  record["cpu_s"] = o.user_cpu_s + o.system_cpu_s;
  return record;
}

std::string hostDescription() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

// The commit the binary's sources are at, "+dirty" when the tree has uncommitted edits.
std::string gitDescription() {
  const std::string cmd =
      "git -C " + shellQuote(TP_SOURCE_DIR) + " describe --always --dirty=+dirty 2>/dev/null";
  std::string text;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    std::array<char, 128> buf{};
    while (std::fgets(buf.data(), buf.size(), p) != nullptr)
      text += buf.data();
    pclose(p);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.pop_back();
  return text.empty() ? "unknown" : text;
}

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return date;
}

void writeReport(const BenchArgs& a, const nlohmann::json& report) {
  std::ofstream out(a.out);
  out << report.dump(1) << '\n';
  if (!out) throw Error(Status::kError, "cannot write " + a.out);
}

void runBench(const BenchArgs& a, const std::string& command) {
  if (a.seeds < 1) throw Error(Status::kInvalidInput, "--seeds must be at least 1");
  seedFrom(a.first_seed, "--first-seed");
  seedFrom(static_cast<long long>(a.first_seed) + a.seeds - 1, "--first-seed + --seeds - 1");
  if (!(a.time_limit > 0.0 && a.time_limit <= 24 * 3600.0)) {
    throw Error(Status::kInvalidInput, "--time-limit must be in (0, 86400] s");
  }
  if (a.map_repeats < 0) throw Error(Status::kInvalidInput, "--map-repeats must be >= 0");
  const std::vector<Cell> cells = matrixCells(a);
  physics::RobotConfig robot = physics::loadRobotConfig(a.robot_config);
  // The graph's robot limits are the robot's (one description).
  traversability::TraversabilitySettings graph_settings = traversability::withRobotLimits(
      traversability::loadTraversabilitySettings(a.traversability_config), robot.limits);
  const BenchConfig config{std::move(robot), planning::loadPlannerSettings(a.planner_config),
                           std::move(graph_settings)};
  std::vector<std::string> names =
      a.scenarios == "all" ? allBenchScenarios(a.real_scan) : split(a.scenarios);
  const std::vector<std::string> known = planning::scenarioNames();
  for (const auto& n : names) {
    if (std::find(known.begin(), known.end(), n) == known.end() &&
        !planning::isRealScanScenario(n)) {
      planning::loadScenario(n);  // throws the typed error listing the known names
    }
  }
  // Deadline per child: the plan, its validation and the chain check (the chain model re-runs
  // at least several times real time); past it the child is killed and recorded as such.
  const double deadline = 2.0 * a.time_limit + 300.0;
  nlohmann::json report = {
      {"command", command},
      {"date", utcNow()},
      {"git", gitDescription()},
      {"host", hostDescription() + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores"},
      {"load_start", load1()},
      {"time_limit_s", a.time_limit},
      {"chain_check", a.chain_check},
      {"configs",
       {{a.robot_config, fileText(a.robot_config)},
        {a.planner_config, fileText(a.planner_config)},
        {a.traversability_config, fileText(a.traversability_config)}}},
      {"scenarios", nlohmann::json::array()},
      {"skipped", nlohmann::json::array()},
      {"maps", nlohmann::json::array()},
      {"runs", nlohmann::json::array()}};
  const auto t_all = Clock::now();
  for (const auto& name : names) {
    if (planning::isRealScanScenario(name) && !std::ifstream(a.real_scan).good()) {
      std::fprintf(stderr, "skipping %s: no scan at %s\n", name.c_str(), a.real_scan.c_str());
      report["skipped"].push_back({{"scenario", name}, {"reason", "no scan at " + a.real_scan}});
      continue;
    }
    const planning::LoadedScenario sc = loadBenchScenario(name, a.real_scan);
    const auto& s = sc.scenario;
    report["scenarios"].push_back({{"name", name},
                                   {"map", s.map},
                                   {"resolution", s.resolution},
                                   {"start", {s.start[0], s.start[1], s.start[2], s.start[3]}},
                                   {"goal", {s.goal[0], s.goal[1], s.goal[2]}},
                                   {"goal_radius", s.goal_radius}});
    for (int rep = 0; rep < a.map_repeats; ++rep) {
      nlohmann::json m = mapPipelineRecord(config, sc);
      m["scenario"] = name;
      m["repeat"] = rep;
      std::fprintf(stderr, "%-18s map pipeline: %.3f s\n", name.c_str(),
                   m.contains("timings_s") ? m["timings_s"].value("total", 0.0) : -1.0);
      report["maps"].push_back(m);
    }
    // Seed by seed, every cell in turn: the configurations compared side by side share the
    // machine's load as it changes during the run.
    for (int i = 0; i < a.seeds; ++i) {
      const int seed = a.first_seed + i;
      for (const Cell& c : cells) {
        const double load = load1();
        const ChildOutcome o = runInChild(
            [&](ChildChannel& ch) {
              planInChild(a, config, sc, c, static_cast<std::uint32_t>(seed), ch);
            },
            deadline);
        nlohmann::json r = runRecord(o, a.chain_check && c.model == "surface");
        r["scenario"] = name;
        r["cell"] = c.label();
        r["planner"] = c.planner;
        r["k"] = c.k;
        r["model"] = c.model;
        r["workers"] = c.workers;
        r["seed"] = seed;
        r["load1"] = load;
        std::string chain = r.contains("chain_valid")
                                ? (r["chain_valid"].get<bool>() ? " chain ok" : " chain FAIL")
                            : r.contains("chain_check_error") ? " chain check died"
                                                              : "";
        std::fprintf(stderr, "%-18s %-30s seed %2d: %-20s %7.2f s %8d propagations %5.0f MB%s\n",
                     name.c_str(), c.label().c_str(), seed, r["status"].get<std::string>().c_str(),
                     r.value("time_s", 0.0), r.value("propagations", 0),
                     r.value("peak_rss_mb", 0.0), chain.c_str());
        report["runs"].push_back(r);
      }
      // Written after every round, so an interrupted long matrix keeps what it measured.
      report["load_end"] = load1();
      report["elapsed_s"] = secondsSince(t_all);
      writeReport(a, report);
    }
  }
  report["load_end"] = load1();
  report["elapsed_s"] = secondsSince(t_all);
  writeReport(a, report);
  std::fprintf(stderr, "wrote %s (%zu runs, %.0f s)\n", a.out.c_str(), report["runs"].size(),
               report["elapsed_s"].get<double>());
}

}  // namespace

void registerBenchCommand(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Side-by-side planning benchmark over the scenario suite (one child process per "
      "run); writes raw results as JSON for scripts/bench_report.py");
  cmd->add_option("--scenarios", a->scenarios,
                  "comma-separated scenario names (flat-far, step, stairs, ..., NAME-scanned, "
                  "real-scan, real-scan-far, real-scan-back, real-scan-east) or 'all' (the "
                  "suite, plus the real-scan pairs when the scan exists)")
      ->capture_default_str();
  cmd->add_option("--planners", a->planners, "kpiece,rrt,sst,est,pdst")->capture_default_str();
  cmd->add_option("--k", a->ks, "controls per step, each in [1, 1024]; 'none' = no heuristic")
      ->capture_default_str();
  cmd->add_option("--models", a->models, "surface,chain")->capture_default_str();
  cmd->add_option("--workers", a->workers,
                  "worker counts propagating the k candidates (planner setting `workers`), each "
                  "in [1, 64]")
      ->capture_default_str();
  cmd->add_option("--seeds", a->seeds, "number of seeds per cell, at least 1")
      ->capture_default_str();
  cmd->add_option("--first-seed", a->first_seed,
                  "seeds run first-seed .. first-seed+seeds-1, all in [1, 4294967295]")
      ->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit, "per plan (s), in (0, 86400]")
      ->capture_default_str();
  cmd->add_option(
         "--map-repeats", a->map_repeats,
         "map pipeline (graph + cost-to-go) timings per scenario, each in a child; 0: none")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "raw results (JSON)")->capture_default_str();
  cmd->add_option("--real-scan", a->real_scan, "point cloud of the real-scan scenario")
      ->capture_default_str();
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
      // A flag: its name says it all (CLI11 records negated flags as "false").
      if (opt->get_type_size() == 0 || opt->get_expected_min() == 0) continue;
      for (const auto& r : opt->results())
        text += " " + r;
    }
    runBench(*a, text);
  });
}

}  // namespace tracked_planner::cli
