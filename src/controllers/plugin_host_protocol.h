#pragma once
// The plugin host's messages (plugin_host.h): fixed-size records of plain
// data, sent whole over a stream socket between a process and its own fork,
// so both ends share one layout. One request, one reply, in turn.

#include <cstdint>
#include <map>
#include <string>
#include <type_traits>

#include "core/control_types.h"

namespace wiper::controllers::host {

enum class Call : std::uint32_t { kReset = 1, kImpact = 2, kTick = 3, kQuit = 4 };
const char* to_string(Call call);

struct Request {
  Call call = Call::kQuit;
  PlantConstants constants{};  // kReset
  double t0_s = 0;             // kReset
  ImpactEvent event{};         // kImpact
  ArmMeasurement arms{};       // kTick
};

enum class Status : std::uint32_t { kOk = 0, kFailed = 1 };

struct Reply {
  Status status = Status::kOk;
  ArmCommand command{};        // kTick
  char message[512] = {0};     // kFailed: what went wrong, NUL-terminated
};

// The first record from the child: the plugin loaded, or the loader's
// refusal (a ParameterError's fields and message, so the parent can raise the
// same error).
struct LoadReply {
  Status status = Status::kOk;
  char name[256] = {0}, value[1024] = {0}, allowed[512] = {0}, message[2048] = {0};
};

// Copies `text` into a NUL-terminated field, cut to fit.
void copy_text(const std::string& text, char* field, std::size_t size);

static_assert(std::is_trivially_copyable_v<Request> && std::is_trivially_copyable_v<Reply> &&
                  std::is_trivially_copyable_v<LoadReply>,
              "records cross the socket as bytes");

// Whole records over a socket. send_all returns false when the peer is gone
// (no SIGPIPE); receive_all returns false at end of stream or on error.
bool send_all(int socket, const void* data, std::size_t size);
bool receive_all(int socket, void* data, std::size_t size);

// The child's side: loads the plugin in this process (load_plugin_controller),
// sends the LoadReply, then serves requests on `socket` until kQuit or the
// end of the stream, and exits.
[[noreturn]] void serve(int socket, const std::string& library_path,
                        const std::map<std::string, std::string>& parameters);

}  // namespace wiper::controllers::host
