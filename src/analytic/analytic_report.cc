#include "analytic/analytic_report.h"

namespace wiper::analytic {

void AnalyticReport::add_quantity(const std::string& name, double value, const std::string& unit,
                                  const std::string& equation) {
  quantities.push_back({name, value, unit, equation});
}

}  // namespace wiper::analytic
