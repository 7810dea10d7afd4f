#include "tracked_planner/planning/planner_factory.h"

#include <functional>

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::planning {
namespace {

using Maker = std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr&)>;

template <typename P>
Maker maker() {
  return [](const ompl::control::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::map<std::string, Maker>& makers() {
  static const std::map<std::string, Maker> table{
      {"kpiece", maker<ompl::control::KPIECE1>()}, {"rrt", maker<ompl::control::RRT>()},
      {"sst", maker<ompl::control::SST>()},        {"est", maker<ompl::control::EST>()},
      {"pdst", maker<ompl::control::PDST>()},
  };
  return table;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : makers())
    names.push_back(name);
  return names;
}

ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::control::SpaceInformationPtr& si,
                                   const std::map<std::string, std::string>& params) {
  const auto it = makers().find(name);
  if (it == makers().end()) {
    std::string known;
    for (const auto& n : plannerNames())
      known += (known.empty() ? "" : ", ") + n;
    throw Error(Status::kInvalidInput, "unknown planner '" + name + "' (known: " + known + ")");
  }
  ompl::base::PlannerPtr planner = it->second(si);
  for (const auto& [key, value] : params) {
    if (!planner->params().hasParam(key)) {
      std::vector<std::string> names;
      planner->params().getParamNames(names);
      std::string known;
      for (const auto& n : names)
        known += (known.empty() ? "" : ", ") + n;
      throw Error(Status::kInvalidInput,
                  "planner '" + name + "' has no parameter '" + key + "' (known: " + known + ")");
    }
    bool accepted = false;
    try {
      accepted = planner->params().setParam(key, value);
    } catch (const std::exception&) {
      accepted = false;  // OMPL throws for values it cannot convert
    }
    if (!accepted) {
      throw Error(Status::kInvalidInput,
                  "planner '" + name + "' refuses " + key + " = '" + value + "'");
    }
  }
  return planner;
}

}  // namespace tracked_planner::planning
