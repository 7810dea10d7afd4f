#include "tracked_planner/physics/ode_world.h"

#include <mutex>

#include <ode/threading_impl.h>

#include "tracked_planner/physics/ode_random.h"
#include "tracked_planner/physics/ode_runtime.h"

namespace tracked_planner::physics {

OdeWorld::OdeWorld(const WorldSettings& settings) : settings_(settings) {
  validate(settings_);
  ensureOdeThread();
  world_ = dWorldCreate();
  // ODE steps a world without its own threading implementation on one process-wide default
  // instance, which is not re-entrant: worlds stepping on two threads at once corrupt its job
  // lists (SIGSEGV, "assertion failed in WaitWakeup()"). Each world gets its own.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, 0.0, 0.0, settings_.gravity);
  dWorldSetERP(world_, settings_.erp);
  dWorldSetCFM(world_, settings_.cfm);
  dWorldSetQuickStepNumIterations(world_, settings_.iterations);
  dWorldSetContactSurfaceLayer(world_, settings_.surface_layer);
  dWorldSetContactMaxCorrectingVel(world_, settings_.max_correcting_vel);
  dWorldSetAutoDisableFlag(world_, 0);
  space_ = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(space_, 1);
  step_group_ = dJointGroupCreate(0);
}

OdeWorld::~OdeWorld() {
  dJointGroupDestroy(step_group_);
  dSpaceDestroy(space_);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

void OdeWorld::addContact(const dContactGeom& geom, dBodyID b1, dBodyID b2,
                          const ContactMaterial& material, const Eigen::Vector3d* fdir1,
                          double motion1) {
  dContact contact{};
  contact.geom = geom;
  // Approx1: mu and mu2 are Coulomb coefficients (limits proportional to the normal force).
  contact.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
  contact.surface.mu = material.mu;
  contact.surface.soft_erp = material.soft_erp;
  contact.surface.soft_cfm = material.soft_cfm;
  if (fdir1) {
    contact.surface.mode |= dContactFDir1 | dContactMu2;
    contact.surface.mu2 = material.mu2;
    contact.fdir1[0] = fdir1->x();
    contact.fdir1[1] = fdir1->y();
    contact.fdir1[2] = fdir1->z();
    if (material.slip1 > 0.0) {
      contact.surface.mode |= dContactSlip1;
      contact.surface.slip1 = material.slip1;
    }
    if (motion1 != 0.0) {
      contact.surface.mode |= dContactMotion1;
      contact.surface.motion1 = motion1;
    }
  }
  ++pending_contacts_;
  dJointFeedback* feedback = nullptr;
  if (record_) {
    feedback_.emplace_back();
    feedback = &feedback_.back();
    ContactForce c;
    c.position = Eigen::Vector3d(geom.pos[0], geom.pos[1], geom.pos[2]);
    c.normal = Eigen::Vector3d(geom.normal[0], geom.normal[1], geom.normal[2]);
    c.body = b1;
    c.other = b2;
    c.geom = geom.g1 && dGeomGetBody(geom.g1) == b1 ? geom.g1 : geom.g2;
    pending_record_.push_back(c);
    pending_index_.push_back(step_contacts_.size());
  }
  addJoint(contact, b1, b2, feedback);
}

void OdeWorld::addContactJoint(const dContact& contact, dBodyID b1, dBodyID b2) {
  addJoint(contact, b1, b2, nullptr);
}

void OdeWorld::addJoint(const dContact& contact, dBodyID b1, dBodyID b2, dJointFeedback* feedback) {
  if (stepper_) {
    step_contacts_.push_back({contact, b1, b2});
    return;
  }
  dJointID joint = dJointCreateContact(world_, step_group_, &contact);
  dJointAttach(joint, b1, b2);
  if (feedback) dJointSetFeedback(joint, feedback);
}

void OdeWorld::step(unsigned long seed) {
  std::unique_lock<std::mutex> lock;  // held through the step when ODE's seed is global
  if (settings_.deterministic) {
    if (!odeRandomIsThreadLocal()) lock = std::unique_lock<std::mutex>(odeStepMutex());
    dRandSetSeed(seed);
  }
  if (stepper_) {
    stepper_->step(settings_.step, step_contacts_, record_ ? &step_forces_ : nullptr);
  } else {
    dWorldQuickStep(world_, settings_.step);
  }
  for (size_t i = 0; i < pending_record_.size(); ++i) {
    const dJointFeedback& f = feedback_[i];
    pending_record_[i].force =
        stepper_ ? step_forces_[pending_index_[i]] : Eigen::Vector3d(f.f1[0], f.f1[1], f.f1[2]);
    recorded_.push_back(pending_record_[i]);
  }
  pending_record_.clear();
  pending_index_.clear();
  feedback_.clear();
  step_contacts_.clear();
  dJointGroupEmpty(step_group_);
  last_contacts_ = pending_contacts_;
  pending_contacts_ = 0;
}

}  // namespace tracked_planner::physics
