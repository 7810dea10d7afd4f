#include "tracked_planner/physics/world_stepper.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include <Eigen/LU>

#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/ode_body.h"

namespace tracked_planner::physics {
namespace {

Eigen::Vector3d vec(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// A contact of this step continues one of the last when its point moved less than this (m)
// and its normal turned less than about 18 degrees.
constexpr double kWarmDistance = 0.01;
constexpr double kWarmNormalDot = 0.95;
// A joint's limit-or-motor rows come after its (at most six) constraint rows.
constexpr int kLimotSlot = 6;

// Two unit vectors completing n to an orthonormal basis, as ODE's contacts and hinges choose
// them.
void planeSpace(const Eigen::Vector3d& n, Eigen::Vector3d* p, Eigen::Vector3d* q) {
  dVector3 nn = {n.x(), n.y(), n.z(), 0.0}, pp, qq;
  dPlaneSpace(nn, pp, qq);
  *p = vec(pp);
  *q = vec(qq);
}

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

WorldStepper::WorldStepper(dWorldID world, const std::vector<dBodyID>& bodies,
                           std::vector<LoopSpec> loops, int sweeps)
    : world_(world), bodies_(bodies), loops_(std::move(loops)), sweeps_(sweeps) {
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (dBodyIsKinematic(bodies_[b]))
      throw Error(Status::kInvalidInput, "the loop-block solver steps dynamic bodies only");
    index_[bodies_[b]] = static_cast<int>(b);
  }
  std::vector<dJointID> loop_hinges;
  for (const LoopSpec& l : loops_)
    loop_hinges.insert(loop_hinges.end(), l.hinges.begin(), l.hinges.end());
  std::vector<dJointID> seen;
  for (dBodyID body : bodies_) {
    for (int k = 0; k < dBodyGetNumJoints(body); ++k) {
      dJointID id = dBodyGetJoint(body, k);
      const int type = dJointGetType(id);
      if (type == dJointTypeContact || std::find(seen.begin(), seen.end(), id) != seen.end())
        continue;
      seen.push_back(id);
      if (std::find(loop_hinges.begin(), loop_hinges.end(), id) != loop_hinges.end()) continue;
      if (type != dJointTypeFixed && type != dJointTypeHinge && type != dJointTypeHinge2 &&
          type != dJointTypePR && type != dJointTypeAMotor)
        throw Error(Status::kInvalidInput,
                    "the loop-block solver handles fixed, hinge, hinge2, prismatic-rotoide and "
                    "angular motor joints, not ODE joint type " +
                        std::to_string(type));
      Joint j;
      j.id = id;
      j.type = type;
      joints_.push_back(j);
    }
  }
  first_loop_joint_ = static_cast<int>(joints_.size());
  for (size_t l = 0; l < loops_.size(); ++l) {
    for (dJointID id : loops_[l].hinges) {
      Joint j;
      j.id = id;
      j.type = dJointTypeHinge;
      j.loop = static_cast<int>(l);
      joints_.push_back(j);
    }
  }
  for (Joint& j : joints_) {
    // ODE swaps the bodies of a joint attached to the world first: body 1 is never null.
    if (!dJointGetBody(j.id, 0))
      throw Error(Status::kInvalidInput, "the loop-block solver needs a joint's first body");
    j.b1 = indexOf(dJointGetBody(j.id, 0));
    j.b2 = indexOf(dJointGetBody(j.id, 1));
    const Eigen::Matrix3d r1 = bodyRotation(dJointGetBody(j.id, 0));
    const Eigen::Matrix3d r2 =
        j.b2 >= 0 ? bodyRotation(dJointGetBody(j.id, 1)) : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d p1 = bodyPosition(dJointGetBody(j.id, 0));
    const Eigen::Vector3d p2 =
        j.b2 >= 0 ? bodyPosition(dJointGetBody(j.id, 1)) : Eigen::Vector3d::Zero();
    if (j.type == dJointTypeFixed) {
      j.rel_pos = r1.transpose() * (p1 - p2);
      j.rel_rot = Eigen::Quaterniond(r2.transpose() * r1).normalized();
    } else if (j.type == dJointTypeHinge) {
      dVector3 a;
      dJointGetHingeAxis(j.id, a);
      j.axis2 = r2.transpose() * vec(a);
    } else if (j.type == dJointTypeAMotor && dJointGetAMotorMode(j.id) != dAMotorUser) {
      throw Error(Status::kInvalidInput, "the loop-block solver handles user-mode angular motors");
    } else if (j.type == dJointTypePR) {
      if (j.b2 < 0)
        throw Error(Status::kInvalidInput, "the loop-block solver's PR joints join two bodies");
      if (dJointGetPRParam(j.id, dParamFMax2) > 0.0 ||
          dJointGetPRParam(j.id, dParamLoStop2) > -M_PI ||
          dJointGetPRParam(j.id, dParamHiStop2) < M_PI)
        throw Error(Status::kInvalidInput,
                    "the loop-block solver's PR joints have a free rotoide (no motor, no stops)");
      // ODE keeps body 2's anchor and, in body 1's frame, the point that meets it at
      // position 0: recovered from the anchor and the current position.
      dVector3 a, p, r;
      dJointGetPRAnchor(j.id, a);
      dJointGetPRAxis1(j.id, p);
      dJointGetPRAxis2(j.id, r);
      j.anchor2 = r2.transpose() * (vec(a) - p2);
      j.rel_pos = r1.transpose() * (vec(a) + dJointGetPRPosition(j.id) * vec(p) - p1);
      j.axis2 = r2.transpose() * vec(r);
    } else if (j.type == dJointTypeHinge2) {
      dVector3 a1, a2;
      dJointGetHinge2Axis1(j.id, a1);
      dJointGetHinge2Axis2(j.id, a2);
      j.c0 = vec(a1).dot(vec(a2));
      j.s0 = vec(a1).cross(vec(a2)).norm();
    }
  }
  // RowSolver's loop blocks: hinge i's second body is hinge i + 1's first, cyclically.
  size_t first = static_cast<size_t>(first_loop_joint_);
  for (const LoopSpec& l : loops_) {
    const size_t n = l.hinges.size();
    bool ok = n >= 3;
    for (size_t i = 0; ok && i < n; ++i) {
      const Joint& a = joints_[first + i];
      ok = dJointGetType(a.id) == dJointTypeHinge && a.b2 >= 0 &&
           a.b2 == joints_[first + (i + 1) % n].b1;
    }
    if (!ok)
      throw Error(Status::kInvalidInput,
                  "a loop needs at least 3 hinges, each joining its link to the next");
    first += n;
  }
  // Row keys hold a body index in 20 bits and a joint index in 55.
  if (bodies_.size() >= (size_t{1} << 20) - 1)
    throw Error(Status::kInvalidInput, "the loop-block solver steps fewer than 2^20 bodies");
  warm_capacity_ = kWarmRowsPerJoint * joints_.size() + kWarmRowsPerBody * bodies_.size();
}

void WorldStepper::indexWarmStart() {
  warm_index_.clear();
  for (size_t i = 0; i < warm_.size(); ++i)
    warm_index_[warm_[i].key] = static_cast<int>(i);
}

void WorldStepper::clearWarmStart() {
  warm_.clear();
  warm_index_.clear();
}

void WorldStepper::saveWarmStart(double* out) const {
  std::fill(out, out + warmStartSize(), 0.0);
  *out++ = static_cast<double>(warm_.size());
  for (const Warm& w : warm_) {
    *out++ = static_cast<double>(w.key >> 32);
    *out++ = static_cast<double>(w.key & 0xffffffffu);
    *out++ = w.lambda;
    out = std::copy(w.where.pos.data(), w.where.pos.data() + 3, out);
    out = std::copy(w.where.normal.data(), w.where.normal.data() + 3, out);
  }
}

void WorldStepper::restoreWarmStart(const double* in) {
  const double count = *in++;
  if (!(count >= 0.0 && count <= static_cast<double>(warm_capacity_)))
    throw Error(Status::kInvalidInput, "snapshot: bad warm-start row count");
  warm_.resize(static_cast<size_t>(count));
  for (Warm& w : warm_) {
    w.key = (static_cast<uint64_t>(in[0]) << 32) | static_cast<uint64_t>(in[1]);
    w.lambda = in[2];
    w.where.pos = Eigen::Vector3d(in[3], in[4], in[5]);
    w.where.normal = Eigen::Vector3d(in[6], in[7], in[8]);
    in += kWarmRowDoubles;
  }
  indexWarmStart();
}

int WorldStepper::indexOf(dBodyID body) const {
  if (!body) return -1;
  const auto it = index_.find(body);
  if (it == index_.end())
    throw Error(Status::kInvalidInput, "a joint attaches a body the stepper does not step");
  return it->second;
}

Eigen::Vector3d WorldStepper::position(int b) const {
  return b >= 0 ? bodyPosition(bodies_[b]) : Eigen::Vector3d::Zero();
}

RowSolver::Row& WorldStepper::addRow(int owner, int b1, int b2) {
  solver_.rows.emplace_back();
  owner_.push_back(owner);
  // Joint rows are known by their joint and place in it; contact rows by their bodies, the
  // contact's place among that pair's contacts and the row's place in the contact.
  uint64_t key;
  if (owner >= 0) {
    key = (uint64_t{1} << 63) | (static_cast<uint64_t>(owner) << 8) |
          static_cast<uint64_t>(joint_rows_[owner]++);
  } else {
    key = contact_key_ | static_cast<uint64_t>(contact_row_++);
  }
  key_.push_back(key);
  where_.emplace_back();
  RowSolver::Row& r = solver_.rows.back();
  r.b1 = b1;
  r.b2 = b2;
  r.cfm = cfm_ * fps_;
  return r;
}

void WorldStepper::addPointRows(int owner, const Joint& j, const Eigen::Vector3d& p1,
                                const Eigen::Vector3d& p2, const Eigen::Vector3d axes[3],
                                const double k[3]) {
  const Eigen::Vector3d r1 = p1 - position(j.b1), r2 = p2 - position(j.b2);
  for (int i = 0; i < 3; ++i) {
    RowSolver::Row& r = addRow(owner, j.b1, j.b2);
    r.l1 = axes[i];
    r.a1 = r1.cross(axes[i]);
    if (j.b2 >= 0) {
      r.l2 = -axes[i];
      r.a2 = -r2.cross(axes[i]);
    }
    r.rhs = k[i] * axes[i].dot(p2 - p1);
  }
}

void WorldStepper::addLimitMotor(int owner, const Joint& j, const Eigen::Vector3d& axis,
                                 double angle, int param_base, int slot, bool can_limit,
                                 bool linear) {
  const auto param = [&](int p) {
    const int which = p + param_base;
    switch (j.type) {
      case dJointTypeHinge:
        return dJointGetHingeParam(j.id, which);
      case dJointTypeHinge2:
        return dJointGetHinge2Param(j.id, which);
      case dJointTypePR:
        return dJointGetPRParam(j.id, which);
      default:
        return dJointGetAMotorParam(j.id, which);
    }
  };
  const double lo = param(dParamLoStop), hi = param(dParamHiStop);
  const double fmax = param(dParamFMax), vel = param(dParamVel);
  int limit = 0;
  double err = 0.0;
  if (can_limit && lo <= hi) {
    if (angle <= lo) {
      limit = 1;
      err = angle - lo;
    } else if (angle >= hi) {
      limit = 2;
      err = angle - hi;
    }
  }
  bool powered = fmax > 0.0;
  if (!powered && !limit) return;
  if (limit && lo == hi) powered = false;
  joint_rows_[owner] = slot;  // the row keeps its key whether the joint's other rows are there
  RowSolver::Row& r = addRow(owner, j.b1, j.b2);
  if (linear) {
    // A linear row acts at the point halfway between the bodies, as ODE's: no torque couple.
    const Eigen::Vector3d ltd =
        j.b2 >= 0 ? (0.5 * (position(j.b2) - position(j.b1))).cross(axis) : Eigen::Vector3d::Zero();
    r.l1 = axis;
    r.a1 = ltd;
    if (j.b2 >= 0) {
      r.l2 = -axis;
      r.a2 = ltd;
    }
  } else {
    r.a1 = axis;
    if (j.b2 >= 0) r.a2 = -axis;
  }
  if (powered) {
    r.cfm = param(dParamCFM) * fps_;
    if (!limit) {
      r.rhs = vel;
      r.lo = -fmax * h_;
      r.hi = fmax * h_;
    } else {
      // Powered at a limit: ODE applies the motor's force against the stop as a torque (a
      // fraction of it when powering away from the stop).
      double fm = fmax;
      if (vel > 0.0 || (vel == 0.0 && limit == 2)) fm = -fm;
      if ((limit == 1 && vel > 0.0) || (limit == 2 && vel < 0.0)) fm *= param(dParamFudgeFactor);
      // That is -fm along the row's own Jacobian, on each body.
      const auto push = [&](int b, const Eigen::Vector3d& l, const Eigen::Vector3d& a) {
        if (linear) dBodyAddForce(bodies_[b], -fm * l.x(), -fm * l.y(), -fm * l.z());
        dBodyAddTorque(bodies_[b], -fm * a.x(), -fm * a.y(), -fm * a.z());
      };
      push(j.b1, r.l1, r.a1);
      if (j.b2 >= 0) push(j.b2, r.l2, r.a2);
    }
  }
  if (limit) {
    r.rhs = -fps_ * param(dParamStopERP) * err;
    r.cfm = param(dParamStopCFM) * fps_;
    r.lo = lo == hi || limit == 2 ? -std::numeric_limits<double>::infinity() : 0.0;
    r.hi = lo == hi || limit == 1 ? std::numeric_limits<double>::infinity() : 0.0;
  }
}

void WorldStepper::addJointRows(int owner) {
  const Joint& j = joints_[owner];
  const double k = fps_ * erp_;
  const Eigen::Matrix3d r1 = rotation_[j.b1];
  const Eigen::Matrix3d r2 = j.b2 >= 0 ? rotation_[j.b2] : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d world[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                    Eigen::Vector3d::UnitZ()};
  const double ks[3] = {k, k, k};
  const auto angular = [&](const Eigen::Vector3d& axis, double rhs) {
    RowSolver::Row& r = addRow(owner, j.b1, j.b2);
    r.a1 = axis;
    if (j.b2 >= 0) r.a2 = -axis;
    r.rhs = rhs;
  };
  switch (j.type) {
    case dJointTypeFixed: {
      // As ODE: body 1's point at body 2's origin, with the joint's own ERP and CFM.
      const double kf = fps_ * dJointGetFixedParam(j.id, dParamERP);
      const double kfs[3] = {kf, kf, kf};
      const size_t first = solver_.rows.size();
      addPointRows(owner, j, position(j.b1) - r1 * j.rel_pos, position(j.b2), world, kfs);
      for (size_t i = first; i < solver_.rows.size(); ++i)
        solver_.rows[i].cfm = dJointGetFixedParam(j.id, dParamCFM) * fps_;
      // Body 1 turns towards R2 rel: the rotation vector from R1 to its target.
      const Eigen::AngleAxisd e(
          Eigen::Quaterniond(r2 * j.rel_rot.toRotationMatrix() * r1.transpose()));
      const Eigen::Vector3d err = e.angle() * e.axis();
      for (int i = 0; i < 3; ++i)
        angular(world[i], k * err[i]);
      break;
    }
    case dJointTypeHinge: {
      dVector3 a1, a2, ax;
      dJointGetHingeAnchor(j.id, a1);
      dJointGetHingeAnchor2(j.id, a2);
      dJointGetHingeAxis(j.id, ax);
      addPointRows(owner, j, vec(a1), vec(a2), world, ks);
      const Eigen::Vector3d axis1 = vec(ax), axis2 = r2 * j.axis2;
      Eigen::Vector3d p, q;
      planeSpace(axis1, &p, &q);
      const Eigen::Vector3d b = axis1.cross(axis2);
      angular(p, k * b.dot(p));
      angular(q, k * b.dot(q));
      addLimitMotor(owner, j, axis1, dJointGetHingeAngle(j.id), 0, kLimotSlot, true);
      break;
    }
    case dJointTypeHinge2: {
      dVector3 a1, a2, x1, x2;
      dJointGetHinge2Anchor(j.id, a1);
      dJointGetHinge2Anchor2(j.id, a2);
      dJointGetHinge2Axis1(j.id, x1);
      dJointGetHinge2Axis2(j.id, x2);
      const Eigen::Vector3d ax1 = vec(x1), ax2 = vec(x2);
      // The point rows along the suspension axis (the soft row) and across it.
      Eigen::Vector3d axes[3] = {ax1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      planeSpace(ax1, &axes[1], &axes[2]);
      const double kk[3] = {fps_ * dJointGetHinge2Param(j.id, dParamSuspensionERP), k, k};
      const size_t first = solver_.rows.size();
      addPointRows(owner, j, vec(a1), vec(a2), axes, kk);
      solver_.rows[first].cfm = dJointGetHinge2Param(j.id, dParamSuspensionCFM) * fps_;
      const Eigen::Vector3d n = ax1.cross(ax2);
      const double s = n.norm(), c = ax1.dot(ax2);
      angular(n / s, k * (j.c0 * s - j.s0 * c));
      addLimitMotor(owner, j, ax1, dJointGetHinge2Angle1(j.id), 0, kLimotSlot, true);
      addLimitMotor(owner, j, ax2, 0.0, dParamGroup, kLimotSlot + 1, false);  // ODE never stops it
      break;
    }
    case dJointTypePR: {
      // As ODE: the rotoide axes kept parallel (two angular rows), body 1's point kept on the
      // prismatic axis through body 2's anchor (two rows across it), the prismatic stops.
      dVector3 xp, xr;
      dJointGetPRAxis1(j.id, xp);
      dJointGetPRAxis2(j.id, xr);
      const Eigen::Vector3d axp = vec(xp), ax1 = vec(xr), ax2 = r2 * j.axis2;
      const Eigen::Vector3d q = ax1.cross(axp), b = ax1.cross(ax2);
      angular(axp, k * b.dot(axp));
      angular(q, k * b.dot(q));
      const Eigen::Vector3d wanchor2 = r2 * j.anchor2;
      const Eigen::Vector3d dist = position(j.b2) + wanchor2 - position(j.b1);
      const Eigen::Vector3d err = dist - r1 * j.rel_pos;
      // ODE's body-2 lever of the first row takes body 2's rotoide axis (parallel to body 1's).
      const Eigen::Vector3d dirs[2] = {ax1, q}, arms2[2] = {ax2, q};
      for (int i = 0; i < 2; ++i) {
        RowSolver::Row& r = addRow(owner, j.b1, j.b2);
        r.l1 = dirs[i];
        r.a1 = dist.cross(dirs[i]);
        r.l2 = -dirs[i];
        r.a2 = arms2[i].cross(wanchor2);
        r.rhs = k * dirs[i].dot(err);
      }
      addLimitMotor(owner, j, axp, dJointGetPRPosition(j.id), 0, kLimotSlot, true, true);
      break;
    }
    default: {
      for (int i = 0; i < dJointGetAMotorNumAxes(j.id); ++i) {
        dVector3 a;
        dJointGetAMotorAxis(j.id, i, a);
        addLimitMotor(owner, j, vec(a), 0.0, i * dParamGroup, i, false);
      }
      break;
    }
  }
}

void WorldStepper::addLoopRows(int l, int* owner) {
  const LoopSpec& loop = loops_[l];
  const Eigen::Matrix3d rc = bodyRotation(loop.carrier);
  const Eigen::Vector3d axes[2] = {rc.col(0), rc.col(2)};
  const double k = fps_ * erp_;
  for (dJointID id : loop.hinges) {
    const int b1 = joints_[*owner].b1, b2 = joints_[*owner].b2;
    dVector3 a1, a2;
    dJointGetHingeAnchor(id, a1);
    dJointGetHingeAnchor2(id, a2);
    const Eigen::Vector3d p1 = vec(a1), p2 = vec(a2);
    const Eigen::Vector3d r1 = p1 - position(b1), r2 = p2 - position(b2);
    for (const Eigen::Vector3d& u : axes) {
      RowSolver::Row& r = addRow(*owner, b1, b2);
      r.l1 = u;
      r.a1 = r1.cross(u);
      r.l2 = -u;
      r.a2 = -r2.cross(u);
      r.rhs = k * u.dot(p2 - p1);
    }
    ++*owner;
  }
}

bool WorldStepper::mirrors(const StepContact& a, const StepContact& b) {
  const dContact& x = a.contact;
  const dContact& y = b.contact;
  const auto frictionless = [](const dContact& c) {
    return c.surface.mode == dContactMotionN && c.surface.mu <= 0.0 && c.geom.depth == 0.0;
  };
  return a.b1 == b.b1 && a.b2 == b.b2 && frictionless(x) && frictionless(y) &&
         x.surface.motionN == -y.surface.motionN &&
         std::equal(x.geom.pos, x.geom.pos + 3, y.geom.pos) &&
         x.geom.normal[0] == -y.geom.normal[0] && x.geom.normal[1] == -y.geom.normal[1] &&
         x.geom.normal[2] == -y.geom.normal[2];
}

void WorldStepper::addContactRows(const StepContact& sc, int index) {
  const dContact& c = sc.contact;
  const int mode = c.surface.mode;
  if (mode & (dContactBounce | dContactRolling))
    throw Error(Status::kInvalidInput, "the loop-block solver has no bouncing or rolling contacts");
  const int b1 = indexOf(sc.b1), b2 = indexOf(sc.b2);
  const int owner = -(index + 1);
  const uint64_t pair =
      (static_cast<uint64_t>(b1 + 1) << 40) | (static_cast<uint64_t>(b2 + 1) << 20);
  contact_key_ = pair | (static_cast<uint64_t>(pair_count_[pair]++) << 2);
  contact_row_ = 0;
  const Eigen::Vector3d n = vec(c.geom.normal), p = vec(c.geom.pos);
  const Eigen::Vector3d r1 = p - position(b1), r2 = p - position(b2);
  const double erp = (mode & dContactSoftERP) ? c.surface.soft_erp : erp_;
  const double depth = std::max(0.0, c.geom.depth - surface_layer_);
  const double motion_n = (mode & dContactMotionN) ? c.surface.motionN : 0.0;
  // A row along d at the contact point, remembered there for the warm start.
  const auto along = [&](const Eigen::Vector3d& d) -> RowSolver::Row& {
    RowSolver::Row& r = addRow(owner, b1, b2);
    r.l1 = d;
    r.a1 = r1.cross(d);
    if (b2 >= 0) {
      r.l2 = -d;
      r.a2 = -r2.cross(d);
    }
    where_.back() = {p, n};
    return r;
  };
  const int normal = static_cast<int>(solver_.rows.size());
  RowSolver::Row& r = along(n);
  r.rhs = std::min(fps_ * erp * depth + motion_n, max_correcting_vel_);
  if (mode & dContactSoftCFM) r.cfm = c.surface.soft_cfm * fps_;
  r.lo = 0.0;
  if (c.surface.mu <= 0.0 && !((mode & dContactMu2) && c.surface.mu2 > 0.0)) return;
  Eigen::Vector3d t1, t2;
  if (mode & dContactFDir1) {
    t1 = vec(c.fdir1);
    t2 = n.cross(t1);
  } else {
    planeSpace(n, &t1, &t2);
  }
  const double mu2 = (mode & dContactMu2) ? c.surface.mu2 : c.surface.mu;
  const auto friction = [&](const Eigen::Vector3d& t, double mu, bool approx, int motion_flag,
                            double motion, int slip_flag, double slip) {
    if (mu <= 0.0) return;
    RowSolver::Row& f = along(t);
    if (mode & motion_flag) f.rhs = motion;
    if (mode & slip_flag) f.cfm = slip * fps_;
    if (approx) {
      f.normal = normal;
      f.mu = mu;
    } else {
      f.lo = -mu * h_;
      f.hi = mu * h_;
    }
  };
  friction(t1, c.surface.mu, mode & dContactApprox1_1, dContactMotion1, c.surface.motion1,
           dContactSlip1, c.surface.slip1);
  friction(t2, mu2, mode & dContactApprox1_2, dContactMotion2, c.surface.motion2, dContactSlip2,
           c.surface.slip2);
}

void WorldStepper::step(double h, const std::vector<StepContact>& contacts,
                        std::vector<Eigen::Vector3d>* contact_forces) {
  h_ = h;
  fps_ = 1.0 / h;
  erp_ = dWorldGetERP(world_);
  cfm_ = dWorldGetCFM(world_);
  surface_layer_ = dWorldGetContactSurfaceLayer(world_);
  max_correcting_vel_ = dWorldGetContactMaxCorrectingVel(world_);
  const size_t nb = bodies_.size();
  rotation_.resize(nb);
  for (size_t b = 0; b < nb; ++b)
    rotation_[b] = bodyRotation(bodies_[b]);
  solver_.rows.clear();
  solver_.loops.clear();
  owner_.clear();
  key_.clear();
  where_.clear();
  joint_rows_.assign(joints_.size(), 0);
  pair_count_.clear();
  int owner = first_loop_joint_;
  for (size_t l = 0; l < loops_.size(); ++l) {
    RowSolver::Loop block;
    block.first_row = static_cast<int>(solver_.rows.size());
    block.hinges = static_cast<int>(loops_[l].hinges.size());
    addLoopRows(static_cast<int>(l), &owner);
    solver_.loops.push_back(block);
  }
  for (size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].loop < 0) {
      addJointRows(static_cast<int>(j));
    } else {
      // A loop hinge's stops (its backbend limit) are ordinary rows.
      dVector3 ax;
      dJointGetHingeAxis(joints_[j].id, ax);
      addLimitMotor(static_cast<int>(j), joints_[j], vec(ax), dJointGetHingeAngle(joints_[j].id), 0,
                    kLimotSlot, true);
    }
  }
  for (size_t c = 0; c < contacts.size(); ++c) {
    // A frictionless contact and its mirror at the same point (the planar joint's
    // translational row) are one bilateral row.
    if (c > 0 && mirrors(contacts[c - 1], contacts[c])) {
      solver_.rows[last_contact_row_].lo = -std::numeric_limits<double>::infinity();
    } else {
      last_contact_row_ = static_cast<int>(solver_.rows.size());
      addContactRows(contacts[c], static_cast<int>(c));
    }
  }

