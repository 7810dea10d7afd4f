#include "tracked_planner/ros/planner_node.h"

#include <cmath>

#include <tf2_eigen/tf2_eigen.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "tracked_planner/common/heading.h"
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/ros/markers.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/map_conditioning.h"

namespace tracked_planner::ros_layer {
namespace {

bool finite(const geometry_msgs::Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool finite(const geometry_msgs::Quaternion& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// Position and orientation finite, else Error(status) naming `what`.
void requireFinite(const geometry_msgs::Pose& pose, Status status, const std::string& what) {
  if (!finite(pose.position)) throw Error(status, what + " is not finite");
  if (!finite(pose.orientation)) throw Error(status, what + " orientation is not finite");
}

bool sameMap(const tracked_planner::Octomap& a, const tracked_planner::Octomap& b) {
  return a.data == b.data && a.binary == b.binary && a.resolution == b.resolution && a.id == b.id;
}

// An all-zero (unset), tiny or non-finite quaternion gives no orientation.
bool givesOrientation(const geometry_msgs::Quaternion& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return std::isfinite(n) && n >= 1e-9;
}

// A quaternion that gives no orientation (a request that left it out) means "no rotation".
geometry_msgs::Quaternion sanitised(const geometry_msgs::Quaternion& q) {
  geometry_msgs::Quaternion out = q;
  if (!givesOrientation(q)) {
    out.x = out.y = out.z = 0.0;
    out.w = 1.0;
  }
  return out;
}

double yawOf(const geometry_msgs::Quaternion& q) {
  const geometry_msgs::Quaternion s = sanitised(q);
  return headingOf(Eigen::Quaterniond(s.w, s.x, s.y, s.z).normalized().toRotationMatrix());
}

PlanQuery queryOf(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                  double goal_radius, const std::string& planner, int k, double time_limit,
                  std::uint32_t seed) {
  PlanQuery q;
  q.start = start;
  q.goal = goal;
  q.goal_radius = goal_radius;
  q.planner = planner;
  q.controls_per_step = k;
  q.time_limit = time_limit;
  q.seed = seed;
  return q;
}

// The service response and the action result have the same fields.
template <class Response>
void fill(const planning::PlanResult& r, const std::string& frame, const RobotJoints& joints,
          Response& res) {
  res.status = toString(r.status);
  res.message = r.message;
  const ros::Time start = ros::Time::now();
  res.path = pathMessage(r, frame, start);
  for (const auto& p : r.path) {
    if (p.duration <= 0.0) continue;  // the last state carries no control
    res.left.push_back(p.left);
    res.right.push_back(p.right);
    res.durations.push_back(p.duration);
  }
  FlipperCommands flippers = flipperCommands(r, joints, start);
  res.front = std::move(flippers.front);
  res.rear = std::move(flippers.rear);
  res.flipper_targets = std::move(flippers.targets);
  res.flipper_states = std::move(flippers.states);
  res.planning_time = r.planning_time_s;
  res.propagations = r.propagations;
  res.tree_states = r.tree_states;
  res.goal_distance = r.goal_distance_m;
  res.validated = r.validated;
  res.validation_goal_distance = r.validation_goal_distance_m;
  res.seed = r.seed;
  res.goal.x = r.goal.x();
  res.goal.y = r.goal.y();
  res.goal.z = r.goal.z();
  if (r.start) {
    res.start.x = (*r.start)[0];
    res.start.y = (*r.start)[1];
    res.start.z = (*r.start)[2];
  }
}

planning::PlanResult failure(Status status, const std::string& message) {
  planning::PlanResult r;
  r.status = status;
  r.message = message;
  return r;
}

}  // namespace

PlannerNode::PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), params_(loadPlannerNodeParams(pnh)), tf_listener_(tf_buffer_) {
  path_pub_ = pnh_.advertise<nav_msgs::Path>("path", 1, /*latch=*/true);
  motions_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("expanded_motions", 1, true);
  traversability_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("traversability", 1, true);
  robot_path_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("robot_path", 1, true);
  map_sub_ = nh_.subscribe("octomap_binary", 1, &PlannerNode::onMap, this);
  goal_sub_ = pnh_.subscribe("goal", 1, &PlannerNode::onGoal, this);
  simple_goal_sub_ = nh_.subscribe("/move_base_simple/goal", 1, &PlannerNode::onGoal, this);
  plan_service_ = pnh_.advertiseService("plan", &PlannerNode::onPlanService, this);
  action_server_ = std::make_unique<actionlib::SimpleActionServer<tracked_planner::PlanAction>>(
      pnh_, "plan_action",
      [this](const tracked_planner::PlanGoalConstPtr& goal) { onPlanAction(goal); }, false);
  action_server_->registerPreemptCallback([this] { action_cancel_ = true; });
  action_server_->start();
  // The planned robot is drawn from the URDF rviz shows (robot_description, as
  // robot_state_publisher reads it); without one only the joint states play back.
  const bool has_flippers = !params_.robot.vehicle.flippers.empty();
  std::string urdf;
  std::unique_ptr<RobotVisuals> visuals;
  if (nh_.getParam("robot_description", urdf)) {
    try {
      joints_ = robotJointsFromUrdf(urdf);
      visuals = std::make_unique<RobotVisuals>(urdf);
    } catch (const Error& e) {
      ROS_WARN("tracked_planner: %s; planned motion without robot markers", e.what());
      joints_ = defaultRobotJoints(has_flippers);
    }
    if (joints_.flippers.empty() == has_flippers) {
      ROS_WARN(
          "tracked_planner: robot_description has %zu flipper joints but robot_config %s "
          "flippers",
          joints_.flippers.size(), has_flippers ? "has" : "has no");
    }
  } else {
    joints_ = defaultRobotJoints(has_flippers);
  }
  playback_ = std::make_unique<MotionPlayback>(pnh_, joints_, std::move(visuals), params_.map_frame,
                                               params_.playback_rate);
  ROS_INFO("tracked_planner: waiting for maps on %s (frame %s, robot %s)",
           map_sub_.getTopic().c_str(), params_.map_frame.c_str(), params_.robot_frame.c_str());
}

std::shared_ptr<planning::TrackedPlanner> PlannerNode::currentPlanner() {
  std::lock_guard<std::mutex> lock(planner_mutex_);
  return planner_;
}

void PlannerNode::shutdown() {
  shutdown_ = true;
  action_cancel_ = true;
  playback_->stop();
}

void PlannerNode::onMap(const tracked_planner::Octomap::ConstPtr& msg) {
  {
    // A publisher repeating a refused map is told once.
    std::lock_guard<std::mutex> lock(planner_mutex_);
    if (last_refused_map_ && sameMap(*last_refused_map_, *msg)) return;
  }
  try {
    if (!msg->header.frame_id.empty() && msg->header.frame_id != params_.map_frame) {
      ROS_WARN_THROTTLE(10.0, "map in frame '%s', expected '%s': using it as '%s'",
                        msg->header.frame_id.c_str(), params_.map_frame.c_str(),
                        params_.map_frame.c_str());
    }
    {
      // Publishers republish the same map at a rate: keep the planner and its graph then.
      std::lock_guard<std::mutex> lock(planner_mutex_);
      if (last_map_ && sameMap(*last_map_, *msg)) return;
    }
    // The stream's size, node count, nesting and extent are checked before any allocation.
    auto tree = messageToTree(*msg, params_.map_limits);
    if (params_.condition_map) terrain::conditionMap(*tree, {});
    auto planner =
        std::make_shared<planning::TrackedPlanner>(tree, params_.robot, params_.traversability);
    std::lock_guard<std::mutex> lock(planner_mutex_);
    planner_ = std::move(planner);  // a running plan holds its own reference to the old one
    last_map_ = msg;
    ROS_INFO("tracked_planner: new map (%s, %.3f m, %zu bytes)", msg->id.c_str(), msg->resolution,
             msg->data.size());
  } catch (const Error& e) {
    refuseMap(msg, e.status(), e.what());
  } catch (const std::exception& e) {
    refuseMap(msg, Status::kError, e.what());
  }
}

void PlannerNode::refuseMap(const tracked_planner::Octomap::ConstPtr& msg, Status status,
                            const std::string& why) {
  bool have_map = false;
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    last_refused_map_ = msg;
    have_map = planner_ != nullptr;
  }
  ROS_ERROR("tracked_planner: map refused (%s): %s; %s", toString(status).c_str(), why.c_str(),
            have_map ? "planning continues on the previous map" : "still no map");
}

geometry_msgs::PoseStamped PlannerNode::toMapFrame(const geometry_msgs::PoseStamped& pose,
                                                   Status status, const std::string& what) const {
  requireFinite(pose.pose, status, what);
  geometry_msgs::PoseStamped in = pose;
  in.pose.orientation = sanitised(pose.pose.orientation);
  if (in.header.frame_id.empty() || in.header.frame_id == params_.map_frame) {
    in.header.frame_id = params_.map_frame;
    return in;
  }
  try {
    return tf_buffer_.transform(in, params_.map_frame, ros::Duration(params_.tf_timeout));
  } catch (const tf2::TransformException& e) {
    throw Error(status, what + " frame '" + in.header.frame_id + "' has no transform to '" +
                            params_.map_frame + "': " + e.what());
  }
}

planning::PlanRequest PlannerNode::makeRequest(const PlanQuery& q) const {
  planning::PlanRequest r;
  planning::PlannerSettings& s = r.settings;
  s = params_.planner;
  if (!std::isfinite(q.goal_radius) || q.goal_radius < 0.0) {
    throw Error(Status::kInvalidInput, "goal_radius must be >= 0 (0: the default " +
                                           std::to_string(s.goal_radius) + " m)");
  }
  if (q.goal_radius > 0.0) s.goal_radius = q.goal_radius;
  if (!q.planner.empty()) s.planner = q.planner;
  if (q.controls_per_step != 0) s.controls_per_step = q.controls_per_step;
  if (!std::isfinite(q.time_limit) || q.time_limit < 0.0) {
    throw Error(Status::kInvalidInput, "time_limit must be >= 0 (0: the default " +
                                           std::to_string(s.time_limit) + " s), got " +
                                           std::to_string(q.time_limit));
  }
  if (q.time_limit > 0.0) s.time_limit = q.time_limit;
  if (q.seed != 0) s.seed = q.seed;
  planning::validate(s);

  const auto goal = toMapFrame(q.goal, Status::kInvalidGoal, "goal");
  r.goal = Eigen::Vector3d(goal.pose.position.x, goal.pose.position.y, goal.pose.position.z);
  // The goal pose's heading (in the map frame) becomes part of the goal when asked for; a
  // quaternion that gives no orientation (all zero, the unset message) means any heading.
  if (params_.use_goal_heading && givesOrientation(q.goal.pose.orientation)) {
    r.goal_yaw = yawOf(goal.pose.orientation);
  }

  if (q.start.header.frame_id.empty()) {
    geometry_msgs::TransformStamped tf;
    try {
      tf = tf_buffer_.lookupTransform(params_.map_frame, params_.robot_frame, ros::Time(0),
                                      ros::Duration(params_.tf_timeout));
    } catch (const tf2::TransformException& e) {
      throw Error(Status::kInvalidStart, "no robot pose (tf " + params_.map_frame + " -> " +
                                             params_.robot_frame + "): " + e.what());
    }
    // Stamp 0: a chain of static transforms, which never goes stale.
    const double age = (ros::Time::now() - tf.header.stamp).toSec();
    if (params_.tf_max_age > 0.0 && !tf.header.stamp.isZero() && age > params_.tf_max_age) {
      throw Error(Status::kInvalidStart, "robot pose (tf " + params_.map_frame + " -> " +
                                             params_.robot_frame + ") is " + std::to_string(age) +
                                             " s old, more than tf_max_age (" +
                                             std::to_string(params_.tf_max_age) + " s)");
    }
    const Eigen::Isometry3d chassis = tf2::transformToEigen(tf);
    const Eigen::Vector3d contact =
        planning::contactPointOf(chassis, params_.robot.vehicle.groundOffset());
    r.start = Eigen::Vector4d(contact.x(), contact.y(), contact.z(), headingOf(chassis.linear()));
  } else {
    const auto start = toMapFrame(q.start, Status::kInvalidStart, "start");
    const auto& p = start.pose.position;
    r.start = Eigen::Vector4d(p.x, p.y, p.z, yawOf(start.pose.orientation));
  }
  return r;
}

planning::PlanResult PlannerNode::plan(
    const PlanQuery& query, const std::atomic<bool>* cancel,
    std::function<void(const planning::PlanProgress&)> progress) {
  if (shutdown_) return failure(Status::kError, "the node is shutting down");
  if (busy_.exchange(true)) {
    return failure(Status::kError,
                   "another plan is running: requests are refused while planning, not queued; "
                   "retry when it ends");
  }
  struct Release {
    std::atomic<bool>& flag;
    ~Release() { flag = false; }
  } release{busy_};

  const auto planner = currentPlanner();
  if (!planner) {
    return failure(Status::kError, "no map yet: nothing received on " + map_sub_.getTopic());
  }
  planning::PlanRequest request;
  try {
    request = makeRequest(query);
  } catch (const Error& e) {
    return failure(e.status(), e.what());
  }
  planning::PlanCallbacks callbacks;
  callbacks.cancel = cancel != nullptr ? cancel : &shutdown_;  // shutdown() sets both
  callbacks.progress = std::move(progress);
  callbacks.record_motions = motions_pub_.getNumSubscribers() > 0;
  planning::PlanResult result = planner->plan(request, callbacks);
  ROS_INFO("tracked_planner: %s in %.2f s (%zu propagations, %zu tree states): %s",
           toString(result.status).c_str(), result.planning_time_s, result.propagations,
           result.tree_states, result.message.c_str());
  try {
    publish(result, *planner);
    if (traversability_pub_.getNumSubscribers() > 0) {
      const traversability::Heuristic h(planner->graph(), request.goal,
                                        request.settings.goal_radius);
      traversability_pub_.publish(traversabilityMarkers(
          h, planner->map()->getResolution(), params_.map_frame, params_.max_marker_vertices));
    }
  } catch (const std::exception& e) {
    // E.g. a goal off the map has no cost-to-go to draw; the result stands.
    ROS_DEBUG("tracked_planner: no traversability markers: %s", e.what());
  }
  return result;
}

void PlannerNode::publish(const planning::PlanResult& result, planning::TrackedPlanner& planner) {
  path_pub_.publish(pathMessage(result, params_.map_frame, ros::Time::now()));
  if (motions_pub_.getNumSubscribers() > 0) {
    motions_pub_.publish(
        motionMarkers(result.motions, params_.map_frame, params_.max_marker_motions));
  }
  if (robot_path_pub_.getNumSubscribers() > 0) {
    robot_path_pub_.publish(robotPathMarkers(result, planner.robot().vehicle, params_.map_frame));
  }
  if (!shutdown_) playback_->play(sampleMotion(result, params_.playback_step));
}

void PlannerNode::onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  PlanQuery q;
  q.goal = *msg;
  const auto result = plan(q);
  if (result.status != Status::kExactSolution) {
    ROS_WARN("tracked_planner: goal (%.2f, %.2f, %.2f): %s: %s", msg->pose.position.x,
             msg->pose.position.y, msg->pose.position.z, toString(result.status).c_str(),
             result.message.c_str());
  }
}

