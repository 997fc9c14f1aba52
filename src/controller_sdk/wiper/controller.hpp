// The C++ adapter of the wiper controller SDK (installed as <wiper/controller.hpp>):
// a controller written as a class, exported as an ABI-2 plugin
// (<wiper/controller_abi.h>) by one macro.
//
//   #include <wiper/controller.hpp>
//
//   class Sinusoid {
//    public:
//     static constexpr const char* name = "sinusoid";
//     static constexpr unsigned plants = wiper::sdk::kWiper;   // optional; 0 or absent: any plant
//     static constexpr wiper::sdk::Parameter parameters[] = {  // optional
//         // name, unit, default, min, max, meaning
//         {"amplitude", "rad", 0.1, 0.0, 0.5, "amplitude of every arm's sinusoid"},
//     };
//     explicit Sinusoid(const wiper::sdk::Parameters& p) : amplitude_(p.get("amplitude")) {}
//     void reset(const wiper::sdk::PlantConstants& plant, double t0_s);
//     void on_impact(const wiper::sdk::Impact& impact);
//     wiper::sdk::Command on_tick(const wiper::sdk::Arms& arms);
//   };
//   WIPER_CONTROLLER_PLUGIN(Sinusoid)
//
// wiper validates the user's parameters against `parameters` before the
// constructor runs (same checks and messages as a built-in controller's), so
// the class receives numbers in range; a parameter with a NaN default is
// optional (Parameters::given). Whatever the constructor or a method throws is
// caught here and becomes the plugin's failure with the exception's message:
// a refusal at load, a controller fault during a run. Nothing unwinds
// through the C boundary.
#ifndef WIPER_CONTROLLER_HPP
#define WIPER_CONTROLLER_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "wiper/controller_abi.h"

namespace wiper::sdk {

// The C ABI's structs, under the adapter's names.
using Parameter = wiper_parameter_spec;      // name, unit, default, min, max, meaning
using PlantConstants = wiper_plant_constants;
using Impact = wiper_impact_event;
using Arms = wiper_arm_measurement;          // t_s, arm_count, position[2], velocity[2]
using Command = wiper_arm_command;           // position[2], velocity[2], acceleration[2]

// The plants, for a class's `plants` (combine with |).
inline constexpr unsigned kBall = WIPER_PLANT_BIT(WIPER_PLANT_BALL);
inline constexpr unsigned kSquareWedge = WIPER_PLANT_BIT(WIPER_PLANT_SQUARE_WEDGE);
inline constexpr unsigned kWiper = WIPER_PLANT_BIT(WIPER_PLANT_WIPER);

// The validated parameters, by the names the class declared.
class Parameters {
 public:
  Parameters(const Parameter* table, const double* values, int count)
      : table_(table), values_(values), count_(count) {}
  // The value of a declared parameter; throws std::invalid_argument for a name
  // the class did not declare (a typo in the class, reported at load).
  double get(const char* name) const {
    for (int i = 0; i < count_; ++i)
      if (std::strcmp(table_[i].name, name) == 0) return values_[i];
    throw std::invalid_argument(std::string("no parameter named ") + name + " in the controller's table");
  }
  // False for an optional parameter (NaN default) that the user did not give.
  bool given(const char* name) const { return !std::isnan(get(name)); }

 private:
  const Parameter* table_;
  const double* values_;
  int count_;
};

namespace detail {

template <typename T, typename = void>
struct HasParameters : std::false_type {};
template <typename T>
struct HasParameters<T, std::void_t<decltype(T::parameters)>> : std::true_type {};

template <typename T, typename = void>
struct HasPlants : std::false_type {};
template <typename T>
struct HasPlants<T, std::void_t<decltype(T::plants)>> : std::true_type {};

template <typename T>
constexpr int parameter_count() {
  if constexpr (HasParameters<T>::value)
    return static_cast<int>(sizeof(T::parameters) / sizeof(T::parameters[0]));
  else
    return 0;
}

template <typename T>
constexpr const Parameter* parameter_table() {
  if constexpr (HasParameters<T>::value)
    return T::parameters;
  else
    return nullptr;
}

template <typename T>
constexpr unsigned plants() {
  if constexpr (HasPlants<T>::value)
    return T::plants;
  else
    return 0u;
}

inline void write_error(const char* message, char* error, int error_size) {
  if (!error || error_size <= 0) return;
  const std::size_t size = static_cast<std::size_t>(error_size) - 1;
  const std::size_t length = std::min(std::strlen(message), size);
  std::memcpy(error, message, length);
  error[length] = '\0';
}

// Runs `body`; an exception becomes 1 with its message in `error`.
template <typename Body>
int guarded(char* error, int error_size, Body&& body) noexcept {
  try {
    std::forward<Body>(body)();
    return 0;
  } catch (const std::exception& e) {
    write_error(e.what(), error, error_size);
  } catch (...) {
    write_error("it threw something that is not a std::exception", error, error_size);
  }
  return 1;
}

template <typename T>
struct Exported {
  static_assert(std::is_constructible_v<T, const Parameters&>,
                "a wiper controller class needs a constructor taking const wiper::sdk::Parameters&");

  static void* create(const double* values, int count, char* error, int error_size) noexcept {
    T* instance = nullptr;
    const int status = guarded(error, error_size, [&] {
      if (count != parameter_count<T>()) throw std::invalid_argument("wrong number of parameter values");
      instance = new T(Parameters(parameter_table<T>(), values, count));
    });
    return status == 0 ? instance : nullptr;
  }
  static void destroy(void* instance) noexcept { delete static_cast<T*>(instance); }
  static int reset(void* instance, const PlantConstants* constants, double t0_s, char* error,
                   int error_size) noexcept {
    return guarded(error, error_size, [&] { static_cast<T*>(instance)->reset(*constants, t0_s); });
  }
  static int on_impact(void* instance, const Impact* impact, char* error, int error_size) noexcept {
    return guarded(error, error_size, [&] { static_cast<T*>(instance)->on_impact(*impact); });
  }
  static int on_tick(void* instance, const Arms* arms, Command* command, char* error, int error_size) noexcept {
    return guarded(error, error_size, [&] {
      const Command result = static_cast<T*>(instance)->on_tick(*arms);
      *command = result;
    });
  }

  static const wiper_controller_plugin_v2* table() noexcept {
    static const wiper_controller_plugin_v2 kTable = {
        WIPER_CONTROLLER_ABI_VERSION, static_cast<unsigned>(sizeof(wiper_controller_plugin_v2)), T::name,
        plants<T>(),                  parameter_count<T>(),                                      parameter_table<T>(),
        static_cast<unsigned>(sizeof(wiper_parameter_spec)),
        &create,                      &destroy,                                                  &reset,
        &on_impact,                   &on_tick};
    return &kTable;
  }
};

}  // namespace detail
}  // namespace wiper::sdk

// Exports `Class` as the library's controller (one per library).
#define WIPER_CONTROLLER_PLUGIN(Class)                                                     \
  extern "C" __attribute__((visibility("default"))) const wiper_controller_plugin_v2*      \
  wiper_controller_plugin_entry(void) {                                                    \
    return ::wiper::sdk::detail::Exported<Class>::table();                                 \
  }

#endif  // WIPER_CONTROLLER_HPP
