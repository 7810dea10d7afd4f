#include "cli/bench_child.h"

#include <malloc.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <sstream>

#include "tracked_planner/common/status.h"

namespace tracked_planner::cli {
namespace {

double secondsOf(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

// Splits complete lines off `buffer` into messages; a line that is not JSON is kept as an
// error message rather than aborting the benchmark.
void takeLines(std::string& buffer, std::vector<nlohmann::json>& messages) {
  std::size_t end = 0;
  while ((end = buffer.find('\n')) != std::string::npos) {
    const std::string line = buffer.substr(0, end);
    buffer.erase(0, end + 1);
    if (line.empty()) continue;
    try {
      messages.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception&) {
      messages.push_back({{"status", "error"}, {"message", "unreadable child output"}});
    }
  }
}

}  // namespace

std::string ChildOutcome::describe() const {
  std::ostringstream out;
  if (timed_out) {
    out << "killed after " << static_cast<int>(wall_s) << " s (deadline)";
  } else if (exited) {
    out << "exit " << exit_code;
  } else {
    out << "signal " << signal << " (" << strsignal(signal) << ")";
  }
  return out.str();
}

bool ChildChannel::send(const nlohmann::json& message) {
  const std::string text = message.dump() + "\n";
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, double timeout_s) {
  // Freed heap of earlier runs would otherwise still be resident in the parent and count in
  // the child's RSS from the moment it is forked.
  malloc_trim(0);
  std::fflush(nullptr);
  int fds[2];
  if (pipe(fds) != 0) throw Error(Status::kError, "pipe failed");
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw Error(Status::kError, "fork failed");
  }
  if (pid == 0) {
    close(fds[0]);
    ChildChannel channel(fds[1]);
    int code = 0;
    try {
      body(channel);
    } catch (const std::exception& e) {
      channel.send({{"status", "error"}, {"message", e.what()}});
      code = 2;
    }
    // _exit: no atexit handlers or static destructors of the parent's state in the child.
    _exit(code);
  }
  close(fds[1]);
  ChildOutcome outcome;
  std::string buffer;
  char chunk[4096];
  bool open = true;
  while (open) {
    int wait_ms = -1;
    if (timeout_s > 0.0) {
      const double left =
          timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (left <= 0.0) {
        kill(pid, SIGKILL);
        outcome.timed_out = true;
        break;
      }
      wait_ms = static_cast<int>(left * 1000.0) + 1;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // deadline re-checked above
    const ssize_t n = read(fds[0], chunk, sizeof(chunk));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      open = false;
    } else {
      buffer.append(chunk, static_cast<std::size_t>(n));
      takeLines(buffer, outcome.messages);
    }
  }
  close(fds[0]);
  int status = 0;
  struct rusage usage {};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  outcome.exited = WIFEXITED(status);
  outcome.exit_code = outcome.exited ? WEXITSTATUS(status) : -1;
  outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  outcome.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
  outcome.user_cpu_s = secondsOf(usage.ru_utime);
  outcome.system_cpu_s = secondsOf(usage.ru_stime);
  return outcome;
}

}  // namespace tracked_planner::cli