  // Unconstrained velocities, with ODE's implicit gyroscopic torque.
  dVector3 g;
  dWorldGetGravity(world_, g);
  solver_.bodies.resize(nb);
  for (size_t b = 0; b < nb; ++b) {
    dBodyID body = bodies_[b];
    dMass m;
    dBodyGetMass(body, &m);
    const Eigen::Matrix3d& r = rotation_[b];
    const Eigen::Matrix3d local =
        Eigen::Map<const Eigen::Matrix<dReal, 3, 4, Eigen::RowMajor>>(m.I).leftCols<3>();
    const Eigen::Matrix3d inertia = r * local * r.transpose();
    RowSolver::Body& s = solver_.bodies[b];
    s.inv_mass = 1.0 / m.mass;
    s.inv_inertia = r * local.inverse() * r.transpose();
    const Eigen::Vector3d w = vec(dBodyGetAngularVel(body));
    Eigen::Vector3d torque = vec(dBodyGetTorque(body));
    if (dBodyGetGyroscopicMode(body)) {
      const Eigen::Vector3d l = inertia * w;
      const Eigen::Matrix3d tilde = inertia - h * cross(l);
      Eigen::Matrix3d inv;
      bool ok = false;
      tilde.computeInverseWithCheck(inv, ok, 0.0);  // as ODE: only a zero determinant fails
      if (ok) torque += (inertia * inv - Eigen::Matrix3d::Identity()) * (l / h);
    }
    Eigen::Vector3d force = vec(dBodyGetForce(body));
    if (dBodyGetGravityMode(body)) force += m.mass * vec(g);
    s.v = vec(dBodyGetLinearVel(body)) + h * s.inv_mass * force;
    s.w = w + h * (s.inv_inertia * torque);
  }
  // Warm start: each row begins at its impulse of the last step.
  // A contact row only from the same contact: near where it was, facing the same way.
  for (size_t i = 0; i < solver_.rows.size(); ++i) {
    const auto it = warm_index_.find(key_[i]);
    const Warm* w = it != warm_index_.end() ? &warm_[it->second] : nullptr;
    const bool same =
        w && (owner_[i] >= 0 ||
              ((w->where.pos - where_[i].pos).squaredNorm() < kWarmDistance * kWarmDistance &&
               w->where.normal.dot(where_[i].normal) > kWarmNormalDot));
    solver_.rows[i].lambda = same ? w->lambda : 0.0;
  }
  solver_.solve(sweeps_);
  warm_.resize(std::min(solver_.rows.size(), warm_capacity_));
  for (size_t i = 0; i < warm_.size(); ++i)
    warm_[i] = {key_[i], solver_.rows[i].lambda, where_[i]};
  indexWarmStart();

