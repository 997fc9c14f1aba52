#pragma once
// What each colour means (docs/rendering.md). Chosen so that a colour test can
// tell every object apart: only the puck is red-and-yellow, only the ghost is
// strongly blue, only the right arm green, only the left arm purple, and the
// table is grey (equal channels).

#include "render/image.h"

namespace wiper::render {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

// The 8-bit colour of a face lit head on (the table camera's top faces).
constexpr Rgb to_rgb(Rgba c) {
  const auto byte = [](float v) { return static_cast<std::uint8_t>(v * 255 + 0.5f); };
  return {byte(c.r), byte(c.g), byte(c.b)};
}
// `top` (its alpha ignored) blended with weight t over `under`.
constexpr Rgba over(Rgba top, Rgba under, float t) {
  return {top.r * t + under.r * (1 - t), top.g * t + under.g * (1 - t), top.b * t + under.b * (1 - t), 1};
}

namespace palette {
inline constexpr Rgba kBackground{0.11f, 0.12f, 0.14f, 1};
inline constexpr Rgba kTable{0.80f, 0.80f, 0.80f, 1};
inline constexpr Rgba kAirHole{0.33f, 0.33f, 0.33f, 1};
inline constexpr Rgba kPuck{0.86f, 0.13f, 0.10f, 1};      // the true puck
inline constexpr Rgba kPuckMark{0.98f, 0.84f, 0.10f, 1};  // its spin mark
inline constexpr Rgba kGhost{0.10f, 0.45f, 1.00f, 0.5f};  // the analytic prediction, translucent
inline constexpr Rgba kRightArm{0.13f, 0.58f, 0.24f, 1};  // arm 0
inline constexpr Rgba kLeftArm{0.58f, 0.20f, 0.74f, 1};   // arm 1
inline constexpr Rgba kFlash{1.0f, 1.0f, 1.0f, 1};        // an arm just hit: its colour fades from this
inline constexpr Rgba kPivot{0.08f, 0.08f, 0.08f, 1};
inline constexpr Rgba kMotor{0.26f, 0.27f, 0.30f, 1};  // also the table's legs (tilt view)
inline constexpr Rgba kFloor{0.20f, 0.21f, 0.23f, 1};  // under the table (tilt view)
// How much of the flash colour an arm takes at an impact.
inline constexpr float kFlashMix = 0.85f;

// The overlay band (overlay.h).
inline constexpr Rgb kBand{24, 26, 30};
inline constexpr Rgb kText{235, 235, 235};
inline constexpr Rgb kAxis{110, 112, 118};
inline constexpr Rgb kGrid{48, 50, 56};
inline constexpr Rgb kFlightDot{230, 60, 50};        // a measured flight
inline constexpr Rgb kReferenceTick{245, 245, 245};  // a reference flight
inline constexpr Rgb kNow{250, 210, 40};             // the current impact
}  // namespace palette

}  // namespace wiper::render
