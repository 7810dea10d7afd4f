#pragma once

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner {

/// @brief Parses a YAML file; throws Error(kInvalidInput) naming the file when it cannot be
/// read or is not YAML.
YAML::Node loadYamlFile(const std::string& path);

/// @brief `section.key`, or `key` alone for the top level (empty section).
std::string qualifiedKey(const std::string& section, const std::string& key);

/// @brief The value of `key` in the file's top-level mapping `root` (a null node when absent);
/// throws Error(kInvalidInput) starting with `origin` when `root` is not a mapping.
YAML::Node yamlSection(const YAML::Node& root, const std::string& key, const std::string& origin);

/// @brief The keys of one YAML mapping and the members of a settings struct S they set: the
/// one way the settings files (traversability, planner, robot) are read.
///
/// A missing key keeps the member's value. An unknown key, a value of the wrong type and a
/// node that is not a mapping throw Error(kInvalidInput) whose message starts with `origin`
/// (the file, or what the settings are) and names the key as `section.key`. Numeric fields may
/// carry an inclusive range, checked by checkRanges() (validation, not reading, so values set
/// in code are checked the same way).
template <typename S>
class YamlFields {
 public:
  /// @brief Reads one value into the settings (enums, maps, nested sections); may throw
  /// YAML::Exception for a bad value or Error with its own message.
  using Reader = std::function<void(const YAML::Node& value, S& settings)>;

  /// @brief `key` sets `member`, converted by yaml-cpp.
  template <typename T>
  YamlFields& add(std::string key, T S::*member) {
    return add(std::move(key), [member](const YAML::Node& v, S& s) { s.*member = v.as<T>(); });
  }

  /// @brief `key` sets the numeric `member`, which validation requires to be finite and in
  /// [min, max].
  template <typename T>
  YamlFields& add(std::string key, T S::*member, double min, double max) {
    const std::string name = key;
    ranges_.push_back(
        {name, [member](const S& s) { return static_cast<double>(s.*member); }, min, max});
    return add(std::move(key), member);
  }

  /// @brief `key` is read by `read`.
  YamlFields& add(std::string key, Reader read) {
    return addField(std::move(key),
                    [read = std::move(read)](const YAML::Node& v, S& s, const std::string&,
                                             const std::string&) { read(v, s); });
  }

  /// @brief `key` is a nested mapping read by `table` into `*part(settings)` (`part` returns a
  /// pointer to the nested struct; `table` must outlive this one); its keys are named
  /// `section.key.subkey` in messages.
  template <typename T, typename Part>
  YamlFields& addSection(std::string key, const YamlFields<T>& table, Part part) {
    return addField(std::move(key),
                    [&table, part](const YAML::Node& v, S& s, const std::string& section,
                                   const std::string& origin) {
                      T* nested = part(s);
                      table.read(v, section, origin, nested);
                    });
  }

  /// @brief Reads the mapping `node` (null or missing: nothing to read) into `settings`.
  void read(const YAML::Node& node, const std::string& section, const std::string& origin,
            S* settings) const {
    if (!node || node.IsNull()) return;
    if (!node.IsMap()) fail(origin, nameOf(section) + " must be a mapping of key: value");
    for (const auto& kv : node) {
      std::string key;
      try {
        key = kv.first.as<std::string>();
      } catch (const YAML::Exception&) {
        fail(origin, "a key of " + nameOf(section) + " is not a string");
      }
      const Field* field = find(key);
      if (!field) fail(origin, "unknown key " + qualifiedKey(section, key));
      try {
        field->read(kv.second, *settings, qualifiedKey(section, key), origin);
      } catch (const YAML::Exception&) {
        std::string value;
        if (kv.second.IsScalar()) value = " '" + kv.second.Scalar() + "'";
        fail(origin, "bad value" + value + " for " + qualifiedKey(section, key));
      }
    }
  }

  /// @brief Throws Error(kInvalidInput) "<prefix>key = v is outside [min, max]" for the first
  /// ranged field whose value is not finite or out of its range.
  void checkRanges(const S& settings, const std::string& prefix) const {
    for (const auto& r : ranges_) {
      const double v = r.value(settings);
      if (!std::isfinite(v) || v < r.min || v > r.max) {
        std::ostringstream os;
        os << prefix << r.key << " = " << v << " is outside [" << r.min << ", " << r.max << "]";
        throw Error(Status::kInvalidInput, os.str());
      }
    }
  }

 private:
  // Reads one value; gets the value's qualified key and the origin for nested sections.
  using FieldReader = std::function<void(const YAML::Node& value, S& settings,
                                         const std::string& section, const std::string& origin)>;
  struct Field {
    std::string key;
    FieldReader read;
  };

  YamlFields& addField(std::string key, FieldReader read) {
    fields_.push_back({std::move(key), std::move(read)});
    return *this;
  }

  struct Range {
    std::string key;
    std::function<double(const S&)> value;
    double min;
    double max;
  };

  const Field* find(const std::string& key) const {
    for (const auto& f : fields_) {
      if (f.key == key) return &f;
    }
    return nullptr;
  }

  static std::string nameOf(const std::string& section) {
    return section.empty() ? std::string("the top level") : section;
  }

  [[noreturn]] static void fail(const std::string& origin, const std::string& what) {
    throw Error(Status::kInvalidInput, origin + ": " + what);
  }

  std::vector<Field> fields_;
  std::vector<Range> ranges_;
};

}  // namespace tracked_planner
