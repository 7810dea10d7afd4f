#pragma once

#include <map>
#include <set>
#include <string>

namespace tracked_planner::terrain {

/// @brief A parsed `NAME[:k=v,k=v]` world specification.
class WorldSpec {
 public:
  /// @brief Parses the spec; throws Error(kInvalidInput) on malformed or non-finite values.
  ///
  /// Messages name the spec as `label`, by default "builtin world 'NAME'".
  explicit WorldSpec(const std::string& spec, const std::string& label = "");

  /// @brief The world's name (text before the first ':').
  const std::string& name() const { return name_; }

  /// @brief The value of `key`, or `fallback` if absent; records the key as known.
  double get(const std::string& key, double fallback);

  /// @brief Throws Error(kInvalidInput) naming any parameter no get() asked for.
  void rejectUnknown() const;

 private:
  std::string name_;
  std::string label_;
  std::map<std::string, double> values_;
  std::set<std::string> known_;
};

}  // namespace tracked_planner::terrain
