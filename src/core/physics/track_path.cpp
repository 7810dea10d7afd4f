#include "tracked_planner/physics/track_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracked_planner/common/status.h"

namespace tracked_planner::physics {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double wrapPositive(double angle) {
  angle = std::fmod(angle, kTwoPi);
  return angle < 0.0 ? angle + kTwoPi : angle;
}

// Andrew's monotone chain; counter-clockwise, collinear points dropped.
std::vector<int> convexHull(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<int> idx(pts.size());
  for (size_t i = 0; i < idx.size(); ++i)
    idx[i] = static_cast<int>(i);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return pts[a].x() < pts[b].x() || (pts[a].x() == pts[b].x() && pts[a].y() < pts[b].y());
  });
  std::vector<int> hull(2 * idx.size());
  size_t k = 0;
  for (int i : idx) {
    while (k >= 2 && cross(pts[hull[k - 2]], pts[hull[k - 1]], pts[i]) <= 1e-12)
      --k;
    hull[k++] = i;
  }
  for (size_t j = idx.size() - 1, t = k + 1; j-- > 0;) {
    const int i = idx[j];
    while (k >= t && cross(pts[hull[k - 2]], pts[hull[k - 1]], pts[i]) <= 1e-12)
      --k;
    hull[k++] = i;
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

}  // namespace

TrackPath::TrackPath(const std::vector<Eigen::Vector2d>& centres, double radius)
    : TrackPath(centres, std::vector<double>(centres.size(), radius)) {}

TrackPath::TrackPath(const std::vector<Eigen::Vector2d>& centres,
                     const std::vector<double>& radii) {
  if (centres.size() < 2 || radii.size() != centres.size() ||
      std::any_of(radii.begin(), radii.end(), [](double r) { return !(r > 0.0); })) {
    throw Error(Status::kInvalidInput,
                "track path needs at least two wheels and a positive radius for each");
  }
  hull_ = convexHull(centres);
  if (hull_.size() < 2) throw Error(Status::kInvalidInput, "track wheels coincide");
  const size_t n = hull_.size();
  // Outward normal of the outer common tangent from hull wheel i to i + 1: with u the unit
  // direction between the axles and v its outward perpendicular, n = a u + b v where
  // a = (r_i - r_i+1) / distance (the tangent touches both circles) and b = sqrt(1 - a^2).
  std::vector<Eigen::Vector2d> outward(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d delta = centres[hull_[(i + 1) % n]] - centres[hull_[i]];
    const double distance = delta.norm();
    const double a = (radii[hull_[i]] - radii[hull_[(i + 1) % n]]) / distance;
    if (std::abs(a) >= 1.0) throw Error(Status::kInvalidInput, "a track wheel lies inside another");
    const Eigen::Vector2d u = delta / distance;
    outward[i] = a * u + std::sqrt(1.0 - a * a) * Eigen::Vector2d(u.y(), -u.x());
  }
  double s = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const int w0 = hull_[i];
    const int w1 = hull_[(i + 1) % n];
    Piece line;
    line.a = centres[w0] + radii[w0] * outward[i];
    line.b = centres[w1] + radii[w1] * outward[i];
    line.s0 = s;
    line.len = (line.b - line.a).norm();
    line.u0 = (line.b - line.a).normalized();
    s += line.len;
    pieces_.push_back(line);
    Piece arc;
    arc.arc = true;
    arc.a = centres[w1];
    arc.radius = radii[w1];
    arc.angle0 = std::atan2(outward[i].y(), outward[i].x());
    const Eigen::Vector2d& o1 = outward[(i + 1) % n];
    arc.sweep = wrapPositive(std::atan2(o1.y(), o1.x()) - arc.angle0);
    arc.s0 = s;
    arc.len = arc.radius * arc.sweep;
    arc.u0 = outward[i];
    arc.u1 = o1;
    const double half = arc.angle0 + 0.5 * arc.sweep;
    arc.mid = Eigen::Vector2d(std::cos(half), std::sin(half));
    arc.cos_half = std::cos(0.5 * arc.sweep);
    s += arc.len;
    pieces_.push_back(arc);
  }
  length_ = s;
}

TrackPath::Sample TrackPath::samplePiece(const Piece& piece, double ds) const {
  Sample out;
  if (piece.arc) {
    const double theta = piece.angle0 + ds / piece.radius;
    out.outward = Eigen::Vector2d(std::cos(theta), std::sin(theta));
    out.point = piece.a + piece.radius * out.outward;
    out.tangent = Eigen::Vector2d(-out.outward.y(), out.outward.x());
  } else {
    out.tangent = (piece.b - piece.a).normalized();
    out.outward = Eigen::Vector2d(out.tangent.y(), -out.tangent.x());
    out.point = piece.a + ds * out.tangent;
  }
  return out;
}

TrackPath::Sample TrackPath::at(double s) const {
  s = std::fmod(s, length_);
  if (s < 0.0) s += length_;
  for (const Piece& piece : pieces_) {
    if (s <= piece.s0 + piece.len) return samplePiece(piece, std::max(0.0, s - piece.s0));
  }
  return samplePiece(pieces_.back(), pieces_.back().len);
}

TrackPath::Sample TrackPath::nearest(const Eigen::Vector2d& p) const {
  // Called for every belt contact of the surface model each step: the arcs are tested with
  // their precomputed end normals and bisector instead of atan2/cos/sin (which were 6 % of a
  // surface step).
  Sample best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Piece& piece : pieces_) {
    Sample s;
    if (piece.arc) {
      const Eigen::Vector2d r = p - piece.a;
      const double len = r.norm();
      if (len > 1e-12 && r.dot(piece.mid) >= len * piece.cos_half) {
        s.outward = r / len;  // inside the sweep: the radial projection
      } else {
        // Outside: the nearer end (by angle, i.e. the larger cosine).
        s.outward = r.dot(piece.u1) > r.dot(piece.u0) ? piece.u1 : piece.u0;
      }
      s.point = piece.a + piece.radius * s.outward;
      s.tangent = Eigen::Vector2d(-s.outward.y(), s.outward.x());
    } else {
      const Eigen::Vector2d d = piece.b - piece.a;
      const double ds =
          std::clamp((p - piece.a).dot(d) / std::max(d.squaredNorm(), 1e-18), 0.0, 1.0) * piece.len;
      s.tangent = piece.u0;
      s.outward = Eigen::Vector2d(s.tangent.y(), -s.tangent.x());
      s.point = piece.a + ds * s.tangent;
    }
    const double dist = (s.point - p).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best = s;
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> TrackPath::chainHinges(int n, double* pitch) const {
  // Arc length reached after n chords of length p (each chord ends on the loop).
  auto walk = [&](double p, std::vector<double>* stations) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      if (stations) stations->push_back(s);
      const Eigen::Vector2d from = at(s).point;
      double lo = s + p;  // chord <= arc, so the chord end is at least p further on
      double hi = s + 2.0 * p;
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((at(mid).point - from).norm() < p ? lo : hi) = mid;
      }
      s = 0.5 * (lo + hi);
    }
    return s;
  };
  double lo = 0.7 * length_ / n;
  double hi = length_ / n;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (walk(mid, nullptr) < length_ ? lo : hi) = mid;
  }
  const double p = 0.5 * (lo + hi);
  std::vector<double> stations;
  walk(p, &stations);
  std::vector<Eigen::Vector2d> hinges;
  hinges.reserve(n);
  for (double s : stations)
    hinges.push_back(at(s).point);
  if (pitch) *pitch = p;
  return hinges;
}

}  // namespace tracked_planner::physics
