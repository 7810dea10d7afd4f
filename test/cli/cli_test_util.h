#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

namespace tracked_planner::test {

/// @brief Outcome of running the CLI as a child process.
struct CliRun {
  int exit_code = -1;  ///< exit status, or 128 + signal when it died of one
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// @brief Runs `tracked_planner_cli ARGS` through the shell and captures both streams.
inline CliRun runCli(const std::string& args) {
  char err_name[] = "/tmp/tracked_planner_cli_err_XXXXXX";
  const int fd = mkstemp(err_name);
  if (fd >= 0) close(fd);
  const std::string err_file = err_name;
  const std::string cmd = std::string(TP_CLI_PATH) + " " + args + " 2>" + err_file;
  CliRun run;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    run.out.append(buf.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while ((n = fread(buf.data(), 1, buf.size(), f)) > 0)
      run.err.append(buf.data(), n);
    std::fclose(f);
  }
  std::remove(err_file.c_str());
  return run;
}

}  // namespace tracked_planner::test
