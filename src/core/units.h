#pragma once
// Units and physical constants. Inside the project every angle is in radians and
// every quantity in SI; degrees appear only at the boundaries (command line,
// scenario files, reports), always with the unit in the name.

#include <numbers>

namespace wiper {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kStandardGravity_mps2 = 9.81;
// The thesis's experiments tilt the table 15 degrees (Chapter 5).
inline constexpr double kDefaultIncline_deg = 15.0;

constexpr double deg_to_rad(double degrees) { return degrees * kPi / 180.0; }
constexpr double rad_to_deg(double radians) { return radians * 180.0 / kPi; }

// The gravity that acts in the plane of a table tilted by `incline_rad`: every
// planar model works with this effective g (theory notes, "Units and the table").
double table_gravity(double incline_rad, double g_mps2 = kStandardGravity_mps2);

}  // namespace wiper
