#include "analytic/wedge_model.h"

#include <cmath>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

double WedgeModel::alpha() const { return std::tan(theta_rad); }

void WedgeModel::validate() const {
  require_in_range("theta_deg", rad_to_deg(theta_rad), 0.0, 90.0, Bound::kOpen, Bound::kOpen,
                   "deg");
  require_in_range("e", restitution, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_positive("g", g_mps2, "m/s^2");
}

double wedge_energy(const WedgeModel& model, double Vr, double Vn, double R) {
  const double a2 = model.alpha() * model.alpha();
  return (0.5 * Vr * Vr + 0.5 * a2 * Vn * Vn + model.g_mps2 * R) / (1.0 + a2);  // (6.4)
}

}  // namespace wiper::analytic
