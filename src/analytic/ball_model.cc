#include "analytic/ball_model.h"

#include "core/parameter_error.h"

namespace wiper::analytic {

void BallModel::validate() const {
  require_in_range("e", restitution, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_positive("g", g_mps2, "m/s^2");
}

const char* to_string(BallEvent event) {
  switch (event) {
    case BallEvent::kImpact: return "impact";
    case BallEvent::kGrazing: return "grazing";
    case BallEvent::kSticking: return "sticking";
    case BallEvent::kNoImpact: return "no-impact";
  }
  return "?";
}

bool BallRun::completed(int impacts) const {
  if (impacts <= 0) return steps.empty();
  return static_cast<int>(steps.size()) == impacts && steps.back().event == BallEvent::kImpact;
}

}  // namespace wiper::analytic
