#include "cli/cli_parsing.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "tracked_planner/common/status.h"

namespace tracked_planner::cli {

std::vector<double> parseNumbers(const std::string& text, std::size_t count,
                                 const std::string& what, bool optional_last) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos ||
        !std::isfinite(v)) {
      throw Error(Status::kInvalidInput, what + ": '" + item + "' is not a finite number");
    }
    values.push_back(v);
  }
  const bool ok = values.size() == count || (optional_last && values.size() + 1 == count);
  if (!ok) {
    throw Error(Status::kInvalidInput, what + ": expected " + std::to_string(count) +
                                           " comma-separated numbers, got '" + text + "'");
  }
  return values;
}

nlohmann::json toJson(const terrain::MapSummary& s) {
  return {
      {"resolution", s.resolution},
      {"bounds",
       {{"min", {s.min.x(), s.min.y(), s.min.z()}}, {"max", {s.max.x(), s.max.y(), s.max.z()}}}},
      {"occupied_leaves", s.occupied_leaves},
      {"occupied_voxels", s.occupied_voxels},
      {"nodes", s.nodes},
      {"memory_bytes", s.memory_bytes}};
}

std::uint32_t seedFrom(long long value, const std::string& what) {
  constexpr long long kMax = 4294967295LL;
  if (value < 1 || value > kMax) {
    throw Error(Status::kInvalidInput,
                what + " must be in [1, 4294967295], got " + std::to_string(value));
  }
  return static_cast<std::uint32_t>(value);
}

terrain::MapLoadOptions mapLoadOptions(double resolution, bool condition) {
  terrain::MapLoadOptions options;
  options.resolution = resolution;
  options.condition = condition;
  options.warn = [](const std::string& message) { std::cerr << "warning: " << message << "\n"; };
  return options;
}

std::string configPath(const std::string& file) {
  return std::string(TP_SOURCE_DIR) + "/config/" + file;
}

std::string scriptPath(const std::string& file) {
  if (const char* dir = std::getenv("TRACKED_PLANNER_SCRIPTS_DIR"))
    return std::string(dir) + "/" + file;
  return std::string(TP_SOURCE_DIR) + "/scripts/" + file;
}

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void runScript(const std::string& script, const std::string& args) {
  const std::string path = scriptPath(script);
  const std::string cmd = "/usr/bin/python3 " + shellQuote(path) + " " + args + " 1>&2";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    throw Error(Status::kError, script + " failed (exit status " + std::to_string(rc) + ")");
  }
}

void printJson(const nlohmann::json& value) {
  std::cout << value.dump(2) << std::endl;
}

}  // namespace tracked_planner::cli
