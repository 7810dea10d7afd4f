#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_parsing.h"
#include "cli/commands.h"
#include "tracked_planner/common/heading.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/surface_placement.h"

namespace tracked_planner::cli {
namespace {

struct SimulateArgs {
  std::string map;
  std::string model = "chain";
  std::string start = "0,0,0,0";
  std::string controls;
  std::string robot;
  double resolution = 0.05;
  bool json = false;
  bool raw = false;
};

// Flipper targets are NaN when an entry keeps them (vl,vr,seconds).
struct Control {
  double left, right, front, rear, seconds;
};

std::vector<Control> parseControls(const std::string& text) {
  std::vector<Control> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    const bool flippers = std::count(item.begin(), item.end(), ',') == 4;
    const auto v = parseNumbers(item, flippers ? 5 : 3, "--controls entry '" + item + "'");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Control c =
        flippers ? Control{v[0], v[1], v[2], v[3], v[4]} : Control{v[0], v[1], nan, nan, v[2]};
    if (c.seconds < 0.0)
      throw Error(Status::kInvalidInput, "--controls: negative duration in '" + item + "'");
    out.push_back(c);
  }
  if (out.empty()) {
    throw Error(Status::kInvalidInput,
                "--controls: expected \"vl,vr,seconds;...\" or \"vl,vr,front,rear,seconds;...\"");
  }
  return out;
}

// The servo's time to a new target: the angle at full speed plus a settling margin.
double servoTime(double from, double to, double max_speed) {
  return std::abs(to - from) / max_speed + 0.5;
}

// Flipper targets must exist on the robot and lie in its joint limits: a clamped target would be
// reported as reached while the user asked for something else.
void checkFlipperTargets(const std::vector<Control>& controls, const physics::VehicleParams& v) {
  for (const Control& c : controls) {
    if (!std::isfinite(c.front)) continue;
    if (v.flippers.empty()) {
      throw Error(Status::kInvalidInput,
                  "--controls: flipper targets given for a robot without flippers");
    }
    for (int end = 0; end < 2; ++end) {
      const physics::FlipperParams& f = v.flippers[end];
      const double target = end == 0 ? c.front : c.rear;
      if (target < f.lower || target > f.upper) {
        throw Error(Status::kInvalidInput, "--controls: flipper target " + std::to_string(target) +
                                               " rad is outside the joint limits [" +
                                               std::to_string(f.lower) + ", " +
                                               std::to_string(f.upper) + "]");
      }
    }
  }
}

void runSimulate(const SimulateArgs& args) {
  const physics::ModelType model = physics::modelTypeFromString(args.model);
  const auto start = parseNumbers(args.start, 4, "--start");
  const std::vector<Control> controls = parseControls(args.controls);
  const physics::RobotConfig robot =
      physics::loadRobotConfig(args.robot.empty() ? configPath("robot.yaml") : args.robot);
  const auto map = terrain::loadMap(args.map, mapLoadOptions(args.resolution, !args.raw));

  physics::Simulation sim(map, robot.vehicle, model, robot.world);
  // The start is put on the surface nearest its z, as the planner does.
  const double placed_z =
      terrain::placeOnSurface(*map, Eigen::Vector3d(start[0], start[1], start[2]), {}).position.z();
  sim.placeRobot(start[0], start[1], placed_z, start[3]);
  const Eigen::Vector3d p0 = sim.chassisPose().translation();
  const double t0 = sim.time();
  double distance = 0.0, max_planar = 0.0, max_hinge = 0.0, body_speed_sum = 0.0;
  Eigen::Vector2d achieved_sum = Eigen::Vector2d::Zero();
  bool chassis_contact = false, flipper_limit = false, flipper_saturated = false;
  const int flippers = sim.flipperCount();
  checkFlipperTargets(controls, robot.vehicle);
  double max_flipper_error = 0.0;
  long steps = 0;
  Eigen::Vector3d last = p0;
  const auto wall0 = std::chrono::steady_clock::now();
  for (const Control& c : controls) {
    sim.setTrackSpeeds(c.left, c.right);
    // Errors count once the servo had time to get there from where the entry found it.
    std::vector<double> settle(flippers, 0.0);
    const std::vector<double> before = sim.flipperAngles();
    sim.setFlipperTargets(c.front, c.rear);
    const std::vector<double> targets = sim.flipperTargets();
    for (int f = 0; f < flippers; ++f)
      settle[f] = servoTime(before[f], targets[f], robot.vehicle.flipper.max_speed);
    const long n = std::lround(c.seconds / sim.stepTime());
    for (long i = 0; i < n; ++i) {
      sim.step();
      const physics::Health h = sim.health();
      if (!h.stable()) {
        throw Error(Status::kError,
                    "simulation became unstable at t = " + std::to_string(sim.time()) + " s");
      }
      const Eigen::Vector3d p = sim.chassisPose().translation();
      distance += (p - last).head<2>().norm();
      last = p;
      max_planar = std::max(max_planar, h.max_planar_error);
      max_hinge = std::max(max_hinge, h.max_hinge_error);
      chassis_contact = chassis_contact || h.chassis_contact;
      flipper_limit = flipper_limit || h.flipper_at_limit;
      flipper_saturated = flipper_saturated || h.flipper_saturated;
      const std::vector<double> angles = sim.flipperAngles();
      for (int f = 0; f < flippers; ++f) {
        if ((i + 1) * sim.stepTime() >= settle[f] - 1e-9)
          max_flipper_error = std::max(max_flipper_error, std::abs(angles[f] - targets[f]));
      }
      achieved_sum += sim.achievedTrackSpeeds();
      body_speed_sum += sim.chassisLinearVelocity().head<2>().norm();
      ++steps;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double sim_time = sim.time() - t0;
  const Eigen::Isometry3d pose = sim.chassisPose();
  const Eigen::Matrix3d r = pose.linear();
  const physics::Health h = sim.health();
  const double yaw = headingOf(r);
  const double rtf = wall > 0.0 ? sim_time / wall : 0.0;
  const double mean = sim_time > 0.0 ? distance / sim_time : 0.0;
  const Eigen::Vector2d achieved =
      steps > 0 ? Eigen::Vector2d(achieved_sum / steps) : Eigen::Vector2d::Zero();
  if (args.json) {
    nlohmann::json j;
    j["status"] = "ok";
    j["model"] = physics::toString(model);
    j["start"] = {start[0], start[1], placed_z, start[3]};
    j["final_pose"] = {{"x", pose.translation().x()},
                       {"y", pose.translation().y()},
                       {"z", pose.translation().z()},
                       {"roll", h.roll},
                       {"pitch", h.pitch},
                       {"yaw", yaw}};
    j["distance_m"] = distance;
    j["displacement_m"] = (pose.translation() - p0).head<2>().norm();
    j["mean_speed_mps"] = mean;
    j["mean_body_speed_mps"] = steps > 0 ? body_speed_sum / steps : 0.0;
    j["achieved_track_speeds_mps"] = {{"left", achieved.x()}, {"right", achieved.y()}};
    j["max_planar_error_m"] = max_planar;
    j["max_hinge_error_m"] = max_hinge;
    j["chassis_contact"] = chassis_contact;
    if (flippers > 0) {
      j["flippers"] = sim.flipperAngles();
      j["flipper_targets"] = sim.flipperTargets();
      j["max_flipper_error_rad"] = max_flipper_error;
      j["flipper_at_limit"] = flipper_limit;
      j["flipper_saturated"] = flipper_saturated;
    }
    j["sim_time_s"] = sim_time;
    j["wall_time_s"] = wall;
    j["real_time_factor"] = rtf;
    j["snapshot_doubles"] = sim.snapshotSize();
    j["snapshot_bytes"] = sim.snapshotSize() * sizeof(double);
    printJson(j);
  } else {
    std::cout << physics::toString(model) << ": final pose (" << pose.translation().x() << ", "
              << pose.translation().y() << ", " << pose.translation().z() << ", yaw " << yaw
              << "), " << distance << " m at " << mean << " m/s, max planar error " << max_planar
              << " m, " << sim_time << " s simulated in " << wall << " s (" << rtf
              << "x real time)";
    if (flippers > 0) {
      const std::vector<double> angles = sim.flipperAngles();
      std::cout << ", flippers [fl fr rl rr] " << angles[0] << " " << angles[1] << " " << angles[2]
                << " " << angles[3] << " rad";
    }
    std::cout << "\n";
  }
}

}  // namespace

void registerSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Drive the robot open-loop in the physics and report where it went");
  cmd->add_option("--map", args->map, "map file (.bt/.ot/.pcd/.ply/.stl) or builtin:NAME[:k=v,...]")
      ->required();
  cmd->add_option("--model", args->model, "track model: chain or surface")->capture_default_str();
  cmd->add_option("--start", args->start, "x,y,z,yaw: ground contact point and heading")
      ->capture_default_str();
  cmd->add_option(
         "--controls", args->controls,
         "\"vl,vr,seconds;...\" track speeds (m/s) and durations; with flippers also "
         "\"vl,vr,front,rear,seconds\" (servo targets in rad of the front and rear pair: 0 in "
         "line with the main track, + raises the tip; vl,vr,seconds keeps the targets)")
      ->required();
  cmd->add_option("--robot", args->robot, "robot YAML (default: the package's config/robot.yaml)");
  cmd->add_option("--resolution", args->resolution,
                  "voxel size (m) for builtin worlds, clouds and meshes")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print JSON on stdout");
  cmd->add_flag("--raw", args->raw,
                "use a sensor map as recorded, without conditioning (docs/architecture.md)");
  cmd->callback([args] { runSimulate(*args); });
}

}  // namespace tracked_planner::cli
