#pragma once
// The Bullet world of a plate model (plate_world_model.h) behind a Bullet-free
// interface, the variants' counterpart of physics/physics_world.h. One step()
// is one fixed Bullet step; each plate follows its ArmSetpoint's quadratic
// (full mode: a force-limited velocity servo on a finite mass; ideal mode:
// exactly, as an infinite mass). Impacts are found by scanning Bullet's contact
// manifolds after each step (a rising edge per plate), their instant is the
// exact root of the gap between the object's parabola and the plate's motion
// inside the step, and in ImpactTiming::kCorrected the object is re-flown from
// that instant. Free flight keeps the object's Bullet velocity half a step
// behind, which makes symplectic Euler's positions exact.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "core/control_types.h"
#include "plant/plant.h"
#include "physics_variants/plate_world_model.h"

namespace wiper::physics_variants {

// Impacts are ImpactRecords in the world frame of the model (arm = plate
// index, contact_position = the contact's coordinate along the face,
// arm_position = the face's position); the object's state is an ObjectState
// in that frame.

class PlateWorld {
 public:
  // The model must be valid (the variants' configs validate it); the plates
  // start at `plates` (face position and rate).
  PlateWorld(const PlateWorldModel& model, double t0_s, const ObjectState& object,
             const std::array<ArmSample, 2>& plates);
  ~PlateWorld();
  PlateWorld(const PlateWorld&) = delete;
  PlateWorld& operator=(const PlateWorld&) = delete;

  // One step of model().step_s, plate i following command.arms[i]'s quadratic
  // from command_t0_s; appends the impacts of the step.
  void step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts);

  double time_s() const;
  ObjectState object() const;
  double object_yaw_rad() const;  // wrapped to (-pi, pi]
  ArmSample plate(int i) const;   // face position and rate
  const PlateWorldModel& model() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// The same bodies and solver settings stepped with nothing of ours (no servo,
// no contact scan, no refinement): the benchmark's reference.
class BarePlateWorld {
 public:
  BarePlateWorld(const PlateWorldModel& model, const ObjectState& object,
                 const std::array<double, 2>& plate_positions);
  ~BarePlateWorld();
  void step();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole number of steps of dt_s from t0_s to t_end_s; ParameterError if
// the span is negative or not a whole number of steps (to 1e-9 of a step).
long whole_steps(double t0_s, double t_end_s, double dt_s);

}  // namespace wiper::physics_variants
