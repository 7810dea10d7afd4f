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

double ContactGoal::headingPenalty(const Eigen::Isometry3d& chassis) const {
  if (!yaw_) return 0.0;
  const double excess = headingError(chassis, *yaw_) - yaw_tolerance_;
  return excess > 0.0 ? getThreshold() + kMetresPerRadian * excess : 0.0;
}

double ContactGoal::distanceOf(const Eigen::Isometry3d& chassis) const {
  return (contactPointOf(chassis, space_->groundOffset()) - goal_).norm() + headingPenalty(chassis);
}

double ContactGoal::distanceGoal(const ompl::base::State* state) const {
  return distanceOf(space_->chassisPose(state));
}

bool ContactGoal::contains(const ompl::base::State* state) const {
  return distanceGoal(state) <= getThreshold();
}

bool ContactGoal::isSatisfied(const ompl::base::State* state, double* distance) const {
  const Eigen::Isometry3d chassis = space_->chassisPose(state);
  const Eigen::Vector3d contact = contactPointOf(chassis, space_->groundOffset());
  const double penalty = headingPenalty(chassis);
  const double d = (contact - goal_).norm() + penalty;
  const bool satisfied = d <= getThreshold();
  if (satisfied) reached_.store(true);
  if (distance != nullptr) {
    *distance = d;
    if (heuristic_ && !satisfied) {
      const double h = heuristic_->h(contact);
      *distance = std::isfinite(h) ? h + penalty : kUnreachableDistance;
    }
  }
  return satisfied;
}

bool ContactGoal::isSatisfied(const ompl::base::State* state) const {
  return isSatisfied(state, nullptr);
}

}  // namespace tracked_planner::planning
