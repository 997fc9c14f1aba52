// Placeholder while this controller is written: registers nothing yet.
#include "controllers/builtins.h"

namespace wiper::controllers {
void register_wiper_mirror(ControllerRegistry&) {}
}  // namespace wiper::controllers
