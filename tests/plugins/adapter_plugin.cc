// A controller written with the C++ adapter (wiper/controller.hpp), as a user
// would: the open-loop sinusoid s(t) = A sin(omega t) on every arm, for the
// wedges only (so that the ball is refused), and a `fault` parameter that
// makes a method throw, to show that an exception becomes the plugin's failure
// with its message instead of crossing the C boundary.
//
//   fault  0 none; 1 the constructor throws; 2 reset throws; 3 on_impact
//          throws; 4 on_tick throws at tick `at` (counted from the reset)

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "wiper/controller.hpp"

class AdapterSinusoid {
 public:
  static constexpr const char* name = "adapter-sinusoid";
  static constexpr unsigned plants = wiper::sdk::kSquareWedge | wiper::sdk::kWiper;
  static constexpr wiper::sdk::Parameter parameters[] = {
      {"amplitude", "rad", 0.01, 0.0, 1.0, "amplitude A of every arm's sinusoid"},
      {"omega_radps", "rad/s", 30.0, 0.1, 1000.0, "angular frequency omega"},
      {"phase_rad", "rad", std::numeric_limits<double>::quiet_NaN(), -10.0, 10.0, "optional phase (0 if not given)"},
      {"fault", "", 0.0, 0.0, 4.0, "which method throws (0 none)"},
      {"at", "", 1.0, 1.0, 1e6, "the tick at which on_tick throws (fault 4)"},
  };

  explicit AdapterSinusoid(const wiper::sdk::Parameters& p)
      : amplitude_(p.get("amplitude")),
        omega_(p.get("omega_radps")),
        phase_(p.given("phase_rad") ? p.get("phase_rad") : 0.0),
        fault_(static_cast<int>(p.get("fault"))),
        at_(static_cast<long>(p.get("at"))) {
    if (fault_ == 1) throw std::invalid_argument("adapter plugin: refused in its constructor as asked");
  }

  void reset(const wiper::sdk::PlantConstants& plant, double) {
    if (fault_ == 2) throw std::runtime_error("adapter plugin: thrown in reset as asked");
    arm_count_ = plant.arm_count;
    ticks_ = 0;
  }
  void on_impact(const wiper::sdk::Impact& impact) {
    if (fault_ == 3) throw std::runtime_error("adapter plugin: thrown in on_impact at t = " + std::to_string(impact.t_s));
  }
  wiper::sdk::Command on_tick(const wiper::sdk::Arms& arms) {
    if (fault_ == 4 && ++ticks_ == at_) throw std::runtime_error("adapter plugin: thrown in on_tick as asked");
    wiper::sdk::Command command{};
    const double angle = omega_ * arms.t_s + phase_;
    for (int i = 0; i < arm_count_ && i < 2; ++i) {
      command.position[i] = amplitude_ * std::sin(angle);
      command.velocity[i] = amplitude_ * omega_ * std::cos(angle);
      command.acceleration[i] = -amplitude_ * omega_ * omega_ * std::sin(angle);
    }
    return command;
  }

 private:
  double amplitude_, omega_, phase_;
  int fault_;
  long at_;
  int arm_count_ = 2;
  long ticks_ = 0;
};

WIPER_CONTROLLER_PLUGIN(AdapterSinusoid)
