// The parent side of the plugin host (controllers/plugin_host.h) against hosts
// that misbehave (tests/plugins/fake_plugin_host.cc): a host that answers
// SIGUSR1 has its words quoted in the timeout's fault; a frame that breaks
// the protocol is a fault naming how; a host that exits is reported with its
// status. And the C host is found where the program looks for it.
#include "controllers/plugin_host.h"

#include <sys/wait.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/parameter_error.h"

namespace wiper::controllers {
namespace {

std::vector<std::string> fake(const std::string& mode) {
  return {WIPER_FAKE_PLUGIN_HOST, "--socket", std::to_string(kPluginHostSocketFd), "--mode", mode};
}

PluginHostOptions options() {
  PluginHostOptions o;
  o.call_timeout_s = 0.2;
  o.load_timeout_s = 2;
  o.kind = "python";
  o.file = "fake.py";
  return o;
}

// What the first tick of a host in `mode` throws ("" if it returned).
std::string first_tick(const std::string& mode) {
  const auto controller = launch_plugin_host(fake(mode), {}, options(), PlantKind::kWiper);
  controller->reset(PlantConstants{}, 0);
  try {
    controller->on_tick(ArmMeasurement{});
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

bool no_child_left() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

TEST(PluginHost, AWellBehavedHostAnswers) { EXPECT_EQ(first_tick("well"), ""); }

TEST(PluginHost, ATimedOutHostIsAskedWhereItWasAndItsAnswerQuoted) {
  const auto start = std::chrono::steady_clock::now();
  const std::string fault = first_tick("usr1");
  EXPECT_EQ(fault, "python fake.py did not answer on_tick within 0.2 s: its process was killed "
                   "(it said: fake.py:7 in on_tick: blocked as asked)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  EXPECT_TRUE(no_child_left());
}

TEST(PluginHost, FramesThatBreakTheProtocolAreFaultsNamingHow) {
  EXPECT_NE(first_tick("unknown").find("python fake.py broke the protocol in on_tick: it answered frame type 99"),
            std::string::npos);
  EXPECT_NE(first_tick("oversize").find("announces 2097152 bytes, over the protocol's limit of 1048576"),
            std::string::npos);
  EXPECT_NE(first_tick("short").find("a command frame ends early (8 bytes)"), std::string::npos);
  EXPECT_NE(first_tick("exit").find("python fake.py died in on_tick: its process exited with status 3"),
            std::string::npos);
  try {
    launch_plugin_host(fake("describe-garbage"), {}, options(), PlantKind::kWiper);
    ADD_FAILURE() << "accepted";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("controller.python = fake.py"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("broke the protocol: a describe frame ends early"), std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(no_child_left());
}

TEST(PluginHost, TheCHostIsFoundThroughWiperPluginHostOrSaysWhereItLooked) {
  const std::string given = std::getenv("WIPER_PLUGIN_HOST") ? std::getenv("WIPER_PLUGIN_HOST") : "";
  ASSERT_FALSE(given.empty()) << "the tests set WIPER_PLUGIN_HOST";
  EXPECT_EQ(find_plugin_host_executable(), given);
  ::setenv("WIPER_PLUGIN_HOST", "/nonexistent/host", 1);
  EXPECT_THROW(find_plugin_host_executable(), ParameterError);
  ::unsetenv("WIPER_PLUGIN_HOST");
  try {
    find_plugin_host_executable();  // this test's executable has no host next to it
    ADD_FAILURE() << "found one";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("/wiper-plugin-host, "), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("libexec/wiper/wiper-plugin-host"), std::string::npos) << error.what();
  }
  ::setenv("WIPER_PLUGIN_HOST", given.c_str(), 1);
}

}  // namespace
}  // namespace wiper::controllers
