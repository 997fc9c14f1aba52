#include "core/units.h"

#include <cmath>

namespace wiper {

double table_gravity(double incline_rad, double g_mps2) { return g_mps2 * std::sin(incline_rad); }

}  // namespace wiper
