#pragma once
// Pairs the plant's impact records (the object's state at each impact,
// Plant::impact_records) with the run's true impacts, for impacts.csv
// (docs/recording.md). The plants that know the object's state exactly keep a
// record per impact (physics, exact planar, exact ball and square wedge); the
// maps keep none, and their rows get nan.

#include <vector>

#include "plant/plant.h"

namespace wiper::runner {

// For each true impact, the record kept for it (the same instant and arm, in
// order), or nullptr when there is none: the two lists need not have the same
// length.
std::vector<const ImpactRecord*> records_by_impact(const std::vector<TrueImpact>& impacts,
                                                   const std::vector<ImpactRecord>& records);

}  // namespace wiper::runner
