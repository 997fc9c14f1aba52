#pragma once
// INTERNAL to src/physics: RefiningWorld's state and step, written once for
// every edge kinematics (edges.h); Bullet types via BulletWorld.

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "physics/internal/bullet_world.h"
#include "physics/internal/command_segment.h"
#include "physics/internal/contact_scan.h"
#include "physics/internal/edges.h"
#include "physics/refining_world.h"

namespace wiper::physics {

// Approach speeds below this are resting contact, not impacts.
inline constexpr double kMinImpactSpeed_mps = 1e-3;

// What the world is, apart from its edges: the settings the skeleton needs.
struct WorldSettings {
  PhysicsMode mode = PhysicsMode::kFull;
  ImpactTiming timing = ImpactTiming::kCorrected;
  double step_s = 1e-3;
  double restitution = 0.7;
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();  // on the object, in its plane of motion
  bool spins = true;
};

// The world at the start of the step being taken.
struct StepStart {
  double t_s = 0;
  ObjectState object;
  Eigen::Vector2d object_internal_velocity = Eigen::Vector2d::Zero();
  std::array<ArmSample, 2> edges{};
};

// What the servo did over the step being taken.
struct EdgeDrive {
  // The intrinsic acceleration the motor and the edge's weight alone give it
  // (RefiningWorld::edge_drive_acceleration).
  double acceleration = std::numeric_limits<double>::quiet_NaN();
  // The rate change the step's external forces (gravity, the motor) give a
  // plate, as Bullet's solver sees it before the contact.
  double external_dv = 0;
  // The torque [N m] (arm, counter-clockwise) or force [N] (plate, along its
  // axis) the servo applied over the step; NaN where Bullet's own motor acts.
  double effort = std::numeric_limits<double>::quiet_NaN();
};

struct RefiningWorld::Impl {
  Impl(std::unique_ptr<Edges> edges, const WorldSettings& settings, const Eigen::Vector3d& gravity3,
       const ObjectBody& body, bool filtered, double t0_s, const ObjectState& object,
       const std::array<ArmSample, 2>& starts);

  std::unique_ptr<Edges> edges_;
  WorldSettings settings_;
  BulletWorld bullet_;
  double t0_s_;
  long steps_ = 0;
  CommandSegment current_, previous_;
  StepStart start_;
  std::array<ArmContact, 2> contacts_{};
  std::array<bool, 2> touching_{false, false};
  // The object rests on edge i: the last step's contact pushed without an
  // impact (used only along an edge's resting_axis).
  std::array<bool, 2> resting_{false, false};
  std::array<EdgeDrive, 2> drive_{};
  LostCheck lost_check_;
  std::string lost_reason_;
  const RefiningWorld* owner_ = nullptr;  // for the lost check

  bool ideal() const { return settings_.mode == PhysicsMode::kIdeal; }
  double time_s() const;
  ObjectState object() const;
  ArmSample edge(int i) const;
  void set_object(const ObjectState& object);
  void drive_edges();
  void before_step();
  void scan_contacts();
  void step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts);
  // Returns false when the contact is resting rather than an impact.
  bool handle_impact(int i, const ArmContact& contact, std::vector<ImpactRecord>& impacts);
};

}  // namespace wiper::physics
