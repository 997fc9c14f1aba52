// Placeholder while this controller is written: registers nothing yet.
#include "controllers/builtins.h"

namespace wiper::controllers {
void register_square_wedge_phase(ControllerRegistry&) {}
}  // namespace wiper::controllers
