#pragma once
// INTERNAL to src/physics: PhysicsWorld's state (Bullet types via BulletWorld).

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "physics/bullet_world.h"
#include "physics/command_segment.h"
#include "physics/contact_scan.h"
#include "physics/physics_world.h"

namespace wiper::physics {

// The quadratic an arm follows from t0 (the command in force).
// What the contact scan found for one arm at the end of a step.

// The world at the start of the step being taken.
struct StepStart {
  double t_s = 0;
  ObjectState puck;
  Eigen::Vector2d puck_internal_velocity = Eigen::Vector2d::Zero();
  std::array<ArmSample, 2> arms{};
};

// Approach speeds below this are resting contact, not impacts.
inline constexpr double kMinImpactSpeed_mps = 1e-3;

struct PhysicsWorld::Impl {
  Impl(const PhysicsModel& model, double t0_s, const ObjectState& puck,
       const std::array<ArmSample, 2>& arms);

  PhysicsModel model_;
  BulletWorld bullet_;
  double t0_s_;
  long steps_ = 0;
  Eigen::Vector2d gravity_;
  CommandSegment current_, previous_;
  StepStart start_;
  std::array<ArmContact, 2> contacts_{};
  std::array<bool, 2> touching_{false, false};
  std::array<double, 2> drive_acceleration_{std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN()};
  std::string lost_reason_;

  double time_s() const;
  ObjectState puck() const;
  ArmSample arm(int i) const;
  void set_puck(const ObjectState& puck);
  void drive_arms();
  void before_step();
  void scan_contacts();
  void step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts);
  // Returns false when the contact is resting rather than an impact.
  bool handle_impact(int arm, const ArmContact& contact, std::vector<ImpactRecord>& impacts);
  // The arm during the previous step (the one the impact lies in).
  ArmSample arm_at(int arm, double t_s) const;
  ArmPose pose_at(int arm, double t_s) const;
  void check_lost();
};

}  // namespace wiper::physics
