#pragma once

#include <CLI/CLI.hpp>

namespace tracked_planner::cli {

/// @brief Each subcommand of tracked_planner_cli lives in its own file and registers here.
/// The callback it installs prints JSON with --json, throws tracked_planner::Error on failure.
void registerConvertCommand(CLI::App& app);
void registerSimulateCommand(CLI::App& app);
void registerHeuristicCommand(CLI::App& app);
void registerPlanCommand(CLI::App& app);
void registerBenchCommand(CLI::App& app);

/// @brief Thrown by a subcommand that has already reported its outcome and only needs
/// main() to exit with `code`.
struct ExitCode {
  int code;
};

}  // namespace tracked_planner::cli
