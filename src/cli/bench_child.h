#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tracked_planner::cli {

/// @brief What a benchmark child reported and how it ended.
struct ChildOutcome {
  /// JSON messages the child sent, in order (one per ChildChannel::send). A child that
  /// crashes keeps the messages it sent before the crash.
  std::vector<nlohmann::json> messages;
  bool exited = false;       ///< ended through exit (not a signal)
  int exit_code = -1;        ///< exit status when `exited`
  int signal = 0;            ///< the signal that ended it otherwise
  bool timed_out = false;    ///< killed by the parent after the deadline
  double peak_rss_mb = 0.0;  ///< the child's maximum resident set (wait4's ru_maxrss)
  double user_cpu_s = 0.0;   ///< CPU time of the child (all its threads)
  double system_cpu_s = 0.0;
  double wall_s = 0.0;  ///< fork to reap

  /// @brief "exit 0", "signal 11 (Segmentation fault)", "killed after 130 s"...
  std::string describe() const;
};

/// @brief The child's side of the pipe: each send() is one JSON line the parent keeps even if
/// the child dies later (so a crash in a late stage does not lose the earlier figures).
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  /// @brief Writes one message; returns false if the pipe is gone.
  bool send(const nlohmann::json& message);

 private:
  int fd_;
};

/// @brief Runs `body` in a forked child process and collects its messages and resource use.
///
/// Why a child per run: the peak RSS wait4 reports is that run's alone, a crash or a leak
/// cannot spoil the next run, and no state (caches, pools, ODE globals) carries over. The
/// parent kills the child (SIGKILL) when it runs longer than `timeout_s` (<= 0: no limit).
/// Exceptions thrown by `body` are sent as {"status": "error", "message": ...}.
ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, double timeout_s);

}  // namespace tracked_planner::cli
