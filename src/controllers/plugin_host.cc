#include "controllers/plugin_host.h"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "controllers/plugin_host_process.h"
#include "controllers/plugin_host_protocol.h"
#include "core/installed_files.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

void PluginHostOptions::validate() const {
  require_in_range("plugin_host.call_timeout_s", call_timeout_s, 0, 3600, Bound::kOpen, Bound::kClosed, "s");
  require_in_range("plugin_host.load_timeout_s", load_timeout_s, 0, 3600, Bound::kOpen, Bound::kClosed, "s");
}

namespace {

namespace fs = std::filesystem;
using host::Frame;
using host::FrameType;
using host::Received;
using Clock = std::chrono::steady_clock;

constexpr double kAnswerGrace_s = 0.5;  // after SIGUSR1, for a FAILED saying where the host was

host::Deadline after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// What a timed-out host says in its grace, if anything: a FAILED's message.
std::optional<std::string> last_words(HostProcess& process) {
  process.signal(SIGUSR1);
  const auto deadline = after(kAnswerGrace_s);
  try {
    Frame frame;
    while (host::receive_frame(process.socket(), frame, deadline) == Received::kWhole)
      if (frame.type == FrameType::kFailed) return host::decode_failed(frame.payload);
  } catch (const host::ProtocolError&) {
  }
  return std::nullopt;
}

// The names in messages: "plugin /path/lib.so".
struct Subject {
  std::string kind, file;
  std::string text() const { return kind + " " + file; }
  std::string key() const { return "controller." + kind; }
};

Subject subject_of(const PluginHostOptions& options, const std::vector<std::string>& argv) {
  return {options.kind, options.file.empty() && !argv.empty() ? argv.back() : options.file};
}

[[noreturn]] void refuse(const Subject& subject, const std::string& reason) {
  throw ParameterError(subject.key(), subject.file, "a controller that loads in its plugin host", reason);
}

// The refusal as the host raised it, with the same message.
[[noreturn]] void rethrow(const host::Refusal& refusal, const Subject& subject) {
  if (refusal.name.empty()) refuse(subject, refusal.message);
  const std::string plain = ParameterError(refusal.name, refusal.value, refusal.allowed).what();
  const std::string& message = refusal.message;
  std::string reason;
  if (message.size() > plain.size() + 3 && message.compare(0, plain.size() + 2, plain + " (") == 0)
    reason = message.substr(plain.size() + 2, message.size() - plain.size() - 3);
  throw ParameterError(refusal.name, refusal.value, refusal.allowed, reason);
}

// A host that has sent its description and waits for CREATE.
struct DescribedHost {
  std::unique_ptr<HostProcess> process;
  PluginDescription description;
};

// The host's answer while it loads (DESCRIBE, then the reply to CREATE):
// every way it can fail is a refusal.
Frame answer_while_loading(HostProcess& process, const Subject& subject, double timeout_s, const char* stage) {
  Frame frame;
  Received got;
  try {
    got = host::receive_frame(process.socket(), frame, after(timeout_s));
  } catch (const host::ProtocolError& error) {
    process.kill_now();
    refuse(subject, std::string("its plugin host broke the protocol while ") + stage + ": " + error.what());
  }
  switch (got) {
    case Received::kWhole: return frame;
    case Received::kClosed: refuse(subject, "its plugin host died while loading it: " + process.end(1.0));
    case Received::kTimedOut: {
      const auto words = last_words(process);
      process.kill_now();
      refuse(subject, "it did not finish loading within " + format_number(timeout_s) + " s" +
                          (words ? " (it said: " + *words + ")" : ""));
    }
  }
  refuse(subject, "its plugin host gave no answer");
}

DescribedHost start_described(const std::vector<std::string>& argv, const PluginHostOptions& options,
                              const Subject& subject) {
  options.validate();
  DescribedHost started;
  try {
    started.process = std::make_unique<HostProcess>(argv);
  } catch (const std::runtime_error& error) {
    refuse(subject, error.what());
  }
  HostProcess& process = *started.process;
  const Frame first = answer_while_loading(process, subject, options.load_timeout_s, "loading it");
  try {
    if (first.type == FrameType::kRefused) {
      const host::Refusal refusal = host::decode_refused(first.payload);
      process.end(1.0);
      rethrow(refusal, subject);
    }
    if (first.type != FrameType::kDescribe)
      throw host::ProtocolError("its first frame is " + host::to_string(first.type) + ", not describe");
    started.description = host::decode_describe(first.payload);
    if (has_parameter_table(started.description))
      check_parameter_table(started.description.parameters, subject.key(), subject.file);
  } catch (const host::ProtocolError& error) {
    process.kill_now();
    refuse(subject, std::string("its plugin host broke the protocol: ") + error.what());
  }
  return started;
}

class HostedController final : public Controller {
 public:
  HostedController(Subject subject, std::unique_ptr<HostProcess> process, PluginHostOptions options)
      : subject_(std::move(subject)), process_(std::move(process)), options_(std::move(options)) {}
  ~HostedController() override {
    if (process_->running()) host::send_frame(process_->socket(), FrameType::kQuit);
    process_->end(1.0);
  }
  HostedController(const HostedController&) = delete;
  HostedController& operator=(const HostedController&) = delete;

