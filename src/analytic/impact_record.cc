#include "analytic/plants.h"

namespace wiper::analytic {

ImpactRecord impact_record(const TrueImpact& truth, const Eigen::Vector2d& position,
                           const Eigen::Vector2d& velocity_before, const Eigen::Vector2d& velocity_after) {
  return {truth, {position, velocity_before, 0.0}, {position, velocity_after, 0.0}};
}

}  // namespace wiper::analytic
