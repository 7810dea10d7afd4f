#pragma once

#include <optional>

#include <Eigen/Dense>

namespace tracked_planner {

/// @brief Least-squares plane z = c + a dx + b dy over samples added one by one (the normal
/// equations); the start placement's footprint plane and the graph's robot-size plane.
class PlaneFit {
 public:
  /// @brief Adds the sample at offset (dx, dy) with height z.
  void add(double dx, double dy, double z) {
    const Eigen::Vector3d a(1.0, dx, dy);
    ata_ += a * a.transpose();
    atb_ += a * z;
    ++count_;
  }

  /// @brief Samples added so far.
  int count() const { return count_; }

  /// @brief (c, a, b), or nothing with fewer than `min_samples` samples or a singular system.
  std::optional<Eigen::Vector3d> solve(int min_samples = 6) const {
    if (count_ < min_samples) return std::nullopt;
    const Eigen::Vector3d p = ata_.ldlt().solve(atb_);
    if (!p.allFinite()) return std::nullopt;
    return p;
  }

 private:
  Eigen::Matrix3d ata_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb_ = Eigen::Vector3d::Zero();
  int count_ = 0;
};

}  // namespace tracked_planner
