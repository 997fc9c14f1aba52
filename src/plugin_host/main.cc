// wiper-plugin-host: the C plugin host (controllers/plugin_host.h). The wiper
// program starts it by fork and exec as
//
//     wiper-plugin-host --socket 3 --library PATH
//
// with the socket as its only descriptor besides stdio. It loads the library
// here, in a process that holds nothing else of the program's (no scenario,
// no true constants, no puck), and answers the program's requests over the
// socket in the protocol of controllers/plugin_host_protocol.h until QUIT or
// the end of the stream.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "plugin_host/serve.h"

namespace {

int usage(const char* program) {
  std::fprintf(stderr, "usage: %s --socket FD --library PLUGIN.so\n", program);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // The parent sends SIGUSR1 to a host that timed out, for a FAILED saying
  // where it was. A C host cannot know where a plugin's code blocks: it
  // ignores the signal and is killed.
  ::signal(SIGUSR1, SIG_IGN);
  int socket = -1;
  std::string library;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage(argv[0]);
    if (arg == "--socket") {
      char* end = nullptr;
      const long fd = std::strtol(argv[++i], &end, 10);
      if (!end || *end != '\0' || fd < 0 || fd > 1 << 20) return usage(argv[0]);
      socket = static_cast<int>(fd);
    } else if (arg == "--library") {
      library = argv[++i];
    } else {
      return usage(argv[0]);
    }
  }
  if (socket < 0 || library.empty()) return usage(argv[0]);
  return wiper::plugin_host::serve(socket, library);
}
