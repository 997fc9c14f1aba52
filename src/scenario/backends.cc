#include "scenario/backends.h"

namespace wiper::scenario {

const std::vector<BackendEntry>& plant_backends() {
  static const std::vector<BackendEntry> table = {
      {PlantKind::kWiper, Backend::kPhysics, true},
      {PlantKind::kWiper, Backend::kExactPlanar, true},
      {PlantKind::kWiper, Backend::kMap, true},
      {PlantKind::kSquareWedge, Backend::kPhysics, true},
      {PlantKind::kSquareWedge, Backend::kExact, true},
      {PlantKind::kSquareWedge, Backend::kMap, false},
      {PlantKind::kBall, Backend::kPhysics, true},
      {PlantKind::kBall, Backend::kExact, true},
      {PlantKind::kBall, Backend::kMap, true},
  };
  return table;
}

const BackendEntry* find_backend(PlantKind kind, Backend backend) {
  for (const BackendEntry& entry : plant_backends())
    if (entry.kind == kind && entry.backend == backend) return &entry;
  return nullptr;
}

std::string runnable_backends_text() {
  std::string text;
  for (PlantKind kind : {PlantKind::kWiper, PlantKind::kSquareWedge, PlantKind::kBall}) {
    std::vector<std::string> names;
    for (const BackendEntry& entry : plant_backends())
      if (entry.kind == kind && entry.runs) names.push_back(to_string(entry.backend));
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
      list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    text += (text.empty() ? "" : ", ") + list + " (" + to_string(kind) + ")";
  }
  return text;
}

}  // namespace wiper::scenario
