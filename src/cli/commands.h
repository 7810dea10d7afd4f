#pragma once

#include <CLI/CLI.hpp>

namespace tracked_planner::cli {

/// @brief Each subcommand of tracked_planner_cli lives in its own file and registers here.
/// The callback it installs prints JSON with --json, throws tracked_planner::Error on failure.
void registerConvertCommand(CLI::App& app);
void registerHeuristicCommand(CLI::App& app);
void registerSimulateCommand(CLI::App& app);

}  // namespace tracked_planner::cli
