#include "runner/impact_pairing.h"

namespace wiper::runner {

std::vector<const ImpactRecord*> records_by_impact(const std::vector<TrueImpact>& impacts,
                                                   const std::vector<ImpactRecord>& records) {
  std::vector<const ImpactRecord*> out;
  out.reserve(impacts.size());
  std::vector<bool> taken(records.size(), false);
  std::size_t next = 0;
  for (const TrueImpact& impact : impacts) {
    // Both lists are in time order: records no true impact has are passed over,
    // and impacts at one instant (both arms at once) pair by arm.
    while (next < records.size() && records[next].truth.t_s < impact.t_s) ++next;
    const ImpactRecord* found = nullptr;
    for (std::size_t j = next; j < records.size() && records[j].truth.t_s == impact.t_s; ++j) {
      if (taken[j] || records[j].truth.arm != impact.arm) continue;
      taken[j] = true;
      found = &records[j];
      break;
    }
    out.push_back(found);
  }
  return out;
}

}  // namespace wiper::runner
