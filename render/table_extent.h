#pragma once
// The table as drawn. The recorded table (recording.json's geometry) is the
// plant's, and may be smaller than the machine around it: long arms reach past
// its edges and high flights past its top. The drawn table is the smallest
// rectangle, centred on x = 0 like the recorded one, that holds the recorded
// table, both arms at every recorded position (their motors included) and the
// puck at every recorded frame, these grown by a margin of kTableMargin of
// their larger side on every edge. (The thesis gives no size for the Wiper's table: only
// its 15 deg incline, impacts about 0.7 m from the pivots and motors about
// 10 cm apart; so the drawing is sized by what the recording shows.) A puck
// that escapes far (a lost run) cannot shrink the picture to nothing: each
// side grows to at most kTableMaxGrowth times the recorded table's.

#include "render/recording.h"

namespace wiper::render {

inline constexpr double kTableMargin = 0.05;
inline constexpr double kTableMaxGrowth = 4;

struct TableExtent {
  double width_m = 0;     // along x, centred on x = 0
  double length_m = 0;    // along y
  double origin_y_m = 0;  // the low edge's y
};

// The recorded table itself.
TableExtent recorded_table(const RecordingGeometry& geometry);
// The table as drawn, from the whole recording.
TableExtent drawn_table(const Recording& recording);

}  // namespace wiper::render
