#pragma once
// Registration of each built-in controller, one function per file; called by
// register_builtin_controllers (builtin_controllers.cc).

#include "controllers/registry.h"

namespace wiper::controllers {

void register_sinusoidal(ControllerRegistry& registry);        // sinusoidal.cc: (3.7), (6.62)
void register_deadbeat(ControllerRegistry& registry);          // deadbeat.cc: (4.13)-(4.15), (4.25)-(4.26)
void register_blind_mirror(ControllerRegistry& registry);      // blind_mirror.cc: (4.16)
void register_square_wedge_phase(ControllerRegistry& registry);// square_wedge_phase.cc: Section 7.2
void register_wiper_feedback(ControllerRegistry& registry);    // wiper_feedback.cc: (7.3)-(7.8)
void register_wiper_mirror(ControllerRegistry& registry);      // wiper_mirror.cc: docs/wiper-mirror-law.md

}  // namespace wiper::controllers
