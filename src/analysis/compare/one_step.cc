#include "analysis/compare/one_step.h"

#include <cmath>

#include "analytic/planar_dynamics.h"
#include "analytic/planar_projection.h"

namespace wiper::compare {

namespace {

analytic::PlanarState post_impact_state(const ImpactRecord& impact) {
  return {impact.truth.t_s, impact.after.position, impact.after.velocity, static_cast<Edge>(impact.truth.arm)};
}

}  // namespace

Prediction predict_with_planar(const PredictionModels& models, const ImpactRecord& from) {
  analytic::PlanarState start = post_impact_state(from);
  // A finite-mass arm recoils from the impact: the physics puck may then sit
  // behind the line of the arm as commanded, where the planar model's ideal
  // arm is. It starts on that line instead (the recoil is the model's error).
  const Edge edge = static_cast<Edge>(from.truth.arm);
  const double gap = analytic::edge_gap(models.planar, models.motions, edge, start, start.t_s).gap;
  if (gap < 0.0) {
    const analytic::EdgePose pose = analytic::edge_pose(models.planar.geometry, models.motions, edge, start.t_s);
    start.position += (1e-12 - gap) * pose.normal;
  }
  const analytic::PlanarEvent event = analytic::next_impact(models.planar, models.motions, start);
  Prediction p;
  p.status = event.status == analytic::PlanarStatus::kImpact ? "impact" : event.reason;
  if (event.status != analytic::PlanarStatus::kImpact) return p;
  p.ok = true;
  p.arm = index_of(event.edge);
  p.t_s = event.state.t_s;
  p.position = event.state.position;
  p.velocity_before = event.velocity_before;
  p.velocity_after = event.state.velocity;
  return p;
}

Prediction predict_with_map(const PredictionModels& models, const ImpactRecord& from) {
  const analytic::PlanarGeometry& geometry = models.planar.geometry;
  const Edge edge = static_cast<Edge>(from.truth.arm);
  const analytic::WedgeMapState state = analytic::to_map_state(geometry, post_impact_state(from), edge);
  const analytic::MapStep step = analytic::step_rotational_map(models.wedge, models.motions, state);
  Prediction p;
  p.status = step.status == analytic::MapStatus::kOk ? "impact" : analytic::to_string(step.status);
  if (step.status != analytic::MapStatus::kOk) return p;
  // The flight (6.2) in the fixed wedge gives the velocity the map sees just
  // before the impact, in the next edge's nominal frame.
  const analytic::WedgeFlight flight = analytic::wedge_flight(models.wedge, state.Vr, state.Vn, state.R);
  const analytic::EdgePose next = analytic::nominal_pose(geometry, step.next.edge);
  const double theta = geometry.theta_rad;
  p.ok = true;
  p.arm = index_of(step.next.edge);
  p.t_s = step.next.t_s;
  p.velocity_before = flight.Vr_before * std::cos(theta) * next.direction -
                      flight.Vn_before * std::sin(theta) * next.normal;
  const analytic::PlanarState after = analytic::to_planar_state(geometry, models.motions, step.next);
  p.position = after.position;
  p.velocity_after = after.velocity;
  return p;
}

OneStepError one_step_error(const Prediction& prediction, const ImpactRecord& actual) {
  OneStepError error;
  error.status = prediction.status;
  if (!prediction.ok) return error;
  if (prediction.arm != actual.truth.arm) {
    error.status = "other arm";
    return error;
  }
  error.ok = true;
  error.time_s = prediction.t_s - actual.truth.t_s;
  error.position_m = (prediction.position - actual.after.position).norm();
  error.velocity_before_mps = (prediction.velocity_before - actual.before.velocity).norm();
  error.velocity_after_mps = (prediction.velocity_after - actual.after.velocity).norm();
  return error;
}

std::vector<ImpactComparison> compare_impacts(const PredictionModels& models,
                                              const std::vector<ImpactRecord>& records) {
  std::vector<ImpactComparison> out;
  for (std::size_t i = 1; i < records.size(); ++i) {
    ImpactComparison c;
    c.k = static_cast<int>(i) + 1;
    c.t_s = records[i].truth.t_s;
    c.flight_s = records[i].truth.t_s - records[i - 1].truth.t_s;
    c.arm = records[i].truth.arm;
    c.planar = one_step_error(predict_with_planar(models, records[i - 1]), records[i]);
    c.map = one_step_error(predict_with_map(models, records[i - 1]), records[i]);
    out.push_back(c);
  }
  return out;
}

namespace {

class Accumulator {
 public:
  void add(double error, double scale) {
    ++stats_.count;
    sum_ += error;
    square_ += error * error;
    max_abs_ = std::max(max_abs_, std::abs(error));
    max_relative_ = std::max(max_relative_, std::abs(error) / scale);
  }
  ErrorStatistics result() const {
    ErrorStatistics s = stats_;
    if (s.count == 0) return s;
    s.mean = sum_ / s.count;
    s.rms = std::sqrt(square_ / s.count);
    s.max_abs = max_abs_;
    s.max_relative = max_relative_;
    return s;
  }

 private:
  ErrorStatistics stats_;
  double sum_ = 0, square_ = 0, max_abs_ = 0, max_relative_ = 0;
};

template <typename Pick>
ModelErrorStatistics statistics(const std::vector<ImpactComparison>& impacts,
                                const std::vector<ImpactRecord>& records, int first_k, Pick pick) {
  ModelErrorStatistics out;
  Accumulator time, position, before, after;
  for (const ImpactComparison& c : impacts) {
    if (c.k < first_k) continue;
    const OneStepError& e = pick(c);
    if (!e.ok) {
      ++out.failed;
      continue;
    }
    ++out.predicted;
    const ImpactRecord& actual = records[static_cast<std::size_t>(c.k - 1)];
    const double speed = actual.before.velocity.norm();
    time.add(e.time_s, c.flight_s);
    position.add(e.position_m, actual.after.position.norm());
    before.add(e.velocity_before_mps, speed);
    after.add(e.velocity_after_mps, speed);
  }
  out.time = time.result();
  out.position = position.result();
  out.velocity_before = before.result();
  out.velocity_after = after.result();
  return out;
}

}  // namespace

ModelErrorStatistics planar_statistics(const std::vector<ImpactComparison>& impacts,
                                       const std::vector<ImpactRecord>& records, int first_k) {
  return statistics(impacts, records, first_k, [](const ImpactComparison& c) -> const OneStepError& { return c.planar; });
}

ModelErrorStatistics map_statistics(const std::vector<ImpactComparison>& impacts,
                                    const std::vector<ImpactRecord>& records, int first_k) {
  return statistics(impacts, records, first_k, [](const ImpactComparison& c) -> const OneStepError& { return c.map; });
}

}  // namespace wiper::compare
