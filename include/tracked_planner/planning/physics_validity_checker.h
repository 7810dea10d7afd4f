#pragma once

#include <cmath>

#include <ompl/base/StateValidityChecker.h>

#include "tracked_planner/planning/physics_state_space.h"

namespace tracked_planner::planning {

/// @brief Limits that make a simulated state unusable for planning.
struct ValidityLimits {
  double max_roll = 45.0 * M_PI / 180.0;   ///< rad (PlannerSettings::max_roll_deg)
  double max_pitch = 50.0 * M_PI / 180.0;  ///< rad (PlannerSettings::max_pitch_deg)
  bool reject_chassis_contact = true;
};

/// @brief A state is valid when the simulation that produced it stayed finite and bounded, the
/// chassis did not touch the terrain, the robot has not rolled over and it is on the map.
class PhysicsValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// @brief A checker for states of `space`.
  PhysicsValidityChecker(ompl::base::SpaceInformation* si, const PhysicsStateSpace* space,
                         const ValidityLimits& limits);

  /// @brief See the class comment.
  bool isValid(const ompl::base::State* state) const override;

  /// @brief The reason a state is invalid ("" if valid), for messages.
  std::string whyInvalid(const ompl::base::State* state) const;

 private:
  const PhysicsStateSpace* space_;
  ValidityLimits limits_;
};

}  // namespace tracked_planner::planning
