#include "tracked_planner/planning/physics_state_space.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>

namespace tracked_planner::planning {
namespace ob = ompl::base;

namespace {

// Samples chassis positions; the rest of the state is zero with an identity orientation,
// enough for the planners that only measure distances to sampled targets.
class ChassisPositionSampler : public ob::StateSampler {
 public:
  explicit ChassisPositionSampler(const PhysicsStateSpace* space)
      : ob::StateSampler(space), space_(space) {}

  void sampleUniform(ob::State* state) override {
    const Eigen::AlignedBox3d& b = space_->chassisBounds();
    fill(state, Eigen::Vector3d(rng_.uniformReal(b.min().x(), b.max().x()),
                                rng_.uniformReal(b.min().y(), b.max().y()),
                                rng_.uniformReal(b.min().z(), b.max().z())));
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const Eigen::Vector3d c = space_->chassisPosition(near);
    fill(state, c + Eigen::Vector3d(rng_.uniformReal(-distance, distance),
                                    rng_.uniformReal(-distance, distance),
                                    rng_.uniformReal(-distance, distance)));
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const Eigen::Vector3d c = space_->chassisPosition(mean);
    fill(state, c + Eigen::Vector3d(rng_.gaussian(0.0, stddev), rng_.gaussian(0.0, stddev),
                                    rng_.gaussian(0.0, stddev)));
  }

 private:
  void fill(ob::State* state, const Eigen::Vector3d& p) const {
    double* v = PhysicsStateSpace::snapshot(state);
    std::fill(v, v + space_->getDimension(), 0.0);
    for (int i = 0; i < 3; ++i)
      v[PhysicsStateSpace::kChassisPosition + i] = p[i];
    v[PhysicsStateSpace::kChassisQuaternion] = 1.0;
  }

  const PhysicsStateSpace* space_;
};

// The chassis position in 0.25 m cells and, with a goal test, whether the state is in the goal
// (a fourth coordinate, 0 or 1, in cells of 1).
class ChassisProjection : public ob::ProjectionEvaluator {
 public:
  ChassisProjection(const PhysicsStateSpace* space, PhysicsStateSpace::GoalTest in_goal)
      : ob::ProjectionEvaluator(space), space_(space), in_goal_(std::move(in_goal)) {
    std::vector<double> sizes(3, 0.25);
    if (in_goal_) sizes.push_back(1.0);
    setCellSizes(sizes);
  }
  unsigned int getDimension() const override { return in_goal_ ? 4 : 3; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    projection.head<3>() = space_->chassisPosition(state);
    if (in_goal_) projection[3] = in_goal_(state) ? 1.0 : 0.0;
  }

 private:
  const PhysicsStateSpace* space_;
  PhysicsStateSpace::GoalTest in_goal_;
};

}  // namespace

PhysicsStateSpace::PhysicsStateSpace(std::size_t snapshot_size, const Eigen::AlignedBox3d& bounds,
                                     double ground_offset)
    : ob::RealVectorStateSpace(static_cast<unsigned>(snapshot_size + 1)),
      snapshot_size_(snapshot_size),
      bounds_(bounds),
      ground_offset_(ground_offset) {
  setName("PhysicsState");
  // OMPL requires bounds on every dimension; only the chassis position's are meaningful.
  ob::RealVectorBounds b(getDimension());
  b.setLow(-1e3);
  b.setHigh(1e3);
  for (int i = 0; i < 3; ++i) {
    b.setLow(kChassisPosition + i, bounds.min()[i]);
    b.setHigh(kChassisPosition + i, bounds.max()[i]);
  }
  setBounds(b);
}

double* PhysicsStateSpace::snapshot(ob::State* state) {
  return state->as<StateType>()->values;
}

const double* PhysicsStateSpace::snapshot(const ob::State* state) {
  return state->as<StateType>()->values;
}

unsigned PhysicsStateSpace::flags(const ob::State* state) const {
  return static_cast<unsigned>(snapshot(state)[snapshot_size_]);
}

void PhysicsStateSpace::setFlags(ob::State* state, unsigned flags) const {
  snapshot(state)[snapshot_size_] = static_cast<double>(flags);
}

Eigen::Vector3d PhysicsStateSpace::chassisPosition(const ob::State* state) const {
  return Eigen::Map<const Eigen::Vector3d>(snapshot(state) + kChassisPosition);
}

Eigen::Isometry3d PhysicsStateSpace::chassisPose(const ob::State* state) const {
  const double* q = snapshot(state) + kChassisQuaternion;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  pose.translation() = chassisPosition(state);
  return pose;
}

Eigen::Vector3d PhysicsStateSpace::contactPoint(const ob::State* state) const {
  return chassisPose(state) * Eigen::Vector3d(0.0, 0.0, -ground_offset_);
}

double PhysicsStateSpace::distance(const ob::State* a, const ob::State* b) const {
  return (chassisPosition(a) - chassisPosition(b)).norm();
}

bool PhysicsStateSpace::satisfiesBounds(const ob::State* state) const {
  return bounds_.contains(chassisPosition(state));
}

ob::StateSamplerPtr PhysicsStateSpace::allocDefaultStateSampler() const {
  return std::make_shared<ChassisPositionSampler>(this);
}

void PhysicsStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<ChassisProjection>(this, nullptr));
}

void PhysicsStateSpace::separateGoalInProjection(GoalTest in_goal) {
  registerDefaultProjection(std::make_shared<ChassisProjection>(this, std::move(in_goal)));
}

ompl::base::State* PhysicsStateSpace::allocState() const {
  live_states_.fetch_add(1, std::memory_order_relaxed);
  return RealVectorStateSpace::allocState();
}

void PhysicsStateSpace::freeState(ompl::base::State* state) const {
  live_states_.fetch_sub(1, std::memory_order_relaxed);
  RealVectorStateSpace::freeState(state);
}

}  // namespace tracked_planner::planning
