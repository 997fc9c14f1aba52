#pragma once
// The Bullet world of the Wiper machine (physics_model.h), behind a Bullet-free
// interface. One step() is one fixed Bullet step; the arms follow an
// ArmCommand's quadratic (full mode: through a velocity servo with torque and
// speed limits; ideal mode: exactly, as infinite masses). Impacts are found by
// scanning Bullet's contact manifolds after each step (one event per physical
// impact: a rising edge per arm), their instant refined inside the step by the
// exact flight of the puck, and, in ImpactTiming::kCorrected, the trajectory
// re-flown from that instant. Free flight uses Bullet's symplectic Euler with
// the puck's velocity kept half a step ahead, which makes positions exact.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/control_types.h"
#include "plant/plant.h"
#include "physics/physics_model.h"

namespace wiper::physics {

class PhysicsWorld {
 public:
  // Validates the model (ParameterError); the arms start at `arms` (position
  // and rate: start them at the command's rate, or the servo saturates).
  PhysicsWorld(const PhysicsModel& model, double t0_s, const ObjectState& puck,
               const std::array<ArmSample, 2>& arms);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // One step of model().step_s, each arm following command's quadratic from
  // command_t0_s; appends the impacts of the step. Does nothing once lost.
  void step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts);

  double time_s() const;
  ObjectState puck() const;
  // The puck's rotation about the table normal, wrapped to (-pi, pi].
  double puck_yaw_rad() const;
  ArmSample arm(int i) const;
  // The intrinsic angular acceleration that arm i's motor and weight alone gave
  // it over the last step (ServoKind::kTorque; NaN for the velocity motor,
  // which acts inside the contact solve, and in ideal mode). The arm's
  // measured acceleration minus this is what its contacts did.
  double arm_drive_acceleration(int i) const;
  const PhysicsModel& model() const;
  // Empty while the puck is in the wedge; otherwise how it was lost.
  const std::string& lost_reason() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// A world of the same bodies with Bullet's defaults and nothing of ours (no
// servo logic, no contact scan, no correction): the benchmark's reference.
class BareBulletWorld {
 public:
  explicit BareBulletWorld(const PhysicsModel& model);
  ~BareBulletWorld();
  void step();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wiper::physics
