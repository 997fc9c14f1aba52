#pragma once
// The printed name of each value of an enum whose values count from 0 in
// order: one table of names in the enum's order, checked against its last
// enumerator at compile time, so that a value added without a name (or a name
// left over) does not compile.
//
//   const char* to_string(PlantKind kind) {
//     return enum_name<PlantKind::kWiper>(kind, {"ball", "square-wedge", "wiper"});
//   }

#include <cstddef>

namespace wiper {

template <auto kLast, std::size_t N>
constexpr const char* enum_name(decltype(kLast) value, const char* const (&names)[N]) {
  static_assert(static_cast<std::size_t>(kLast) + 1 == N, "one name per enumerator, in order");
  const auto index = static_cast<std::size_t>(value);
  return index < N ? names[index] : "?";
}

}  // namespace wiper
