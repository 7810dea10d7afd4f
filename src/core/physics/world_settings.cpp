#include "tracked_planner/physics/world_settings.h"

#include <cmath>
#include <string>

#include "tracked_planner/common/status.h"

namespace tracked_planner::physics {
namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw Error(Status::kInvalidInput, "bad world settings: " + what);
}

void checkMaterial(const ContactMaterial& m, const std::string& name) {
  check(std::isfinite(m.mu) && m.mu >= 0.0, name + ".mu must be >= 0");
  check(std::isfinite(m.mu2) && m.mu2 >= 0.0, name + ".mu2 must be >= 0");
  check(std::isfinite(m.soft_erp) && m.soft_erp > 0.0 && m.soft_erp <= 1.0,
        name + ".soft_erp must be in (0, 1]");
  check(std::isfinite(m.soft_cfm) && m.soft_cfm >= 0.0, name + ".soft_cfm must be >= 0");
  check(std::isfinite(m.slip1) && m.slip1 >= 0.0, name + ".slip1 must be >= 0");
}

}  // namespace

void validate(const WorldSettings& s) {
  check(std::isfinite(s.step) && s.step > 0.0 && s.step <= 0.05, "step must be in (0, 0.05] s");
  check(s.iterations >= 1 && s.iterations <= 1000, "iterations must be in [1, 1000]");
  check(s.surface_iterations >= 1 && s.surface_iterations <= 1000,
        "surface_iterations must be in [1, 1000]");
  check(s.chain_substeps >= 1 && s.chain_substeps <= 16, "chain_substeps must be in [1, 16]");
  check(std::isfinite(s.erp) && s.erp > 0.0 && s.erp <= 1.0, "erp must be in (0, 1]");
  check(std::isfinite(s.chain_erp) && s.chain_erp >= 0.0 && s.chain_erp <= 1.0,
        "chain_erp must be in [0, 1] (0: erp)");
  check(s.chain_solver == "quickstep" || s.chain_solver == "loop_blocks",
        "chain_solver must be quickstep or loop_blocks, not '" + s.chain_solver + "'");
  check(s.chain_solver == "quickstep" || !s.chain_warm_start,
        "chain_warm_start works with the quickstep chain solver only");
  check(s.chain_projection >= 0 && s.chain_projection <= 3,
        "chain_projection must be 0, 1, 2 or 3");
  check(std::isfinite(s.chain_projection_threshold) && s.chain_projection_threshold >= 0.0,
        "chain_projection_threshold must be >= 0");
  check(std::isfinite(s.chain_link_max_rate) && s.chain_link_max_rate >= 0.0,
        "chain_link_max_rate must be >= 0");
  check(std::isfinite(s.cfm) && s.cfm >= 0.0, "cfm must be >= 0");
  check(std::isfinite(s.gravity), "gravity must be finite");
  check(std::isfinite(s.surface_layer) && s.surface_layer >= 0.0, "surface_layer must be >= 0");
  check(std::isfinite(s.max_correcting_vel) && s.max_correcting_vel > 0.0,
        "max_correcting_vel must be > 0");
  check(s.max_contacts_per_geom >= 1 && s.max_contacts_per_geom <= 64,
        "max_contacts_per_geom must be in [1, 64]");
  check(std::isfinite(s.settle_time) && s.settle_time >= 0.0, "settle_time must be >= 0");
  checkMaterial(s.track_terrain, "track_terrain");
  check(std::isfinite(s.belt_slip) && s.belt_slip >= 0.0, "belt_slip must be >= 0");
  checkMaterial(s.wheel_track, "wheel_track");
  checkMaterial(s.sprocket_link, "sprocket_link");
  checkMaterial(s.chassis_terrain, "chassis_terrain");
  checkMaterial(s.default_material, "default");
}

namespace {

// (erp, cfm) at step h for the spring and damper that (erp, cfm) mean at step h0.
void rescale(double h0, double h, double* erp, double* cfm) {
  const double k = *erp / (h0 * *cfm);
  const double c = (1.0 - *erp) / *cfm;
  *cfm = 1.0 / (h * k + c);
  *erp = h * k * *cfm;
}

}  // namespace

WorldSettings substepSettings(const WorldSettings& settings, int substeps) {
  WorldSettings out = settings;
  if (substeps <= 1) return out;
  const double h0 = settings.step;
  const double h = h0 / substeps;
  out.step = h;
  rescale(h0, h, &out.erp, &out.cfm);
  for (ContactMaterial* m : {&out.track_terrain, &out.wheel_track, &out.sprocket_link,
                             &out.chassis_terrain, &out.default_material}) {
    rescale(h0, h, &m->soft_erp, &m->soft_cfm);
  }
  return out;
}

}  // namespace tracked_planner::physics
