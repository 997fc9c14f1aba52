#pragma once
// The physical model of the Wiper machine for the Bullet world (refining_world.h):
// every dimension, mass and material, in SI units with the unit in each name.
// The defaults are the thesis's machine (Sections 5.2 and 6.2): a table inclined
// 15 deg, pivots 10 cm apart, edges at theta = 40 deg from the vertical.
//
// Table-aligned frame, as the exact planar model (analytic/planar_model.h): x
// horizontal in the table, y up the table, z the table's normal. The right arm
// pivots at (+d/2, 0), the left at (-d/2, 0); each arm's inner face is the line
// through its pivot at angle theta - mu from the vertical (mu intrinsic,
// positive closing the wedge), so the exact model's geometry is reproduced.

namespace wiper::physics {

enum class PhysicsMode {
  kFull,   // finite-mass arms on motorised hinges, restitution and Coulomb friction
  kIdeal,  // arms of infinite mass following the commands exactly, Newton's law (5.2), no friction
};

// How an impact enters the trajectory.
enum class ImpactTiming {
  // Bullet's impulse is re-applied at the impact instant refined inside the
  // step, and the puck flown exactly from there (time-of-impact correction).
  kCorrected,
  // Bullet's own behaviour: the impulse acts at the start of the step after
  // the penetration (the trajectory trails by up to one step); the event's
  // time stamp is still interpolated.
  kBullet,
};

struct TableSpec {
  double incline_rad = 0.2617993877991494;  // 15 deg; 0 is a level table (no in-plane gravity)
  double g_mps2 = 9.81;                     // vertical gravity
  double drag_per_s = 0.0;                  // linear air drag on the puck (Bullet damping)
};

struct PuckSpec {
  double mass_kg = 0.05;
  double radius_m = 0.03;
  double thickness_m = 0.01;
  double inertia_kgm2 = 0.0;  // about the table normal; 0 means a uniform disc, m r^2 / 2
  double effective_inertia_kgm2() const;
};

struct ArmSpec {
  // L, from the pivot to the tip along the inner face. The thesis's orbits hit
  // the arms 0.7 m (Section 6.6.1) and 0.92 m (Chapter 7: theta 40 deg,
  // omega 1.1 pi rad/s) from the pivots, so its arms are longer than that.
  double length_m = 1.20;
  double width_m = 0.02;       // in the table plane, behind the inner face
  double height_m = 0.03;      // along the table normal
  double mass_kg = 1.0;
  double inertia_kgm2 = 0.0;   // about the centre of mass and the normal; 0 means a uniform box
  double effective_inertia_kgm2() const;
};

// How the full-mode arm's motor is driven (arm_servo.h).
enum class ServoKind {
  // A torque, computed at each step's start from the command and the measured
  // arm (feed-forward of inertia and gravity plus a critically damped PD at
  // bandwidth servo_gain), clamped to the torque limit and held over the step.
  // Inside an impact the arm is a free body on its hinge: the impact is the
  // two-body impact, and the servo answers from the next step, as a real motor
  // whose torque cannot change within the impact's millisecond.
  kTorque,
  // Bullet's hinge velocity motor, target mu_dot + Kp (mu_c - mu), with the
  // torque limit as its per-step impulse cap. It acts INSIDE the contact
  // solve: any impact whose angular impulse stays under torque_limit * step is
  // absorbed entirely (the arm behaves as infinitely massive), larger ones are
  // reduced by that cap; the outcome of an impact then depends on the step.
  kVelocity,
};

struct MotorSpec {
  ServoKind servo = ServoKind::kTorque;
  double servo_gain_per_s = 200.0;     // the servo's bandwidth (Kp); Kp * step must stay below 0.5
  double torque_limit_Nm = 5.0;        // the motor's peak torque (impulse cap per step)
  double speed_limit_radps = 20.0;     // commanded rates are clamped to this
  double rotor_inertia_kgm2 = 0.0;     // reflected rotor inertia, added to the arm's
};

struct ContactSpec {
  double restitution = 0.7;  // Newton's e at puck-arm contacts
  double friction = 0.3;     // Coulomb's mu at puck-arm contacts (ignored in ideal mode)
};

struct PhysicsModel {
  PhysicsMode mode = PhysicsMode::kFull;
  ImpactTiming timing = ImpactTiming::kCorrected;
  double step_s = 1e-3;
  double theta_rad = 0.6981317007977318;  // 40 deg
  double pivot_separation_m = 0.10;
  TableSpec table;
  PuckSpec puck;
  ArmSpec arm;
  MotorSpec motor;
  ContactSpec contact;

  // In-plane gravity g sin(incline), along -y.
  double plane_gravity_mps2() const;
  // One arm's moment of inertia about its pivot's axis: the box's about its
  // centre, its centre's offset from the hinge (parallel axes) and the rotor's.
  double arm_pivot_inertia_kgm2() const;
  // Refuses impossible physics (ParameterError): e outside [0, 1], friction < 0,
  // non-positive masses or sizes, theta outside (0, 90) deg, incline outside
  // [0, 90) deg, a step outside (0, 0.01] s, Kp * step >= 0.5, ...
  void validate() const;
};

}  // namespace wiper::physics
