#include "tracked_planner/planning/contact_goal.h"

#include <cmath>

#include "tracked_planner/common/heading.h"
#include "tracked_planner/planning/plan_validation.h"

namespace tracked_planner::planning {
namespace {
constexpr double kMetresPerRadian = 0.5;  // about the robot's half length
}  // namespace

double headingError(const Eigen::Isometry3d& chassis, double yaw) {
  return std::abs(std::remainder(headingOf(chassis.rotation()) - yaw, 2.0 * M_PI));
}

ContactGoal::ContactGoal(const ompl::base::SpaceInformationPtr& si, const PhysicsStateSpace* space,
                         const Eigen::Vector3d& goal, double radius, std::optional<double> yaw,
                         double yaw_tolerance)
    : ompl::base::GoalRegion(si),
      space_(space),
      goal_(goal),
      yaw_(yaw),
      yaw_tolerance_(yaw_tolerance) {
  setThreshold(radius);
}

double ContactGoal::distanceOf(const Eigen::Isometry3d& chassis) const {
  double d = (contactPointOf(chassis, space_->groundOffset()) - goal_).norm();
  if (yaw_) {
    const double excess = headingError(chassis, *yaw_) - yaw_tolerance_;
    if (excess > 0.0) d += getThreshold() + kMetresPerRadian * excess;
  }
  return d;
}

double ContactGoal::distanceGoal(const ompl::base::State* state) const {
  return distanceOf(space_->chassisPose(state));
}

bool ContactGoal::isSatisfied(const ompl::base::State* state, double* distance) const {
  const bool satisfied = ompl::base::GoalRegion::isSatisfied(state, distance);
  if (satisfied) reached_.store(true);
  return satisfied;
}

bool ContactGoal::isSatisfied(const ompl::base::State* state) const {
  return isSatisfied(state, nullptr);
}

}  // namespace tracked_planner::planning
