#pragma once
// The C plugin host's loop (main.cc): the library loaded, described (or its
// refusal sent), then each request answered in turn.

#include <string>

namespace wiper::plugin_host {

// Returns the process's exit status: 0 after QUIT or the end of the stream,
// 2 when the program broke the protocol.
int serve(int socket, const std::string& library_path);

}  // namespace wiper::plugin_host
