#pragma once

#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace tracked_planner::test {

/// @brief A fresh temporary directory, removed with its content when the object dies.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/tracked_planner_test_XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// @brief Path of `name` inside the directory.
  std::string file(const std::string& name) const { return path_ + "/" + name; }

  /// @brief Writes `content` to `name` and returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }

 private:
  std::string path_;
};

}  // namespace tracked_planner::test