  void reset(const PlantConstants& constants, double t0_s) override {
    expect(exchange(FrameType::kReset, host::encode_reset(constants, t0_s)), FrameType::kOk, "reset");
  }
  void on_impact(const ImpactEvent& event) override {
    expect(exchange(FrameType::kImpact, host::encode_impact(event)), FrameType::kOk, "on_impact");
  }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    const Frame reply = exchange(FrameType::kTick, host::encode_tick(arms));
    expect(reply, FrameType::kCommand, "on_tick");
    return decode(reply, "on_tick", [](const std::string& payload) { return host::decode_command(payload); });
  }

 private:
  Subject subject_;
  std::unique_ptr<HostProcess> process_;
  PluginHostOptions options_;
  std::string fault_;  // set once the host is gone: every later call repeats it

  [[noreturn]] void fail(const std::string& problem) {
    fault_ = subject_.text() + " " + problem;
    throw std::runtime_error(fault_);
  }

  template <typename Decode>
  auto decode(const Frame& reply, const std::string& call, Decode decode_payload)
      -> decltype(decode_payload(reply.payload)) {
    try {
      return decode_payload(reply.payload);
    } catch (const host::ProtocolError& error) {
      process_->kill_now();
      fail("broke the protocol in " + call + ": " + error.what() + "; its process was killed");
    }
  }

  void expect(const Frame& reply, FrameType wanted, const std::string& call) {
    if (reply.type == wanted) {
      if (wanted == FrameType::kOk && !reply.payload.empty()) {
        process_->kill_now();
        fail("broke the protocol in " + call + ": an ok frame with a payload; its process was killed");
      }
      return;
    }
    if (reply.type == FrameType::kFailed) {
      const std::string message = decode(reply, call, [](const std::string& p) { return host::decode_failed(p); });
      throw std::runtime_error(subject_.text() + " failed in " + call + ": " + message);
    }
    process_->kill_now();
    fail("broke the protocol in " + call + ": it answered " + host::to_string(reply.type) +
         "; its process was killed");
  }

  Frame exchange(FrameType type, const std::string& payload) {
    if (!fault_.empty()) throw std::runtime_error(fault_);
    const std::string call = host::to_string(type);
    if (!host::send_frame(process_->socket(), type, payload))
      fail("died before " + call + ": its process " + process_->end(1.0));
    Frame reply;
    Received got;
    try {
      got = host::receive_frame(process_->socket(), reply, after(options_.call_timeout_s));
    } catch (const host::ProtocolError& error) {
      process_->kill_now();
      fail("broke the protocol in " + call + ": " + error.what() + "; its process was killed");
    }
    switch (got) {
      case Received::kWhole: break;
      case Received::kClosed: fail("died in " + call + ": its process " + process_->end(1.0));
      case Received::kTimedOut: {
        const auto words = last_words(*process_);
        process_->kill_now();
        fail("did not answer " + call + " within " + format_number(options_.call_timeout_s) +
             " s: its process was killed" + (words ? " (it said: " + *words + ")" : ""));
      }
    }
    return reply;
  }
};

