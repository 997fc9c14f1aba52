// Placeholder while this controller is written: registers nothing yet.
#include "controllers/builtins.h"

namespace wiper::controllers {
void register_deadbeat(ControllerRegistry&) {}
}  // namespace wiper::controllers
