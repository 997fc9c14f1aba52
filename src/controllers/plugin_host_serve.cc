// The plugin host's child side (plugin_host_protocol.h): the plugin loaded in
// this process, each request answered in turn. Whatever the plugin throws
// becomes a kFailed reply; a crash or a hang is the parent's to see.

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>

#include "controllers/plugin_controller.h"
#include "controllers/plugin_host_protocol.h"
#include "core/parameter_error.h"

namespace wiper::controllers::host {

const char* to_string(Call call) {
  switch (call) {
    case Call::kReset: return "reset";
    case Call::kImpact: return "on_impact";
    case Call::kTick: return "on_tick";
    case Call::kQuit: return "quit";
  }
  return "?";
}

void copy_text(const std::string& text, char* field, std::size_t size) {
  const std::size_t length = std::min(text.size(), size - 1);
  std::memcpy(field, text.data(), length);
  field[length] = '\0';
}

namespace {

constexpr const char* kNotAnException = "it threw something that is not a std::exception";

// A call or a load that failed: its status and message in the reply.
template <typename Message>
void set_failed(Message& reply, const char* message) {
  reply.status = Status::kFailed;
  copy_text(message, reply.message, sizeof reply.message);
}

Reply answer(Controller& controller, const Request& request) {
  Reply reply;
  try {
    switch (request.call) {
      case Call::kReset: controller.reset(request.constants, request.t0_s); break;
      case Call::kImpact: controller.on_impact(request.event); break;
      case Call::kTick: reply.command = controller.on_tick(request.arms); break;
      case Call::kQuit: break;
    }
  } catch (const std::exception& error) {
    set_failed(reply, error.what());
  } catch (...) {
    set_failed(reply, kNotAnException);
  }
  return reply;
}

}  // namespace

void serve(int socket, const std::string& library_path, const std::map<std::string, std::string>& parameters) {
  std::unique_ptr<Controller> controller;
  LoadReply loaded;
  try {
    controller = load_plugin_controller(library_path, parameters);
  } catch (const ParameterError& error) {
    loaded.status = Status::kFailed;
    copy_text(error.name(), loaded.name, sizeof loaded.name);
    copy_text(error.value(), loaded.value, sizeof loaded.value);
    copy_text(error.allowed(), loaded.allowed, sizeof loaded.allowed);
    copy_text(error.what(), loaded.message, sizeof loaded.message);
  } catch (const std::exception& error) {
    set_failed(loaded, error.what());
  } catch (...) {
    set_failed(loaded, kNotAnException);
  }
  if (!send_all(socket, &loaded, sizeof loaded) || !controller) ::_exit(0);
  Request request;
  while (receive_all(socket, &request, sizeof request) && request.call != Call::kQuit) {
    const Reply reply = answer(*controller, request);
    if (!send_all(socket, &reply, sizeof reply)) break;
  }
  controller.reset();
  // _exit: the parent's atexit handlers and static objects belong to the parent.
  ::_exit(0);
}

}  // namespace wiper::controllers::host
