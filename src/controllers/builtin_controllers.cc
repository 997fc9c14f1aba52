#include "controllers/builtins.h"

namespace wiper::controllers {

void register_builtin_controllers(ControllerRegistry& registry) {
  register_sinusoidal(registry);
  register_deadbeat(registry);
  register_blind_mirror(registry);
  register_square_wedge_phase(registry);
  register_wiper_feedback(registry);
  register_wiper_mirror(registry);
}

}  // namespace wiper::controllers
