#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "tracked_planner/common/status.h"

int main(int argc, char** argv) {
  CLI::App app{"tracked_planner_cli: offline map conversion, simulation, heuristics and planning"};
  app.require_subcommand(1);
  tracked_planner::cli::registerConvertCommand(app);
  tracked_planner::cli::registerSimulateCommand(app);
  tracked_planner::cli::registerHeuristicCommand(app);
  tracked_planner::cli::registerPlanCommand(app);
  tracked_planner::cli::registerBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tracked_planner::cli::ExitCode& e) {
    return e.code;
  } catch (const tracked_planner::Error& e) {
    std::cerr << "error (" << tracked_planner::toString(e.status()) << "): " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
