// ABI-2 plugins whose tables are malformed, one per WIPER_MALFORMATION (the
// build makes one library of each): wiper must refuse each, naming the entry.
//
//   1 an empty parameter name       2 a name declared twice
//   3 min > max                     4 a default outside its range
//   5 a NULL unit                   6 parameter entries of another size
//   7 a NULL function               8 a table smaller than version 2's

#include <cstddef>

#include "wiper/controller_abi.h"

#ifndef WIPER_MALFORMATION
#error "build with -DWIPER_MALFORMATION=N"
#endif

namespace {

constexpr int kCase = WIPER_MALFORMATION;

const wiper_parameter_spec kParameters[] = {
    {"gain", "", 1.0, 0.0, 2.0, "a gain"},
    {kCase == 1 ? "" : kCase == 2 ? "gain" : "offset", kCase == 5 ? nullptr : "m", kCase == 4 ? 3.0 : 0.5,
     kCase == 3 ? 1.0 : 0.0, kCase == 3 ? 0.5 : 1.0, "an offset"},
};

void* create(const double*, int, char*, int) { return nullptr; }
void destroy(void*) {}
int reset(void*, const wiper_plant_constants*, double, char*, int) { return 0; }
int on_impact(void*, const wiper_impact_event*, char*, int) { return 0; }
int on_tick(void*, const wiper_arm_measurement*, wiper_arm_command*, char*, int) { return 0; }

const wiper_controller_plugin_v2 kTable = {
    WIPER_CONTROLLER_ABI_VERSION,
    kCase == 8 ? static_cast<unsigned>(offsetof(wiper_controller_plugin_v2, on_tick)) : sizeof(wiper_controller_plugin_v2),
    "malformed",
    0,
    2,
    kParameters,
    kCase == 6 ? static_cast<unsigned>(sizeof(wiper_parameter_spec) + 8) : sizeof(wiper_parameter_spec),
    create,
    destroy,
    kCase == 7 ? nullptr : reset,
    on_impact,
    on_tick};

}  // namespace

extern "C" const wiper_controller_plugin_v2* wiper_controller_plugin_entry(void) { return &kTable; }
