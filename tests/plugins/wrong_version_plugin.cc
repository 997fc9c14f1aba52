// A plugin built for another ABI version: wiper must refuse it before calling it.
#include "wiper/controller_abi.h"

namespace {
const wiper_controller_plugin kTable = {WIPER_CONTROLLER_ABI_VERSION + 1, "future", nullptr,
                                        nullptr, nullptr, nullptr, nullptr};
}

extern "C" const wiper_controller_plugin* wiper_controller_plugin_entry(void) { return &kTable; }
