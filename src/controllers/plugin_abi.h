#pragma once
// The plugins' C ABI lives with the installed SDK headers
// (src/controller_sdk/wiper/controller_abi.h); this name stays for the
// program's own sources.
#include "wiper/controller_abi.h"
