#include "tracked_planner/planning/search_stop.h"

namespace tracked_planner::planning {

std::string describe(StopReason reason) {
  switch (reason) {
    case StopReason::kCancelled:
      return "cancelled";
    case StopReason::kTimeLimit:
      return "time limit reached";
    case StopReason::kTreeCap:
      return "the tree reached max_tree_states";
    case StopReason::kNone:
      break;
  }
  return "the planner ended the search";
}

SearchStop::SearchStop(const std::atomic<bool>* cancel, double time_limit_s,
                       std::function<bool()> capped)
    : cancel_(cancel),
      start_(Clock::now()),
      deadline_(start_ + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(time_limit_s))),
      capped_(std::move(capped)) {}

bool SearchStop::stopWith(StopReason reason) const {
  int none = static_cast<int>(StopReason::kNone);
  reason_.compare_exchange_strong(none, static_cast<int>(reason));
  return true;
}

bool SearchStop::check() const {
  if (reason_.load(std::memory_order_relaxed) != static_cast<int>(StopReason::kNone)) return true;
  if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
    return stopWith(StopReason::kCancelled);
  }
  if (capped_ && capped_()) return stopWith(StopReason::kTreeCap);
  if (Clock::now() >= deadline_) return stopWith(StopReason::kTimeLimit);
  return false;
}

double SearchStop::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace tracked_planner::planning
