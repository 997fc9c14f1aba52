// SquareWedgePlant (plants.h): in the square wedge with edges that slide along
// their normals, the motion along each edge's normal is a 1D bouncing ball
// under g / sqrt(2) that the other edge never disturbs (Section 5.2, Fig. 5.4):
// the plant is two BallPlants, exactly.

#include <algorithm>
#include <cmath>

#include "analytic/plants.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {

// Each axis is an edge's inward normal from the vertex, n_right = (-c, c) and
// n_left = (c, c) with c = cos 45 deg: a point of the table is the sum of its
// two heights along their normals. `own` is the height (or rate) along
// `axis`'s normal, `other` along the other edge's.
Eigen::Vector2d to_table(int axis, double own, double other) {
  const double c = std::sqrt(0.5);
  const double right = axis == 0 ? own : other, left = axis == 0 ? other : own;
  return {c * (left - right), c * (left + right)};
}

}  // namespace

SquareWedgePlant::SquareWedgePlant(const SquareWedgePlantConfig& config) : config_(config) {
  for (int axis = 0; axis < 2; ++axis) {
    BallPlantConfig ball;
    ball.model.g_mps2 = config.g_mps2 / std::sqrt(2.0);
    ball.model.restitution = config.restitution;
    ball.dynamics = BallDynamicsKind::kExact;
    ball.paddle_min_m = config.edge_min_m;
    ball.paddle_max_m = config.edge_max_m;
    ball.t0_s = config.t0_s;
    ball.ball_height_m = config.height_m[axis];
    ball.ball_velocity_mps = config.velocity_mps[axis];
    axes_[axis] = std::make_unique<BallPlant>(ball);
  }
}

PlantConstants SquareWedgePlant::nominal_constants() const {
  PlantConstants constants = axes_[0]->nominal_constants();
  constants.kind = PlantKind::kSquareWedge;
  constants.arm_count = 2;
  constants.g_mps2 = config_.g_mps2;  // the table-plane value; each axis feels g / sqrt(2)
  constants.theta_rad = deg_to_rad(45.0);
  return constants;
}

double SquareWedgePlant::time_s() const { return axes_[0]->time_s(); }

ArmMeasurement SquareWedgePlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = time_s();
  measurement.arm_count = 2;
  for (int axis = 0; axis < 2; ++axis) measurement.arms[axis] = axes_[axis]->measure_arms().arms[0];
  return measurement;
}

PlantStatus SquareWedgePlant::advance(double t_end_s, const ArmCommand& command,
                                      std::vector<TrueImpact>& impacts) {
  const size_t first = impacts.size(), first_record = records_.size();
  // Each axis as it was at the tick's start: advanced alone to an impact on the
  // other axis, a copy gives its height and rate at that instant.
  const BallPlant start[2] = {*axes_[0], *axes_[1]};
  ArmCommand single[2];
  std::vector<ImpactRecord> axis_records[2];
  PlantStatus status = PlantStatus::kRunning;
  for (int axis = 0; axis < 2; ++axis) {
    single[axis].arms[0] = command.arms[axis];
    const size_t before = impacts.size();
    if (axes_[axis]->advance_recording(t_end_s, single[axis], impacts, axis_records[axis]) == PlantStatus::kLost)
      status = PlantStatus::kLost;
    for (size_t i = before; i < impacts.size(); ++i) impacts[i].arm = axis;
  }
  const auto by_time = [](const TrueImpact& a, const TrueImpact& b) { return a.t_s < b.t_s; };
  std::stable_sort(impacts.begin() + static_cast<std::ptrdiff_t>(first), impacts.end(), by_time);
  for (int axis = 0; axis < 2; ++axis) {
    const int other = 1 - axis;
    for (ImpactRecord record : axis_records[axis]) {
      // The other axis along its normal at this instant: its own impact then
      // (the puck at the vertex meets both edges at once), or its flight.
      const auto same_instant = std::find_if(axis_records[other].begin(), axis_records[other].end(),
                                             [&record](const ImpactRecord& o) { return o.truth.t_s == record.truth.t_s; });
      double height = 0, rate_before = 0, rate_after = 0;
      if (same_instant != axis_records[other].end()) {
        height = same_instant->after.position.y();
        rate_before = same_instant->before.velocity.y();
        rate_after = same_instant->after.velocity.y();
      } else {
        BallPlant flown = start[other];
        std::vector<TrueImpact> ignored;
        flown.advance(record.truth.t_s, single[other], ignored);
        const PlantSnapshot o = flown.snapshot();
        height = o.y_m;
        rate_before = rate_after = o.vy_mps;
      }
      record.truth.arm = axis;
      const Eigen::Vector2d position = to_table(axis, record.after.position.y(), height);
      records_.push_back(impact_record(record.truth, position, to_table(axis, record.before.velocity.y(), rate_before),
                                       to_table(axis, record.after.velocity.y(), rate_after)));
    }
  }
  std::stable_sort(records_.begin() + static_cast<std::ptrdiff_t>(first_record), records_.end(),
                   [&by_time](const ImpactRecord& a, const ImpactRecord& b) { return by_time(a.truth, b.truth); });
  return status;
}

std::string SquareWedgePlant::lost_reason() const {
  for (int axis = 0; axis < 2; ++axis) {
    const std::string reason = axes_[axis]->lost_reason();
    if (!reason.empty()) return std::string(axis == 0 ? "right" : "left") + " edge: " + reason;
  }
  return {};
}

PlantSnapshot SquareWedgePlant::snapshot() const {
  const PlantSnapshot right = axes_[0]->snapshot(), left = axes_[1]->snapshot();
  PlantSnapshot snapshot;
  snapshot.t_s = right.t_s;
  snapshot.arm_count = 2;
  snapshot.arm_position = {right.arm_position[0], left.arm_position[0]};
  const Eigen::Vector2d position = to_table(0, right.y_m, left.y_m), velocity = to_table(0, right.vy_mps, left.vy_mps);
  snapshot.x_m = position.x();
  snapshot.y_m = position.y();
  snapshot.vx_mps = velocity.x();
  snapshot.vy_mps = velocity.y();
  return snapshot;
}

}  // namespace wiper::analytic
