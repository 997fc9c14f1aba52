#pragma once
// INTERNAL to src/physics: the edges' kinematics, what differs between the
// worlds that RefiningWorld::Impl (world_impl.h) steps: how the two edges'
// bodies are made, placed, read and servoed, and the geometry of an impact
// (approach speed, instant inside the step, Newton's law, the true impact's
// record). HingedArms turn about pivots (the Wiper machine); SlidingPlates
// translate along their normals (the square wedge, the ball's paddle).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "core/control_types.h"
#include "physics/internal/bullet_world.h"
#include "physics/internal/contact_scan.h"
#include "physics/refining_world.h"

namespace wiper::physics {

// Which law set the object's velocity after an impact (the edge's rate after
// it follows from the same law).
enum class ImpactLaw {
  kBullet,  // Bullet's own impulse at the step's start (ImpactTiming::kBullet)
  kNewton,  // ideal mode: Newton's law (5.2) against an infinite mass
  kScaled,  // full mode: Bullet's impulse scaled to the true approach speed
};

// The approach speeds that scale Bullet's impulse in full mode (world_impl.h).
struct Approaches {
  double internal = 0;  // with the velocities Bullet held before the step's external forces
  double seen = 0;      // with the velocities after them (what the solver's velocity error sees)
  double actual = 0;    // the true one, at the refined instant
};

class Edges {
 public:
  virtual ~Edges() = default;
  virtual int count() const = 0;
  // The world axis along edge i's normal, or -1 if it has none (a turning
  // arm): where the object rests on the edge, the solver, not the free
  // flight, set the velocity along that axis.
  virtual int resting_axis(int i) const = 0;
  // Makes the edges' bodies at `positions` (at rest) in `bullet`.
  virtual void build(BulletWorld& bullet, const std::array<double, 2>& positions) = 0;
  // Puts edge i at `position` moving at `rate` (intrinsic).
  virtual void place(BulletWorld& bullet, int i, double position, double rate) const = 0;
  // Edge i's intrinsic position and rate read from its body.
  virtual ArmSample read(const BulletWorld& bullet, int i) const = 0;
  // Full mode: the servo's drive for the step about to be taken, from the
  // command in force (world.current_); fills world.drive_[i].
  virtual void drive(RefiningWorld::Impl& world, int i) = 0;
  // Applies `effort` (EdgeDrive::effort) to edge i for the next step, with no
  // servo of ours (BareWorld).
  virtual void apply_effort(BulletWorld& bullet, int i, double effort) const = 0;

  // The impact on edge i found at the end of the step: the approach speed at
  // the step's start (resting below kMinImpactSpeed_mps), the instant inside
  // the previous step, ...
  virtual double approach_at_start(const RefiningWorld::Impl& world, int i) const = 0;
  virtual double impact_instant(const RefiningWorld::Impl& world, int i, const ArmContact& contact,
                                double approach_mps) const = 0;
  // ... the object's velocity after it by Newton's law, at p with velocity v, ...
  virtual Eigen::Vector2d newton(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                                 const Eigen::Vector2d& v) const = 0;
  // ... the approach speeds that scale Bullet's impulse, ...
  virtual Approaches approaches(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                                const Eigen::Vector2d& v) const = 0;
  // ... the edge's intrinsic rate after it (a plate's body takes the scaled
  // impulse's share too), ...
  virtual double rate_after(RefiningWorld::Impl& world, int i, ImpactLaw law, double t_s, double scale) = 0;
  // ... and the true impact's record.
  virtual TrueImpact truth(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                           const Eigen::Vector2d& v, const Eigen::Vector2d& v_after, double rate_after) const = 0;
};

std::unique_ptr<Edges> make_hinged_arms(const PhysicsModel& model);
std::unique_ptr<Edges> make_sliding_plates(const PlateWorldModel& model);

// The object's body and Bullet's gravity for each kind of world.
ObjectBody object_body(const PhysicsModel& model);
ObjectBody object_body(const PlateWorldModel& model);
Eigen::Vector3d bullet_gravity(const PhysicsModel& model);

// The Wiper machine's lost checks (RefiningWorld::LostCheck): the puck below
// the pivots, over an arm's tip, past a pivot or through an arm.
std::string wiper_lost_reason(const PhysicsModel& model, const RefiningWorld& world);

}  // namespace wiper::physics