bool is_executable(const fs::path& file) {
  std::error_code error;
  return fs::is_regular_file(file, error) && ::access(file.c_str(), X_OK) == 0;
}

}  // namespace

std::unique_ptr<Controller> launch_plugin_host(std::vector<std::string> argv,
                                               const std::map<std::string, std::string>& parameters,
                                               const PluginHostOptions& options, PlantKind plant) {
  const Subject subject = subject_of(options, argv);
  DescribedHost started = start_described(argv, options, subject);
  HostProcess& process = *started.process;
  // Refusals here are the parent's own, with a built-in's messages; the host
  // is told to go before they are raised.
  try {
    require_plugin_plant(started.description, plant);
    const auto complete = complete_plugin_parameters(started.description, parameters);
    if (!host::send_frame(process.socket(), FrameType::kCreate, host::encode_create(complete)))
      refuse(subject, "its plugin host died while loading it: " + process.end(1.0));
  } catch (const ParameterError&) {
    host::send_frame(process.socket(), FrameType::kQuit);
    process.end(1.0);
    throw;
  }
  const Frame created = answer_while_loading(process, subject, options.load_timeout_s, "creating it");
  try {
    switch (created.type) {
      case FrameType::kOk:
        if (!created.payload.empty()) throw host::ProtocolError("an ok frame has a payload");
        return std::make_unique<HostedController>(subject, std::move(started.process), options);
      case FrameType::kRefused: {
        const host::Refusal refusal = host::decode_refused(created.payload);
        process.end(1.0);
        rethrow(refusal, subject);
      }
      case FrameType::kFailed: {
        const std::string message = host::decode_failed(created.payload);
        process.end(1.0);
        throw ParameterError(subject.key(), subject.file, "a controller that can be created", message);
      }
      default: throw host::ProtocolError("it answered create with " + host::to_string(created.type));
    }
  } catch (const host::ProtocolError& error) {
    process.kill_now();
    refuse(subject, std::string("its plugin host broke the protocol: ") + error.what());
  }
}

PluginDescription describe_plugin_host(std::vector<std::string> argv, const PluginHostOptions& options) {
  DescribedHost started = start_described(argv, options, subject_of(options, argv));
  host::send_frame(started.process->socket(), FrameType::kQuit);
  started.process->end(1.0);
  return started.description;
}

std::string find_plugin_host_executable() {
  constexpr const char* kName = "wiper-plugin-host";
  if (const char* given = std::getenv("WIPER_PLUGIN_HOST"); given && *given) {
    if (is_executable(given)) return given;
    throw ParameterError("WIPER_PLUGIN_HOST", given, "the path of the " + std::string(kName) + " executable",
                         "not an executable file");
  }
  const fs::path self = executable_directory();
  std::vector<fs::path> candidates;
  if (!self.empty()) {
    candidates.push_back(self / kName);
    candidates.push_back((self / ".." / "libexec" / "wiper" / kName).lexically_normal());
  }
  std::string looked;
  for (const fs::path& candidate : candidates) {
    if (is_executable(candidate)) return candidate.string();
    looked += (looked.empty() ? "" : ", ") + candidate.string();
  }
  throw ParameterError("controller.plugin", kName, "the plugin host, next to the program or in ../libexec/wiper/",
                       "not found (looked for " + (looked.empty() ? std::string("/proc/self/exe") : looked) +
                           "; set WIPER_PLUGIN_HOST to its path)");
}

std::vector<std::string> c_plugin_host_argv(const std::string& library_path) {
  return {find_plugin_host_executable(), "--socket", std::to_string(kPluginHostSocketFd), "--library", library_path};
}

std::unique_ptr<Controller> load_isolated_plugin_controller(const std::string& library_path,
                                                            const std::map<std::string, std::string>& parameters,
                                                            const PluginHostOptions& options, PlantKind plant) {
  return launch_plugin_host(c_plugin_host_argv(library_path), parameters, options, plant);
}

}  // namespace wiper::controllers
