#include "tracked_planner/common/yaml_fields.h"

namespace tracked_planner {

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(Status::kInvalidInput, "cannot read '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw Error(Status::kInvalidInput, "'" + path + "': " + e.what());
  }
}

std::string qualifiedKey(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

YAML::Node yamlSection(const YAML::Node& root, const std::string& key, const std::string& origin) {
  if (!root || root.IsNull()) return YAML::Node();
  if (!root.IsMap()) {
    throw Error(Status::kInvalidInput, origin + ": the top level must be a mapping of key: value");
  }
  return root[key];
}

}  // namespace tracked_planner
