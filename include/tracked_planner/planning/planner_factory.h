#pragma once

#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>

namespace tracked_planner::planning {

/// @brief Planner names accepted by makePlanner().
std::vector<std::string> plannerNames();

/// @brief Creates an OMPL control planner by name (kpiece = KPIECE1, rrt, sst, est, pdst) and
/// sets its parameters through its ParamSet. Unknown names, unknown parameters and values the
/// planner refuses throw Error(kInvalidInput).
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::control::SpaceInformationPtr& si,
                                   const std::map<std::string, std::string>& params = {});

}  // namespace tracked_planner::planning
