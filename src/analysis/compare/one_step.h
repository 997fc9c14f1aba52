#pragma once
// One-step predictions (docs/compare.md): from the puck's state just after
// physics impact k, the next impact as the exact planar model (planar_dynamics.h)
// and the rotational map B~ (6.60) predict it, both with the arms moving as the
// physics arms were commanded; then the prediction's error against the physics
// impact k + 1. Long free runs diverge; one step ahead is the fair comparison.
//
// Errors are prediction minus physics: the time [s] signed; the centre's
// position [m] and the velocities just before and after the impact [m/s] as
// the norms of the difference vectors. The map's state is read from the
// physics state with planar_projection.h (R from the virtual vertex), and its
// prediction placed back on the arm as it really is at the predicted instant.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "analytic/planar_model.h"
#include "analytic/wedge_map.h"
#include "physics/refining_world.h"

namespace wiper::compare {

struct PredictionModels {
  analytic::PlanarModel planar;
  analytic::WedgeModel wedge;     // the map's: the planar model's theta, e and g
  analytic::EdgeMotions motions;  // the arms as commanded (commanded_motion.h)
};

struct Prediction {
  bool ok = false;
  std::string status;  // "impact", or the model's reason for none (lost, same-edge, ...)
  int arm = -1;
  double t_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_before = Eigen::Vector2d::Zero(), velocity_after = Eigen::Vector2d::Zero();
};

Prediction predict_with_planar(const PredictionModels& models, const ImpactRecord& from);
Prediction predict_with_map(const PredictionModels& models, const ImpactRecord& from);

struct OneStepError {
  bool ok = false;          // the model predicted an impact on the arm the physics hit
  std::string status;       // the prediction's status, or "other arm"
  double time_s = NAN, position_m = NAN, velocity_before_mps = NAN, velocity_after_mps = NAN;
};
OneStepError one_step_error(const Prediction& prediction, const ImpactRecord& actual);

// Impact k (from 1) of the physics, predicted from impact k - 1.
struct ImpactComparison {
  int k = 0;
  double t_s = 0, flight_s = 0;
  int arm = 0;
  OneStepError planar, map;
};
std::vector<ImpactComparison> compare_impacts(const PredictionModels& models,
                                              const std::vector<ImpactRecord>& records);

// Statistics of one error over the impacts a model predicted.
struct ErrorStatistics {
  int count = 0;
  double mean = NAN, rms = NAN, max_abs = NAN;
  // max over impacts of |error| / scale: time over the flight, position over
  // the centre's distance from the pivots' midpoint, velocities over the
  // physics' speed before the impact.
  double max_relative = NAN;
};
struct ModelErrorStatistics {
  int predicted = 0, failed = 0;
  ErrorStatistics time, position, velocity_before, velocity_after;
};
// Over the impacts k >= first_k (the whole run by default).
ModelErrorStatistics planar_statistics(const std::vector<ImpactComparison>& impacts,
                                       const std::vector<ImpactRecord>& records, int first_k = 1);
ModelErrorStatistics map_statistics(const std::vector<ImpactComparison>& impacts,
                                    const std::vector<ImpactRecord>& records, int first_k = 1);

}  // namespace wiper::compare
