#include "tracked_planner/common/robot_limits.h"

#include <cmath>
#include <sstream>
#include <string>

#include "tracked_planner/common/status.h"

namespace tracked_planner {
namespace {

void checkRange(const char* origin, const char* key, double value, double lo, double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  std::ostringstream os;
  os << origin << ": limits." << key << " = " << value << " is outside [" << lo << ", " << hi
     << "]";
  throw Error(Status::kInvalidInput, os.str());
}

[[noreturn]] void fail(const char* origin, const std::string& what) {
  throw Error(Status::kInvalidInput, std::string(origin) + ": " + what);
}

}  // namespace

void validate(const RobotLimits& l, const char* origin) {
  checkRange(origin, "max_slope_deg", l.max_slope_deg, 1.0, 89.0);
  checkRange(origin, "max_stairs_slope_deg", l.max_stairs_slope_deg, 1.0, 89.0);
  checkRange(origin, "max_step", l.max_step, 0.0, 5.0);
  checkRange(origin, "max_gap", l.max_gap, 0.0, 5.0);
  checkRange(origin, "min_clearance", l.min_clearance, 0.01, 10.0);
  checkRange(origin, "footprint_length", l.footprint_length, 0.01, 20.0);
  checkRange(origin, "footprint_width", l.footprint_width, 0.01, 20.0);
  checkRange(origin, "underbody_clearance", l.underbody_clearance, 0.0, 10.0);
  checkRange(origin, "underbody_radius", l.underbody_radius, 0.0, 10.0);
  checkRange(origin, "underbody_length", l.underbody_length, 0.0, 20.0);
  checkRange(origin, "underbody_width", l.underbody_width, 0.0, 20.0);
  if ((l.underbody_length > 0.0) != (l.underbody_width > 0.0)) {
    fail(origin, "limits.underbody_length and underbody_width must both be set or both be 0");
  }
  if (0.5 * std::hypot(l.underbody_length, l.underbody_width) > l.underbody_radius + 1e-6) {
    fail(origin, "limits.underbody_length x underbody_width must fit in underbody_radius");
  }
  if (l.max_stairs_slope_deg > l.max_slope_deg) {
    fail(origin, "limits.max_stairs_slope_deg must not exceed limits.max_slope_deg");
  }
  // Two floors in one column are at least min_clearance apart; a larger step would let an
  // edge jump between floors.
  if (l.max_step >= l.min_clearance) fail(origin, "limits.max_step must be below min_clearance");
  if (l.underbody_clearance >= l.min_clearance) {
    fail(origin, "limits.underbody_clearance must be below min_clearance");
  }
  if (l.footprint_width > l.footprint_length) {
    fail(origin,
         "limits.footprint_width must not exceed footprint_length (width is across the tracks)");
  }
}

}  // namespace tracked_planner
