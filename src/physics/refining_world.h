#pragma once
// RefiningWorld: every Bullet world of the project, behind a Bullet-free
// interface: one object (a puck or a ball) between two driven edges, whose
// kinematics are either hinged arms that turn about their pivots (the Wiper
// machine, physics_model.h) or plates that slide along their normals (the
// square wedge and the ball's paddle, plate_world_model.h).
//
// One step() is one fixed Bullet step; each edge follows its ArmSetpoint's
// quadratic (full mode: a servo with its limits on a finite mass; ideal mode:
// exactly, as an infinite mass). Impacts are found by scanning Bullet's contact
// manifolds after each step (one event per physical impact: a rising edge per
// edge), their instant refined inside the step on the object's exact flight,
// and, in ImpactTiming::kCorrected, the object re-flown from that instant.
// Free flight keeps the object's Bullet velocity half a step behind, which
// makes symplectic Euler's positions exact.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/control_types.h"
#include "plant/plant.h"
#include "physics/physics_model.h"
#include "physics/plate_world_model.h"

namespace wiper::physics {

class RefiningWorld {
 public:
  // The Wiper machine: validates the model (ParameterError); the arms start at
  // `arms` (position and rate: start them at the command's rate, or the servo
  // saturates). Its lost checks (the puck out of the wedge) are installed.
  RefiningWorld(const PhysicsModel& model, double t0_s, const ObjectState& puck,
                const std::array<ArmSample, 2>& arms);
  // A plate world, in its own frame (plate_world_model.h): impacts have arm =
  // the plate's index, contact_position = the contact's coordinate along the
  // face and arm_position = the face's position. The model must be valid (the
  // variants' configs validate it); no lost check until set_lost_check.
  RefiningWorld(const PlateWorldModel& model, double t0_s, const ObjectState& object,
                const std::array<ArmSample, 2>& plates);
  ~RefiningWorld();
  RefiningWorld(RefiningWorld&&) noexcept;
  RefiningWorld(const RefiningWorld&) = delete;
  RefiningWorld& operator=(const RefiningWorld&) = delete;

  // One step of step_s(), each edge following command's quadratic from
  // command_t0_s; appends the impacts of the step. Does nothing once lost.
  void step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts);

  double time_s() const;
  double step_s() const;
  int edge_count() const;
  ObjectState object() const;
  // The object's rotation about z, 2 atan2(q_z, q_w): in (-2 pi, 2 pi].
  double object_yaw_rad() const;
  ArmSample edge(int i) const;  // intrinsic position and rate
  // The intrinsic acceleration that edge i's motor and weight alone gave it
  // over the last step (the hinged arms' ServoKind::kTorque; NaN for the
  // velocity motor, which acts inside the contact solve, in ideal mode and for
  // plates). The measured acceleration minus this is what its contacts did.
  double edge_drive_acceleration(int i) const;
  // The torque [N m] (an arm, counter-clockwise about the table's normal) or
  // force [N] (a plate, along its axis) that edge i's servo applied over the
  // last step; NaN for the hinge's velocity motor and in ideal mode.
  double edge_effort(int i) const;

  // Run after every step: an empty string while the object is in play,
  // otherwise how it was lost (which stops the world).
  using LostCheck = std::function<std::string(const RefiningWorld&)>;
  void set_lost_check(LostCheck check);
  const std::string& lost_reason() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// The same bodies, made by the same code, stepped with nothing of ours: no
// servo (each edge takes a given effort: replay a RefiningWorld's
// edge_effort() to meet the same throws), no contact scan, no impact
// refinement, no half-step flight, no lost checks. Full mode only: the
// benchmark's reference for the cost of our step.
class BareWorld {
 public:
  BareWorld(const PhysicsModel& model, const ObjectState& puck, const std::array<ArmSample, 2>& arms);
  BareWorld(const PlateWorldModel& model, const ObjectState& object, const std::array<ArmSample, 2>& plates);
  ~BareWorld();
  BareWorld(BareWorld&&) noexcept;
  BareWorld& operator=(BareWorld&&) noexcept;
  // One step with edge i driven by efforts[i] (RefiningWorld::edge_effort).
  void step(const std::array<double, 2>& efforts);
  // Whether any contact point penetrates after the last step (to count the
  // contacts a bare run meets; not for timed loops).
  bool touching() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// The whole number of steps of dt_s from t0_s to t_end_s; ParameterError if
// the span is negative or not a whole number of steps (to 1e-9 of a step).
long whole_steps(double t0_s, double t_end_s, double dt_s);

}  // namespace wiper::physics
