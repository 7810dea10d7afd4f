#pragma once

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

/// @brief The JSON form of a map summary (resolution, bounds, counts, memory).
nlohmann::json toJson(const terrain::MapSummary& summary);

/// @brief Prints `value` as indented JSON on stdout.
void printJson(const nlohmann::json& value);

}  // namespace tracked_planner::cli
