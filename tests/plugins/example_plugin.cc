// An example external controller: the open-loop sinusoid s(t) = A sin(omega t)
// on every arm, built as a shared library against the C ABI of wiper/controller_abi.h.
// It counts the impacts it is told of, to show that events arrive.
//
//   parameters  amplitude (default 0.01, in (0, 1]), omega_radps (default 30, in (0, 1000])

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "wiper/controller_abi.h"

namespace {

struct Sinusoid {
  double amplitude = 0.01, omega = 30.0;
  int arm_count = 1;
  long impacts = 0;
};

bool parse(const wiper_parameter& p, double lo, double hi, double& out, char* error, int size) {
  char* end = nullptr;
  const double value = std::strtod(p.value, &end);
  if (!end || *end != '\0' || !(value > lo && value <= hi)) {
    std::snprintf(error, static_cast<size_t>(size), "invalid %s = %s: allowed (%g, %g]", p.name,
                  p.value, lo, hi);
    return false;
  }
  out = value;
  return true;
}

void* create(const wiper_parameter* parameters, int count, char* error, int error_size) {
  Sinusoid s;
  for (int i = 0; i < count; ++i) {
    const wiper_parameter& p = parameters[i];
    bool ok = false;
    if (std::strcmp(p.name, "amplitude") == 0) ok = parse(p, 0.0, 1.0, s.amplitude, error, error_size);
    else if (std::strcmp(p.name, "omega_radps") == 0) ok = parse(p, 0.0, 1000.0, s.omega, error, error_size);
    else std::snprintf(error, static_cast<size_t>(error_size), "unknown parameter %s", p.name);
    if (!ok) return nullptr;
  }
  return new (std::nothrow) Sinusoid(s);
}

void destroy(void* instance) { delete static_cast<Sinusoid*>(instance); }

void reset(void* instance, const wiper_plant_constants* constants, double) {
  static_cast<Sinusoid*>(instance)->arm_count = constants->arm_count;
}

void on_impact(void* instance, const wiper_impact_event*) { ++static_cast<Sinusoid*>(instance)->impacts; }

int on_tick(void* instance, const wiper_arm_measurement* arms, wiper_arm_command* command) {
  const Sinusoid& s = *static_cast<Sinusoid*>(instance);
  const double phase = s.omega * arms->t_s;
  for (int i = 0; i < s.arm_count && i < 2; ++i) {
    command->position[i] = s.amplitude * std::sin(phase);
    command->velocity[i] = s.amplitude * s.omega * std::cos(phase);
    command->acceleration[i] = -s.amplitude * s.omega * s.omega * std::sin(phase);
  }
  return 0;
}

const wiper_controller_plugin kTable = {WIPER_CONTROLLER_ABI_VERSION_1, "example-sinusoid", create,
                                        destroy, reset, on_impact, on_tick};

}  // namespace

extern "C" const wiper_controller_plugin* wiper_controller_plugin_entry(void) { return &kTable; }
