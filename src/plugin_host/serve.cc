// Whatever the plugin throws becomes a FAILED reply with its message; a crash
// or a hang is the parent's to see and report.
#include "plugin_host/serve.h"

#include <cstdio>
#include <exception>
#include <memory>

#include "controllers/plugin_host_protocol.h"
#include "controllers/plugin_library.h"
#include "core/parameter_error.h"

namespace wiper::plugin_host {

namespace {

using controllers::Controller;
using controllers::PluginCallFailure;
using controllers::PluginLibrary;
using controllers::host::FrameType;
namespace host = controllers::host;

constexpr const char* kNotAnException = "it threw something that is not a std::exception";

host::Refusal refusal_of(const ParameterError& error) {
  return {error.name(), error.value(), error.allowed(), error.what()};
}

// The reply to one request, from the instance (which CREATE makes).
struct Reply {
  FrameType type = FrameType::kOk;
  std::string payload;
};

Reply failed(const std::string& message) { return {FrameType::kFailed, host::encode_failed(message)}; }

Reply create(PluginLibrary& library, std::unique_ptr<Controller>& controller, const std::string& payload) {
  if (controller) return failed("create: the controller exists already");
  try {
    controller = library.create(host::decode_create(payload));
    return {};
  } catch (const ParameterError& error) {
    return {FrameType::kRefused, host::encode_refused(refusal_of(error))};
  }
}

Reply call(Controller& controller, const host::Frame& request) {
  switch (request.type) {
    case FrameType::kReset: {
      PlantConstants constants;
      double t0_s = 0;
      host::decode_reset(request.payload, constants, t0_s);
      controller.reset(constants, t0_s);
      return {};
    }
    case FrameType::kImpact: controller.on_impact(host::decode_impact(request.payload)); return {};
    case FrameType::kTick:
      return {FrameType::kCommand, host::encode_command(controller.on_tick(host::decode_tick(request.payload)))};
    default: throw host::ProtocolError("unexpected request " + host::to_string(request.type));
  }
}

Reply answer(PluginLibrary& library, std::unique_ptr<Controller>& controller, const host::Frame& request) {
  try {
    if (request.type == FrameType::kCreate) return create(library, controller, request.payload);
    if (!controller) return failed(host::to_string(request.type) + " before create");
    return call(*controller, request);
  } catch (const host::ProtocolError&) {
    throw;
  } catch (const PluginCallFailure& failure) {
    return failed(failure.reason());
  } catch (const std::exception& error) {
    return failed(error.what());
  } catch (...) {
    return failed(kNotAnException);
  }
}

}  // namespace

int serve(int socket, const std::string& library_path) {
  std::shared_ptr<PluginLibrary> library;
  try {
    library = PluginLibrary::open(library_path);
  } catch (const ParameterError& error) {
    host::send_frame(socket, FrameType::kRefused, host::encode_refused(refusal_of(error)));
    return 0;
  } catch (const std::exception& error) {
    host::send_frame(socket, FrameType::kRefused, host::encode_refused({"", "", "", error.what()}));
    return 0;
  }
  if (!host::send_frame(socket, FrameType::kDescribe, host::encode_describe(library->description()))) return 0;
  std::unique_ptr<Controller> controller;
  try {
    host::Frame request;
    while (host::receive_frame(socket, request) == host::Received::kWhole && request.type != FrameType::kQuit) {
      const Reply reply = answer(*library, controller, request);
      if (!host::send_frame(socket, reply.type, reply.payload)) break;
    }
  } catch (const host::ProtocolError& error) {
    std::fprintf(stderr, "wiper-plugin-host: %s\n", error.what());
    return 2;
  }
  controller.reset();
  return 0;
}

}  // namespace wiper::plugin_host
