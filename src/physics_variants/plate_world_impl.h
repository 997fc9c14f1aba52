#pragma once
// INTERNAL to src/physics_variants: PlateWorld's state (Bullet types via
// PlateBulletWorld).

#include <array>
#include <limits>
#include <vector>

#include "physics/command_segment.h"
#include "physics/contact_scan.h"
#include "physics_variants/plate_bullet_world.h"
#include "physics_variants/plate_world.h"

namespace wiper::physics_variants {

// The world at the start of the step being taken.
struct PlateStepStart {
  double t_s = 0;
  ObjectState object;
  Eigen::Vector2d object_internal_velocity = Eigen::Vector2d::Zero();
  std::array<ArmSample, 2> plates{};
  // The rate change the step's external forces (gravity, the motor) give each
  // plate, as Bullet's solver sees it before the contact.
  std::array<double, 2> plate_external_dv{0, 0};
};

// Approach speeds below this are resting contact, not impacts.
inline constexpr double kMinImpactSpeed_mps = 1e-3;

struct PlateWorld::Impl {
  Impl(const PlateWorldModel& model, double t0_s, const ObjectState& object,
       const std::array<ArmSample, 2>& plates);

  PlateWorldModel model_;
  PlateBulletWorld bullet_;
  double t0_s_;
  long steps_ = 0;
  Eigen::Vector2d gravity_;
  physics::CommandSegment current_, previous_;
  PlateStepStart start_;
  std::array<physics::ArmContact, 2> contacts_{};
  std::array<bool, 2> touching_{false, false};
  // The object rests on plate i: the last step's contact pushed without an
  // impact. Along that plate's axis the solver, not the free flight, set the
  // velocity, so it is not half a step behind there.
  std::array<bool, 2> resting_{false, false};

  double time_s() const;
  ObjectState object() const;
  ArmSample plate(int i) const;
  void set_object(const ObjectState& object);
  void drive_plates();
  void before_step();
  void scan_contacts();
  void step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts);
  // Returns false when the contact is resting rather than an impact.
  bool handle_impact(int plate, const physics::ArmContact& contact, std::vector<ImpactRecord>& impacts);
  // The instant the impact found at the end of this step happened, in the previous step.
  double impact_instant(int plate, const physics::ArmContact& contact, double approach_mps) const;
  // The plate during the previous step (the one the impact lies in).
  ArmSample plate_at(int plate, double t_s) const;
  double plate_acceleration_before(int plate) const;
};

}  // namespace wiper::physics_variants
