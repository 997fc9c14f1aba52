// A plugin host that misbehaves on purpose, for tests/controllers/plugin_host_test.cc:
// it speaks the protocol (controllers/plugin_host_protocol.h) like any host
// until the first TICK, which it answers as `--mode` says:
//
//   well       a command of zeros (a host that works)
//   usr1       blocks; on SIGUSR1 answers FAILED saying where it was (what
//              the Python host does), then blocks on
//   unknown    a frame of type 99          oversize  a header announcing 2 MiB
//   short      a COMMAND of 8 bytes        exit      exits with status 3
//
// and `--mode describe-garbage` sends a DESCRIBE that does not parse.
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "controllers/plugin_host_protocol.h"

namespace host = wiper::controllers::host;
using host::FrameType;

namespace {

volatile sig_atomic_t asked_where = 0;
void on_usr1(int) { asked_where = 1; }

[[noreturn]] void block_until_asked(int socket) {
  for (;;) {
    ::pause();
    if (asked_where) {
      host::send_frame(socket, FrameType::kFailed, host::encode_failed("fake.py:7 in on_tick: blocked as asked"));
      asked_where = 0;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int socket = -1;
  std::string mode;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--socket") == 0) socket = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--mode") == 0) mode = argv[i + 1];
  }
  ::signal(SIGUSR1, on_usr1);
  if (mode == "describe-garbage") {
    host::send_frame(socket, FrameType::kDescribe, "garbage");
    return 0;
  }
  wiper::controllers::PluginDescription description;
  description.name = "fake";
  description.abi_version = 2;
  host::send_frame(socket, FrameType::kDescribe, host::encode_describe(description));
  host::Frame request;
  while (host::receive_frame(socket, request) == host::Received::kWhole && request.type != FrameType::kQuit) {
    if (request.type != FrameType::kTick) {
      host::send_frame(socket, FrameType::kOk);
      continue;
    }
    if (mode == "well") host::send_frame(socket, FrameType::kCommand, host::encode_command({}));
    if (mode == "usr1") block_until_asked(socket);
    if (mode == "unknown") host::send_frame(socket, static_cast<FrameType>(99));
    if (mode == "oversize") {
      const unsigned char header[8] = {33, 0, 0, 0, 0, 0, 0x20, 0};
      if (::write(socket, header, sizeof header) != sizeof header) return 1;
    }
    if (mode == "short") host::send_frame(socket, FrameType::kCommand, std::string(8, '\0'));
    if (mode == "exit") return 3;
  }
  return 0;
}
