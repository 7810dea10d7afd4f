#include "tracked_planner/terrain/world_spec.h"

#include <cmath>
#include <sstream>

#include "tracked_planner/common/status.h"

namespace tracked_planner::terrain {

WorldSpec::WorldSpec(const std::string& spec, const std::string& label) {
  const auto colon = spec.find(':');
  name_ = spec.substr(0, colon);
  label_ = label.empty() ? "builtin world '" + name_ + "'" : label;
  if (colon == std::string::npos) return;
  std::istringstream params(spec.substr(colon + 1));
  std::string item;
  while (std::getline(params, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw Error(Status::kInvalidInput, label_ + ": parameter '" + item + "' is not key=value");
    }
    const std::string key = item.substr(0, eq);
    const std::string text = item.substr(eq + 1);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value)) {
      throw Error(Status::kInvalidInput,
                  label_ + ": parameter '" + key + "' needs a finite number, got '" + text + "'");
    }
    values_[key] = value;
  }
}

double WorldSpec::get(const std::string& key, double fallback) {
  known_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

void WorldSpec::rejectUnknown() const {
  for (const auto& [key, value] : values_) {
    if (!known_.count(key)) {
      throw Error(Status::kInvalidInput, label_ + " has no parameter '" + key + "'");
    }
  }
}

}  // namespace tracked_planner::terrain