  for (size_t b = 0; b < nb; ++b) {
    dBodyID body = bodies_[b];
    const RowSolver::Body& s = solver_.bodies[b];
    dBodySetLinearVel(body, s.v.x(), s.v.y(), s.v.z());
    dBodySetAngularVel(body, s.w.x(), s.w.y(), s.w.z());
    const Eigen::Vector3d p = bodyPosition(body) + h * s.v;
    dBodySetPosition(body, p.x(), p.y(), p.z());
    const dReal* q = dBodyGetQuaternion(body);
    Eigen::Quaterniond qq(q[0], q[1], q[2], q[3]);
    const Eigen::Quaterniond wq(0.0, s.w.x(), s.w.y(), s.w.z());
    Eigen::Quaterniond dq = wq * qq;
    qq.coeffs() += 0.5 * h * dq.coeffs();
    qq.normalize();
    const dQuaternion out = {qq.w(), qq.x(), qq.y(), qq.z()};
    dBodySetQuaternion(body, out);
    dBodySetForce(body, 0.0, 0.0, 0.0);
    dBodySetTorque(body, 0.0, 0.0, 0.0);
  }

  // Joint feedback and contact forces: each row's force (impulse / h) through its Jacobian.
  for (const Joint& j : joints_) {
    if (dJointFeedback* f = dJointGetFeedback(j.id)) *f = dJointFeedback{};
  }
  if (contact_forces) contact_forces->assign(contacts.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < solver_.rows.size(); ++i) {
    const RowSolver::Row& r = solver_.rows[i];
    const double f = r.lambda * fps_;
    if (owner_[i] < 0) {
      if (contact_forces) (*contact_forces)[-owner_[i] - 1] += f * r.l1;
      continue;
    }
    dJointFeedback* fb = dJointGetFeedback(joints_[owner_[i]].id);
    if (!fb) continue;
    for (int k = 0; k < 3; ++k) {
      fb->f1[k] += f * r.l1[k];
      fb->t1[k] += f * r.a1[k];
      fb->f2[k] += f * r.l2[k];
      fb->t2[k] += f * r.a2[k];
    }
  }
}

}  // namespace tracked_planner::physics
