#pragma once
// The model of a plate world (RefiningWorld with sliding edges): one object
// (a puck or a ball) between plates that TRANSLATE along their own inward normals. Both variants
// are such a world, in a frame chosen so that every plate's normal is a world
// axis (the square wedge: x along the right edge's normal, y along the left's,
// which are orthogonal at theta = 45 deg; the ball: y up). A plate then moves
// along one world axis with Bullet's linear factor and needs no joint, and the
// object's motion along each normal is the 1D ball of Section 5.2.
//
// No Bullet types; the variants' public configs (variant_plants.h) build it.

#include <Eigen/Core>
#include <array>

#include "physics/physics_model.h"
#include "physics/variant_specs.h"

namespace wiper::physics {

enum class ObjectShape {
  kCylinder,  // a puck whose axis is the world z axis (the table's normal)
  kSphere,
};

// One plate: its face is the plane {x_axis = position}, the body lies behind
// it (toward -axis), and the object is on the + side.
struct PlateAxisSpec {
  int axis = 0;               // 0: the face's inward normal is +x; 1: +y
  double along_min_m = -0.1;  // the face's extent along the other in-plane axis
  double along_max_m = 0.6;
  double width_m = 0.02;      // behind the face, along the normal
  double depth_m = 0.03;      // along z
  double mass_kg = 1.0;       // full mode; ideal plates are kinematic
};

struct PlateWorldModel {
  physics::PhysicsMode mode = physics::PhysicsMode::kFull;
  physics::ImpactTiming timing = physics::ImpactTiming::kCorrected;
  double step_s = 1e-3;
  Eigen::Vector3d gravity_mps2 = {0, -9.81, 0};  // world frame, on every dynamic body
  ObjectShape shape = ObjectShape::kCylinder;
  double object_mass_kg = 0.05;
  double object_radius_m = 0.03;
  double object_thickness_m = 0.01;  // cylinders only
  double object_inertia_kgm2 = 0;    // about z; 0 means a uniform body
  bool planar = true;    // the object moves in x and y; otherwise along y only
  bool spins = true;     // the object turns about z (friction can spin it)
  double drag_per_s = 0; // linear drag on the object
  int plate_count = 2;
  std::array<PlateAxisSpec, 2> plates{};
  LinearMotorSpec motor;
  physics::ContactSpec contact;

  // The gravity the object feels in its plane of motion (x, y), with the axes
  // it cannot move along removed.
  Eigen::Vector2d object_gravity() const;
  // The gravity along plate i's axis (what its motor must hold).
  double plate_gravity(int i) const;
  double effective_object_inertia() const;
};

}  // namespace wiper::physics
