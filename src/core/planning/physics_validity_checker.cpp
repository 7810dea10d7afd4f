#include "tracked_planner/planning/physics_validity_checker.h"

#include <cmath>

namespace tracked_planner::planning {

PhysicsValidityChecker::PhysicsValidityChecker(ompl::base::SpaceInformation* si,
                                               const PhysicsStateSpace* space,
                                               const ValidityLimits& limits)
    : ompl::base::StateValidityChecker(si), space_(space), limits_(limits) {}

bool PhysicsValidityChecker::isValid(const ompl::base::State* state) const {
  return whyInvalid(state).empty();
}

std::string PhysicsValidityChecker::whyInvalid(const ompl::base::State* state) const {
  const unsigned flags = space_->flags(state);
  if (flags & kFlagStopped) return "planning stopped during the motion to this state";
  if (flags & kFlagNonFinite) return "the simulation produced a non-finite state";
  if (flags & kFlagExploding) return "the simulation exploded (velocity above the physical bound)";
  if (flags & kFlagConstraint) return "a chain constraint error is past its bound (planar, hinge)";
  if (limits_.reject_chassis_contact && (flags & kFlagChassisContact)) {
    return "the chassis touches the terrain";
  }
  const Eigen::Matrix3d r = space_->chassisPose(state).linear();
  if (!r.allFinite()) return "the chassis orientation is not finite";
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(roll) > limits_.max_roll) return "the robot rolls over the limit";
  if (std::abs(pitch) > limits_.max_pitch) return "the robot pitches over the limit";
  if (!space_->satisfiesBounds(state)) return "the robot left the map";
  return "";
}

}  // namespace tracked_planner::planning
