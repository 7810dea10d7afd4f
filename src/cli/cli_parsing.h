#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/map_summary.h"

namespace tracked_planner::cli {

/// @brief Parses "a,b,c" into exactly `count` finite numbers (or `count - 1` when
/// `optional_last`); throws Error(kInvalidInput) naming `what` otherwise.
std::vector<double> parseNumbers(const std::string& text, std::size_t count,
                                 const std::string& what, bool optional_last = false);

/// @brief A seed flag's value as the planner's seed; throws Error(kInvalidInput) naming `what`
/// and the range [1, 4294967295] otherwise (OMPL cannot take 0).
std::uint32_t seedFrom(long long value, const std::string& what);

/// @brief The JSON form of a map summary (resolution, bounds, counts, memory).
nlohmann::json toJson(const terrain::MapSummary& summary);

/// @brief Map loading options of a command: `resolution`, conditioning on or off, and the
/// loader's warnings (a cloud sparser than the voxels, ...) on stderr.
terrain::MapLoadOptions mapLoadOptions(double resolution, bool condition);

/// @brief Path of a file in the package's config/ folder.
std::string configPath(const std::string& file);

/// @brief Path of a helper script: in $TRACKED_PLANNER_SCRIPTS_DIR if set, else in the
/// package's scripts/ folder.
std::string scriptPath(const std::string& file);

/// @brief Runs a Python helper script from scripts/ with Debian's python3 and `args` (already
/// shell-quoted); its output goes to stderr. Throws Error(kError) if it fails.
void runScript(const std::string& script, const std::string& args);

/// @brief Quotes a string for the shell.
std::string shellQuote(const std::string& text);

/// @brief Prints `value` as indented JSON on stdout.
void printJson(const nlohmann::json& value);

}  // namespace tracked_planner::cli
