#pragma once

#include <ode/ode.h>
#include <Eigen/Core>
#include <deque>
#include <memory>
#include <vector>

#include "tracked_planner/physics/contact_force.h"
#include "tracked_planner/physics/world_settings.h"
#include "tracked_planner/physics/world_stepper.h"

namespace tracked_planner::physics {

/// @brief One ODE world with its collision space and per-step contact joint group.
///
/// Owns every ODE object created in it: bodies, joints and geoms are released with the world.
/// Collision pairs are chosen by the vehicle model in a fixed order (no space-wide collide), so
/// the contact rows, and therefore the results, never depend on ODE's internal geom lists.
class OdeWorld {
 public:
  /// @brief Creates the world from validated settings.
  explicit OdeWorld(const WorldSettings& settings);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  /// @brief The ODE world.
  dWorldID world() const { return world_; }
  /// @brief The space holding every geom (ownership only).
  dSpaceID space() const { return space_; }
  /// @brief Joint group emptied after every step (contacts and per-step constraint rows).
  dJointGroupID stepGroup() const { return step_group_; }
  /// @brief The settings the world was created with.
  const WorldSettings& settings() const { return settings_; }

  /// @brief Adds a friction contact between b1 (a robot body) and b2 (0 for the terrain).
  ///
  /// `fdir1` (optional, unit, in the contact plane) selects the first friction direction, which
  /// gets `material.mu`; the second gets `mu2`. `motion1` is the surface velocity along fdir1.
  void addContact(const dContactGeom& geom, dBodyID b1, dBodyID b2, const ContactMaterial& material,
                  const Eigen::Vector3d* fdir1 = nullptr, double motion1 = 0.0);

  /// @brief Adds a contact row as given (a constraint expressed as a contact: no material).
  void addContactJoint(const dContact& contact, dBodyID b1, dBodyID b2);
  /// @brief Steps with `stepper` instead of QuickStep from now on (contacts are then kept
  /// for it instead of becoming ODE joints).
  void setStepper(std::unique_ptr<WorldStepper> stepper) { stepper_ = std::move(stepper); }
  /// @brief The stepper set by setStepper(), or null (QuickStep).
  WorldStepper* stepper() const { return stepper_.get(); }
  /// @brief Advances one fixed step (QuickStep or the stepper) and empties the step group.
  ///
  /// `seed` seeds QuickStep's row shuffling for this step when settings().deterministic (on the
  /// calling thread's generator, see ode_random.h; under a process-wide lock if that generator
  /// is not in effect): a function of the simulated time makes
  /// the step reproducible, and varying it between steps keeps one fixed row order from
  /// biasing every step the same way.
  void step(unsigned long seed);

  /// @brief Contacts created since the last step.
  int pendingContacts() const { return pending_contacts_; }
  /// @brief Contacts used by the last step.
  int lastStepContacts() const { return last_contacts_; }

  /// @brief Records the solved force of every contact from now on (off by default). Joint
  /// feedback only reads the solve: the motion stays bitwise the same.
  void setRecordContactForces(bool on) { record_ = on; }
  /// @brief The contacts of every step since the last clearContactForces(), in creation order.
  const std::vector<ContactForce>& contactForces() const { return recorded_; }
  /// @brief Forgets the recorded contacts.
  void clearContactForces() { recorded_.clear(); }

 private:
  void addJoint(const dContact& contact, dBodyID b1, dBodyID b2, dJointFeedback* feedback);

  WorldSettings settings_;
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;  ///< this world's own (see the constructor)
  dSpaceID space_ = nullptr;
  dJointGroupID step_group_ = nullptr;
  int pending_contacts_ = 0;
  int last_contacts_ = 0;
  bool record_ = false;
  std::deque<dJointFeedback> feedback_;  // ODE points into it until the step: never reallocates
  std::vector<ContactForce> pending_record_;
  std::vector<size_t> pending_index_;  ///< per pending record: its index in step_contacts_
  std::vector<ContactForce> recorded_;
  std::unique_ptr<WorldStepper> stepper_;
  std::vector<StepContact> step_contacts_;  ///< the stepper's contacts of this step
  std::vector<Eigen::Vector3d> step_forces_;
};

}  // namespace tracked_planner::physics
