#pragma once

#include <vector>

#include <Eigen/Core>

namespace tracked_planner::physics {

/// @brief The closed loop of a track's pitch line around its wheels, in the track plane.
///
/// Coordinates are (x, z) of the carrier's frame (the chassis, or a flipper). The loop wraps the
/// wheels on the convex hull of their axles at each wheel's pitch radius: arcs around the
/// wheels joined by their outer common tangents (a flipper tapers from its big wheel to its tip
/// wheel), run counter-clockwise (seen from +y: along +x on the bottom run). Wheels inside the
/// hull do not shape the loop.
class TrackPath {
 public:
  /// @brief A point of the loop with its unit tangent (counter-clockwise) and outward normal.
  struct Sample {
    Eigen::Vector2d point;
    Eigen::Vector2d tangent;
    Eigen::Vector2d outward;
  };

  /// @brief Builds the loop around axles `centres` with the common pitch `radius` (> 0).
  TrackPath(const std::vector<Eigen::Vector2d>& centres, double radius);
  /// @brief Builds the loop around axles `centres`, wheel i with pitch radius `radii[i]` (> 0).
  ///
  /// Throws Error(kInvalidInput) when a hull wheel has no outer tangent to its neighbour (one
  /// circle inside the other) or the wheels coincide.
  TrackPath(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& radii);

  /// @brief Total loop length (m).
  double length() const { return length_; }
  /// @brief The point at arc length s (wrapped into [0, length)).
  Sample at(double s) const;
  /// @brief The loop point nearest to p (in the track plane).
  Sample nearest(const Eigen::Vector2d& p) const;
  /// @brief Indices (into the constructor's centres) of the axles on the hull, in loop order.
  const std::vector<int>& hull() const { return hull_; }
  /// @brief Hinge points of a closed chain of n equal chords whose ends lie on the loop.
  ///
  /// The pitch (chord length) is found so that the chain closes exactly; it is slightly shorter
  /// than length()/n because chords cut the arcs. `pitch` receives it.
  std::vector<Eigen::Vector2d> chainHinges(int n, double* pitch) const;

 private:
  struct Piece {
    bool arc = false;
    Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< Segment start, or arc centre.
    Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< Segment end (unused for arcs).
    double radius = 0.0;                          ///< Arc radius (unused for segments).
    double angle0 = 0.0;                          ///< Arc start angle of the outward normal.
    double sweep = 0.0;                           ///< Arc sweep (rad, positive).
    double s0 = 0.0;                              ///< Arc length at the piece start.
    double len = 0.0;
    // Precomputed for nearest() (no trigonometry per query): segment direction, or the arc's
    // outward normals at its start and end, its bisector and the cosine of half its sweep.
    Eigen::Vector2d u0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d u1 = Eigen::Vector2d::Zero();
    Eigen::Vector2d mid = Eigen::Vector2d::Zero();
    double cos_half = 1.0;
  };
  Sample samplePiece(const Piece& piece, double ds) const;

  double length_ = 0.0;
  std::vector<int> hull_;
  std::vector<Piece> pieces_;
};

}  // namespace tracked_planner::physics
