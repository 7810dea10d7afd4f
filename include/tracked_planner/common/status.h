#pragma once

#include <stdexcept>
#include <string>

namespace tracked_planner {

/// @brief Typed outcome of a core operation; the words are the `status` values of result.json.
enum class Status {
  kOk,
  kExactSolution,
  kApproximateSolution,
  kTimeout,
  kInvalidStart,
  kInvalidGoal,
  kUnreachableGoal,
  kInvalidInput,
  kError,
};

/// @brief The contract word for a status ("exact_solution", "invalid_goal", ...).
std::string toString(Status status);

/// @brief Parses a contract word back into a Status; throws Error(kInvalidInput) if unknown.
Status statusFromString(const std::string& word);

/// @brief Exception carrying a typed status and a one-line, human-readable message.
///
/// Core code throws it for bad input and failed preconditions; the CLI prints `what()` on one
/// line and exits non-zero, the planner facade turns it into a result status.
class Error : public std::runtime_error {
 public:
  /// @brief Creates an error with a status and a message naming the problem.
  Error(Status status, const std::string& message) : std::runtime_error(message), status_(status) {}

  /// @brief The typed status of this error.
  Status status() const { return status_; }

 private:
  Status status_;
};

}  // namespace tracked_planner
