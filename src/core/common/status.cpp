#include "tracked_planner/common/status.h"

#include <array>
#include <utility>

namespace tracked_planner {
namespace {

constexpr std::array<std::pair<Status, const char*>, 9> kWords{{
    {Status::kOk, "ok"},
    {Status::kExactSolution, "exact_solution"},
    {Status::kApproximateSolution, "approximate_solution"},
    {Status::kTimeout, "timeout"},
    {Status::kInvalidStart, "invalid_start"},
    {Status::kInvalidGoal, "invalid_goal"},
    {Status::kUnreachableGoal, "unreachable_goal"},
    {Status::kInvalidInput, "invalid_input"},
    {Status::kError, "error"},
}};

}  // namespace

std::string toString(Status status) {
  for (const auto& [s, word] : kWords) {
    if (s == status) return word;
  }
  return "error";
}

Status statusFromString(const std::string& word) {
  for (const auto& [s, w] : kWords) {
    if (word == w) return s;
  }
  throw Error(Status::kInvalidInput, "unknown status '" + word + "'");
}

}  // namespace tracked_planner
