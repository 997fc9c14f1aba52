#pragma once
// The analytic plants: the thesis's models behind the Plant interface
// (plant/plant.h), so that a controller drives them exactly as it drives the
// physics. The arms are ideal: between two ticks each follows its command's
// quadratic exactly (infinite mass, no motor), and the impacts are found
// exactly against that motion.
//
//   BallPlant          the 1D ball on its paddle: exact model (3.4)-(3.6) or
//                      the small-amplitude map (Holmes); an exact ball that
//                      stops bouncing rests on the paddle until the paddle
//                      falls away faster than g
//   SquareWedgePlant   the square wedge with edges sliding along their normals
//                      (Fig. 5.4): two independent exact balls, one per edge,
//                      each under g / sqrt(2) (Sections 5.2 and 7.2)
//   PlanarPlant        Wiper on the exact planar model (5.1)-(5.2): a disc
//                      between two straight arms at their true (commanded)
//                      angles, no small-amplitude assumption
//   WiperMapPlant      Wiper on the rotational map B~ (6.59)-(6.61): the flight
//                      (6.2)-(6.5) in the fixed wedge, the impact rule on the arm
//                      at its commanded angle and rate

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "analytic/ball_model.h"
#include "analytic/planar_model.h"
#include "analytic/wedge_model.h"
#include "plant/plant.h"

namespace wiper::analytic {

// The exact plants keep an ImpactRecord (plant/impact_record.h) per impact, in
// the plant's snapshot frame. The analytic objects never turn (a point, or the
// planar model's frictionless disc), so their spin is 0.
ImpactRecord impact_record(const TrueImpact& truth, const Eigen::Vector2d& position,
                           const Eigen::Vector2d& velocity_before, const Eigen::Vector2d& velocity_after);

enum class BallDynamicsKind { kExact, kMap };

struct BallPlantConfig {
  BallModel model;                       // TRUE g and e
  BallDynamicsKind dynamics = BallDynamicsKind::kExact;
  double paddle_min_m = -0.5, paddle_max_m = 0.5;  // the arm range reported to controllers
  double t0_s = 0;
  // The ball's free start: thrown at t0 from height s0 with velocity v0, the
  // paddle at rest at paddle0.
  double ball_height_m = 0.3, ball_velocity_mps = 0.0, paddle_position_m = 0.0;
};

class BallPlant final : public Plant {
 public:
  explicit BallPlant(const BallPlantConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;
  double time_s() const override { return t_; }
  ArmMeasurement measure_arms() const override;
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  // advance(), also appending each impact with the ball's state (x = 0, y the
  // height) to `records`; none with the map, whose ball flies back to the
  // height it left wherever the paddle is, so it has no place at the impact.
  PlantStatus advance_recording(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts,
                                std::vector<ImpactRecord>& records);
  std::string lost_reason() const override { return lost_reason_; }
  PlantSnapshot snapshot() const override;
  // Ground truth for tests and recorders (never for controllers).
  BallState flight_origin() const { return origin_; }
  bool ball_resting() const { return resting_; }
  // Every impact advance() has found, with the ball's state (exact dynamics only).
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 private:
  BallPlantConfig config_;
  double t_;
  ArmSetpoint paddle_;   // the quadratic in force since t_
  BallState origin_;     // the ball's last impact (or throw): t, height, velocity
  bool resting_ = false; // the ball lies on the paddle and moves with it
  std::string lost_reason_;
  std::vector<ImpactRecord> records_;
};

struct SquareWedgePlantConfig {
  double g_mps2 = 2.5390;      // table-plane gravity; each axis feels g / sqrt(2)
  double restitution = 0.7;    // TRUE e
  double edge_min_m = -0.5, edge_max_m = 0.5;
  double t0_s = 0;
  // The free start along each edge's normal axis: height above the edge, velocity.
  double height_m[2] = {0.3, 0.3};
  double velocity_mps[2] = {0.0, 0.0};
};

class SquareWedgePlant final : public Plant {
 public:
  explicit SquareWedgePlant(const SquareWedgePlantConfig& config);
  PlantConstants nominal_constants() const override;
  double time_s() const override;
  ArmMeasurement measure_arms() const override;
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override;
  PlantSnapshot snapshot() const override;
  // Every impact with the puck's state in the table frame (the snapshot's).
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 private:
  SquareWedgePlantConfig config_;
  std::unique_ptr<BallPlant> axes_[2];
  std::vector<ImpactRecord> records_;
};

struct WiperMapPlantConfig {
  WedgeModel model;                   // TRUE theta, e, g
  double arm_min_rad = -0.6, arm_max_rad = 0.6;
  WedgeMapState start;                // the puck just after an impact (the map's state)
  double arm_length_m = 1.2;          // beyond R cos(theta) > length the puck is lost
};

// What both Wiper plants report of a puck at `now` (its time and planar
// state) and their two arms: the map's puck is drawn in the wedge at rest.
PlantSnapshot wedge_snapshot(double t_s, const PlanarState& now, const ArmSetpoint (&arms)[2]);

class WiperMapPlant final : public Plant {
 public:
  explicit WiperMapPlant(const WiperMapPlantConfig& config);
  PlantConstants nominal_constants() const override;
  double time_s() const override { return t_; }
  ArmMeasurement measure_arms() const override;
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return lost_reason_; }
  // The puck between impacts flies (6.2)-(6.5) from the last impact state.
  PlantSnapshot snapshot() const override;
  // None: B~ flies the puck in the wedge at rest, so its state at an impact
  // is not the object's in the table frame.
  const std::vector<ImpactRecord>& impact_records() const override { return no_records_; }
  const WedgeMapState& last_impact() const { return state_; }  // ground truth

 private:
  WiperMapPlantConfig config_;
  double t_;
  ArmSetpoint arms_[2];
  WedgeMapState state_;
  std::vector<ImpactRecord> no_records_;
  double next_impact_s_;     // the flight (6.5) fixes it at each impact
  std::string lost_reason_;
  void schedule_next_impact();
};

struct PlanarPlantConfig {
  PlanarModel model;                  // TRUE geometry, e, g
  double arm_min_rad = -0.6, arm_max_rad = 0.6;
  PlanarState start;                  // a free throw (or a post-impact state with last_edge)
  std::array<ArmSample, 2> arms{};    // the arms' start (position, rate)
};

class PlanarPlant final : public Plant {
 public:
  explicit PlanarPlant(const PlanarPlantConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;
  double time_s() const override { return t_; }
  ArmMeasurement measure_arms() const override;
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return lost_reason_; }
  PlantSnapshot snapshot() const override;
  // Ground truth: the state after the last impact (or the throw), and the
  // velocity just before that impact.
  const PlanarState& last_impact() const { return state_; }
  const Eigen::Vector2d& velocity_before_last_impact() const { return velocity_before_; }
  // Every impact with the puck's state.
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 private:
  PlanarPlantConfig config_;
  double t_;
  ArmSetpoint arms_[2];
  PlanarState state_;
  Eigen::Vector2d velocity_before_ = Eigen::Vector2d::Zero();
  std::string lost_reason_;
  std::vector<ImpactRecord> records_;
};

}  // namespace wiper::analytic