bool PlannerNode::onPlanService(tracked_planner::Plan::Request& req,
                                tracked_planner::Plan::Response& res) {
  const auto result = plan(queryOf(req.start, req.goal, req.goal_radius, req.planner,
                                   req.controls_per_step, req.time_limit, req.seed));
  fill(result, params_.map_frame, joints_, res);
  return true;  // failures are in res.status: the call itself succeeded
}

void PlannerNode::onPlanAction(const tracked_planner::PlanGoalConstPtr& goal) {
  // A cancel that came before this callback started counts too.
  action_cancel_ = action_server_->isPreemptRequested() || shutdown_;
  auto progress = [this](const planning::PlanProgress& p) {
    tracked_planner::PlanFeedback feedback;
    feedback.elapsed = p.elapsed_s;
    feedback.tree_size = p.expansions;
    feedback.best_h = p.best_h;
    action_server_->publishFeedback(feedback);
  };
  const auto result = plan(queryOf(goal->start, goal->goal, goal->goal_radius, goal->planner,
                                   goal->controls_per_step, goal->time_limit, goal->seed),
                           &action_cancel_, progress);
  tracked_planner::PlanResult res;
  fill(result, params_.map_frame, joints_, res);
  if (action_server_->isPreemptRequested() || action_cancel_) {
    action_server_->setPreempted(res, result.message);
  } else if (result.status == Status::kExactSolution) {
    action_server_->setSucceeded(res, result.message);
  } else {
    action_server_->setAborted(res, result.message);
  }
}

}  // namespace tracked_planner::ros_layer
