// SquareWedgePlant (plants.h): in the square wedge with edges that slide along
// their normals, the motion along each edge's normal is a 1D bouncing ball
// under g / sqrt(2) that the other edge never disturbs (Section 5.2, Fig. 5.4):
// the plant is two BallPlants, exactly.

#include <algorithm>
#include <cmath>

#include "analytic/plants.h"
#include "core/units.h"

namespace wiper::analytic {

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
  const size_t first = impacts.size();
  PlantStatus status = PlantStatus::kRunning;
  for (int axis = 0; axis < 2; ++axis) {
    ArmCommand single;
    single.arms[0] = command.arms[axis];
    const size_t before = impacts.size();
    if (axes_[axis]->advance(t_end_s, single, impacts) == PlantStatus::kLost) status = PlantStatus::kLost;
    for (size_t i = before; i < impacts.size(); ++i) impacts[i].arm = axis;
  }
  std::stable_sort(impacts.begin() + static_cast<std::ptrdiff_t>(first), impacts.end(),
                   [](const TrueImpact& a, const TrueImpact& b) { return a.t_s < b.t_s; });
  return status;
}

std::string SquareWedgePlant::lost_reason() const {
  for (int axis = 0; axis < 2; ++axis) {
    const std::string reason = axes_[axis]->lost_reason();
    if (!reason.empty()) return std::string(axis == 0 ? "right" : "left") + " edge: " + reason;
  }
  return {};
}

// Each axis is an edge's inward normal from the vertex, n_right = (-c, c) and
// n_left = (c, c) with c = cos 45 deg: the centre is the sum of the two heights
// along their normals.
PlantSnapshot SquareWedgePlant::snapshot() const {
  const double c = std::sqrt(0.5);
  const PlantSnapshot right = axes_[0]->snapshot(), left = axes_[1]->snapshot();
  PlantSnapshot snapshot;
  snapshot.t_s = right.t_s;
  snapshot.arm_count = 2;
  snapshot.arm_position = {right.arm_position[0], left.arm_position[0]};
  snapshot.x_m = c * (left.y_m - right.y_m);
  snapshot.y_m = c * (left.y_m + right.y_m);
  snapshot.vx_mps = c * (left.vy_mps - right.vy_mps);
  snapshot.vy_mps = c * (left.vy_mps + right.vy_mps);
  return snapshot;
}

}  // namespace wiper::analytic
