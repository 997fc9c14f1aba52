#pragma once
// INTERNAL to src/physics (Bullet types): the one class that owns every Bullet
// object of a world (collision configuration, dispatcher, broadphase, solver,
// world, shapes, the object's body, the edges' bodies and hinges), with the
// solver settings and body defaults that make impacts right (docs/physics.md,
// "Settings that matter"). The edges' kinematics (edges.h) make and place the
// edges' bodies; RefiningWorld (refining_world.h) drives it.

#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace wiper::physics {

// The driven object: a puck (a cylinder about the table's normal, z) or a ball.
struct ObjectBody {
  bool sphere = false;
  double mass_kg = 0;
  double radius_m = 0;
  double thickness_m = 0;  // cylinders only
  double inertia_kgm2 = 0; // about z (the x and y inertias do not matter: locked)
  double restitution = 0;  // the pair's (the edges carry 1)
  double friction = 0;     // the pair's (the edges carry 1)
  bool planar = true;      // moves in x and y; otherwise along y only
  bool spins = true;       // turns about z
  double drag_per_s = 0;
};

class BulletWorld {
 public:
  // `filtered`: the object and the edges in collision groups of their own, so
  // that edges never meet each other (the square wedge's faces cross).
  BulletWorld(const Eigen::Vector3d& gravity_mps2, const ObjectBody& object, bool filtered);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // The callbacks receive `owner` as the world's user info; `post` runs after
  // each internal step (the contact scan), `pre` before it.
  void set_callbacks(void* owner, btInternalTickCallback pre, btInternalTickCallback post);
  // One fixed step: stepSimulation(dt, 1, dt), so one call is one internal step
  // (Bullet's default is a 60 Hz accumulator with interpolation).
  void step(double dt_s);

  btDiscreteDynamicsWorld& world() { return *world_; }
  btRigidBody& object() { return *object_; }
  const btRigidBody& object() const { return *object_; }
  btRigidBody& edge(int i) { return *edges_[static_cast<std::size_t>(i)]; }
  const btRigidBody& edge(int i) const { return *edges_[static_cast<std::size_t>(i)]; }
  btHingeConstraint* hinge(int i) { return hinges_[static_cast<std::size_t>(i)].get(); }
  int edge_index(const btCollisionObject* body) const;  // -1 if not an edge

  // Keeps a shape alive as long as the world; returns it.
  btCollisionShape* keep(std::unique_ptr<btCollisionShape> shape);
  // Takes edge i's body (already placed) and adds it to the world.
  void add_edge(int i, std::unique_ptr<btRigidBody> body);
  void add_hinge(int i, std::unique_ptr<btHingeConstraint> hinge);

 private:
  bool filtered_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btRigidBody> object_;
  std::array<std::unique_ptr<btRigidBody>, 2> edges_;
  std::array<std::unique_ptr<btHingeConstraint>, 2> hinges_;

  void make_object(const ObjectBody& spec);
};

// Collision margins far below the bodies' sizes: Bullet's 4 cm default would
// exceed the arms' half-width and round every face (a sphere's margin is its
// radius and stays so).
inline constexpr double kMargin_m = 1e-4;

// Defaults every edge body shares: restitution and friction 1 (Bullet
// multiplies the pair's), no speculative contacts, never asleep; kinematic
// (infinite mass, its pose imposed each step) in ideal mode.
void set_edge_defaults(btRigidBody& body, bool kinematic);

}  // namespace wiper::physics
