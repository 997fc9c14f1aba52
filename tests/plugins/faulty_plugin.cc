// A controller plugin that misbehaves on purpose, for the fault tests
// (tests/faults/): it holds the arms at rest until call number `at` of the
// chosen entry point, and then does what `fault` says there.
//
//   parameters  fault   none | throw | nan | fail | block | crash (default none)
//               during  create | reset | impact | tick (default tick)
//               at      which call of `during` misbehaves, from 1 (default 1);
//                       ticks and impacts are counted from the last reset
//
// throw: a C++ exception out of a C function (what a careless plugin does);
// nan: a command of NaNs; fail: on_tick returns nonzero; block: never
// returns; crash: writes through a null pointer (SIGSEGV).

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "wiper/controller_abi.h"

namespace {

enum class Fault { kNone, kThrow, kNan, kFail, kBlock, kCrash };
enum class Entry { kCreate, kReset, kImpact, kTick };

struct Faulty {
  Fault fault = Fault::kNone;
  Entry during = Entry::kTick;
  long at = 1;
  long calls[4] = {0, 0, 0, 0};
  int arm_count = 2;
};

// Does the fault now, for the kinds that do not need a return value; true
// when the caller should return its own kind of failure (nan, fail).
bool misbehave(Faulty& f, Entry entry) {
  if (f.during != entry || ++f.calls[static_cast<int>(entry)] != f.at) return false;
  switch (f.fault) {
    case Fault::kNone: return false;
    case Fault::kThrow: throw std::runtime_error("faulty plugin: thrown as asked");
    case Fault::kBlock:
      for (;;) ::pause();  // until a signal ends the process
    case Fault::kCrash: {
      volatile int* nowhere = nullptr;
      *nowhere = 1;
      return true;
    }
    case Fault::kNan:
    case Fault::kFail: return true;
  }
  return false;
}

bool parse(const wiper_parameter& p, Faulty& f) {
  const std::string value = p.value;
  if (std::strcmp(p.name, "fault") == 0) {
    const char* names[] = {"none", "throw", "nan", "fail", "block", "crash"};
    for (int i = 0; i < 6; ++i)
      if (value == names[i]) {
        f.fault = static_cast<Fault>(i);
        return true;
      }
  } else if (std::strcmp(p.name, "during") == 0) {
    const char* names[] = {"create", "reset", "impact", "tick"};
    for (int i = 0; i < 4; ++i)
      if (value == names[i]) {
        f.during = static_cast<Entry>(i);
        return true;
      }
  } else if (std::strcmp(p.name, "at") == 0) {
    char* end = nullptr;
    f.at = std::strtol(p.value, &end, 10);
    return end && *end == '\0' && f.at >= 1;
  }
  return false;
}

void* create(const wiper_parameter* parameters, int count, char* error, int error_size) {
  Faulty f;
  for (int i = 0; i < count; ++i)
    if (!parse(parameters[i], f)) {
      std::snprintf(error, static_cast<size_t>(error_size), "invalid %s = %s", parameters[i].name,
                    parameters[i].value);
      return nullptr;
    }
  if (misbehave(f, Entry::kCreate)) {
    std::snprintf(error, static_cast<size_t>(error_size), "faulty plugin: refused as asked");
    return nullptr;
  }
  return new (std::nothrow) Faulty(f);
}

void destroy(void* instance) { delete static_cast<Faulty*>(instance); }

void reset(void* instance, const wiper_plant_constants* constants, double) {
  Faulty& f = *static_cast<Faulty*>(instance);
  f.arm_count = constants->arm_count;
  f.calls[static_cast<int>(Entry::kImpact)] = f.calls[static_cast<int>(Entry::kTick)] = 0;
  misbehave(f, Entry::kReset);
}

void on_impact(void* instance, const wiper_impact_event*) { misbehave(*static_cast<Faulty*>(instance), Entry::kImpact); }

int on_tick(void* instance, const wiper_arm_measurement*, wiper_arm_command* command) {
  Faulty& f = *static_cast<Faulty*>(instance);
  const bool faulty = misbehave(f, Entry::kTick);
  if (faulty && f.fault == Fault::kFail) return 1;
  const double value = faulty ? std::nan("") : 0.0;
  for (int i = 0; i < 2; ++i) command->position[i] = command->velocity[i] = command->acceleration[i] = value;
  return 0;
}

const wiper_controller_plugin kTable = {WIPER_CONTROLLER_ABI_VERSION_1, "faulty", create, destroy, reset, on_impact,
                                        on_tick};

}  // namespace

extern "C" const wiper_controller_plugin* wiper_controller_plugin_entry(void) { return &kTable; }
