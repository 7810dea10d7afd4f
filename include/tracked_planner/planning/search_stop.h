#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

namespace tracked_planner::planning {

/// @brief Why a search stopped.
enum class StopReason { kNone, kCancelled, kTimeLimit, kTreeCap };

/// @brief A one-line description of a stop reason ("cancelled", "time limit reached", ...).
std::string describe(StopReason reason);

/// @brief The stop test of one search, shared by OMPL's termination condition (checked between
/// planner iterations) and the propagator (checked before every physics step).
///
/// Planner iterations can be long (k candidates of up to max_control_steps each), so checking
/// only between them would delay a cancel by a whole iteration; the propagator checks too and
/// abandons the motion. Thread-safe: candidate workers call check() concurrently. The first
/// reason seen sticks.
class SearchStop {
 public:
  using Clock = std::chrono::steady_clock;

  /// @brief Stops when `*cancel` becomes true (may be null), after `time_limit_s` from now, or
  /// when `capped()` returns true (may be empty; must be thread-safe).
  SearchStop(const std::atomic<bool>* cancel, double time_limit_s, std::function<bool()> capped);

  /// @brief True once the search must stop; cheap (atomic loads and a clock read).
  bool check() const;

  /// @brief The reason the search stopped (kNone while it runs).
  StopReason reason() const { return static_cast<StopReason>(reason_.load()); }

  /// @brief Seconds since construction.
  double elapsed() const;

  /// @brief When the search started.
  Clock::time_point start() const { return start_; }

 private:
  bool stopWith(StopReason reason) const;

  const std::atomic<bool>* cancel_;
  Clock::time_point start_;
  Clock::time_point deadline_;
  std::function<bool()> capped_;
  mutable std::atomic<int> reason_{static_cast<int>(StopReason::kNone)};
};

}  // namespace tracked_planner::planning
