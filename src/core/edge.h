#pragma once
// The two arms (edges) of the wedge, and their index in arrays of arm data.
// Arm 0 is the right arm, or the paddle of the 1D ball; arm 1 is the left arm.

namespace wiper {

enum class Edge { kRight = 0, kLeft = 1 };
constexpr Edge other(Edge edge) { return edge == Edge::kRight ? Edge::kLeft : Edge::kRight; }
constexpr int index_of(Edge edge) { return static_cast<int>(edge); }
constexpr const char* to_string(Edge edge) { return edge == Edge::kRight ? "right" : "left"; }

}  // namespace wiper
