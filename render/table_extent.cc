#include "render/table_extent.h"

#include <algorithm>
#include <cmath>

#include "render/scene_builder.h"

namespace wiper::render {

namespace {

// A growing bounding box of table-plane points, symmetric about x = 0.
struct Box {
  double x_max = 0, y_min = INFINITY, y_max = -INFINITY;
  bool empty() const { return y_min > y_max; }
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x_max = std::max(x_max, std::abs(x));
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  void add_disc(double x, double y, double r) {
    add(x - r, y - r);
    add(x + r, y + r);
  }
};

}  // namespace

TableExtent recorded_table(const RecordingGeometry& g) { return {g.table_width_m, g.table_length_m, g.table_origin_y_m}; }

TableExtent drawn_table(const Recording& recording) {
  const RecordingMeta& meta = recording.meta;
  const RecordingGeometry& g = meta.geometry;
  Box box;  // what moves
  const int arms = meta.plant == PlantShape::kBall ? 1 : 2;
  const double motor = meta.plant == PlantShape::kWiper ? 1.25 * g.arm_width_m : 0;
  const double r = drawn_puck_radius_m(g);
  for (const Frame& f : recording.frames) {
    for (int arm = 0; arm < arms; ++arm) {
      if (!std::isfinite(f.arm[arm])) continue;
      // The arm's four corners: its inner face and, the width behind it, its back.
      const ArmPlacement p = arm_placement(meta, arm, f.arm[arm]);
      for (const double along : {0.0, g.arm_length_m})
        for (const double behind : {0.0, g.arm_width_m}) {
          const Eigen::Vector2d corner = p.base + along * p.direction - behind * p.normal;
          box.add(corner.x(), corner.y());
        }
      box.add_disc(p.base.x(), p.base.y(), motor);
    }
    const Eigen::Vector2d c = drawn_puck_centre(meta, f.x_m, f.y_m);
    box.add_disc(c.x(), c.y(), r);
  }
  TableExtent drawn = recorded_table(g);
  if (box.empty()) return drawn;
  // The margin around what moves, then the recorded table inside it too.
  const double margin = kTableMargin * std::max(2 * box.x_max, box.y_max - box.y_min);
  const double x_max = std::max(box.x_max + margin, g.table_width_m / 2);
  const double y_min = std::min(box.y_min - margin, g.table_origin_y_m);
  const double y_max = std::max(box.y_max + margin, g.table_origin_y_m + g.table_length_m);
  drawn = {2 * x_max, y_max - y_min, y_min};
  // The cap, centred on the recorded table.
  if (g.table_width_m > 0) drawn.width_m = std::min(drawn.width_m, kTableMaxGrowth * g.table_width_m);
  if (g.table_length_m > 0 && drawn.length_m > kTableMaxGrowth * g.table_length_m) {
    drawn.length_m = kTableMaxGrowth * g.table_length_m;
    drawn.origin_y_m = g.table_origin_y_m + g.table_length_m / 2 - drawn.length_m / 2;
  }
  return drawn;
}

}  // namespace wiper::render
