// ABI-2 plugins loaded in process and in the exec'd host: the table read and
// checked, malformed tables refused naming the entry, parameters validated
// as a built-in's, the plant refused, the adapter's exceptions turned into
// failures with their messages; and the wire protocol's frames.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <string>

#include "controllers/plugin_host_protocol.h"
#include "controllers/plugin_launch.h"
#include "controllers/plugin_library.h"
#include "core/parameter_error.h"

namespace wiper::controllers {
namespace {

PlantConstants wiper_constants() {
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  return constants;
}

PluginLaunch launch(PluginIsolation isolation) {
  PluginLaunch l;
  l.isolation = isolation;
  l.host.load_timeout_s = 5;
  return l;
}

const PluginIsolation kBoth[] = {PluginIsolation::kProcess, PluginIsolation::kInProcess};

std::string refusal(const std::string& path, const std::map<std::string, std::string>& parameters,
                    PluginIsolation isolation, PlantKind plant = PlantKind::kWiper) {
  try {
    load_plugin(path, parameters, launch(isolation), plant);
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(PluginAbi2, TheAdaptersTableIsDescribedTheSameEitherWay) {
  for (const PluginIsolation isolation : kBoth) {
    SCOPED_TRACE(to_string(isolation));
    const PluginDescription d = describe_plugin(WIPER_ADAPTER_PLUGIN, launch(isolation));
    EXPECT_EQ(d.name, "adapter-sinusoid");
    EXPECT_EQ(d.abi_version, 2);
    EXPECT_EQ(d.plants, (std::vector<PlantKind>{PlantKind::kSquareWedge, PlantKind::kWiper}));
    ASSERT_EQ(d.parameters.size(), 5u);
    EXPECT_EQ(d.parameters[1].name, "omega_radps");
    EXPECT_EQ(d.parameters[1].unit, "rad/s");
    EXPECT_EQ(d.parameters[1].default_value, 30.0);
    EXPECT_EQ(d.parameters[1].min, 0.1);
    EXPECT_EQ(d.parameters[1].max, 1000.0);
    EXPECT_TRUE(std::isnan(d.parameters[2].default_value));
  }
}

TEST(PluginAbi2, ParametersAreValidatedAsABuiltInsWithTheSameMessages) {
  PluginDescription d = describe_plugin(WIPER_ADAPTER_PLUGIN, launch(PluginIsolation::kInProcess));
  // What validate_parameters says for a built-in with this table.
  std::string expected;
  try {
    validate_parameters("adapter-sinusoid", d.parameters, {{"amplitude", "5"}});
  } catch (const ParameterError& error) {
    expected = error.what();
  }
  ASSERT_FALSE(expected.empty());
  for (const PluginIsolation isolation : kBoth) {
    EXPECT_EQ(refusal(WIPER_ADAPTER_PLUGIN, {{"amplitude", "5"}}, isolation), expected);
    EXPECT_NE(refusal(WIPER_ADAPTER_PLUGIN, {{"amplitud", "0.1"}}, isolation).find("did you mean amplitude?"),
              std::string::npos);
    EXPECT_NE(refusal(WIPER_ADAPTER_PLUGIN, {{"omega_radps", "fast"}}, isolation).find("not a number"),
              std::string::npos);
  }
  const auto complete = complete_plugin_parameters(d, {{"amplitude", "0.25"}});
  EXPECT_EQ(complete.at("amplitude"), "0.25");
  EXPECT_EQ(complete.at("omega_radps"), "30");
  EXPECT_EQ(complete.count("phase_rad"), 0u);  // optional, not given
  d.abi_version = 1;
  EXPECT_EQ(complete_plugin_parameters(d, {{"anything", "x"}}).at("anything"), "x");
}

TEST(PluginAbi2, APluginIsRefusedOnAPlantItDoesNotApplyTo) {
  for (const PluginIsolation isolation : kBoth) {
    const std::string message = refusal(WIPER_ADAPTER_PLUGIN, {}, isolation, PlantKind::kBall);
    EXPECT_NE(message.find("it does not apply to the ball plant"), std::string::npos) << message;
    EXPECT_NE(message.find("square-wedge, wiper"), std::string::npos) << message;
  }
}

TEST(PluginAbi2, MalformedTablesAreRefusedNamingTheEntry) {
  const std::pair<const char*, const char*> cases[] = {
      {WIPER_MALFORMED_PLUGIN_1, "parameter 1: its name is empty"},
      {WIPER_MALFORMED_PLUGIN_2, "parameter 1 (gain): its name is declared twice"},
      {WIPER_MALFORMED_PLUGIN_3, "parameter 1 (offset): min 1 > max 0.5"},
      {WIPER_MALFORMED_PLUGIN_4, "parameter 1 (offset): default 3 outside [0, 1]"},
      {WIPER_MALFORMED_PLUGIN_5, "parameter 1 (offset)'s unit is a NULL pointer"},
      {WIPER_MALFORMED_PLUGIN_6, "its parameter entries are 56 bytes, not ABI 2's 48"},
      {WIPER_MALFORMED_PLUGIN_7, "its function table is incomplete"},
      {WIPER_MALFORMED_PLUGIN_8, "smaller than ABI 2's"},
  };
  for (const auto& [path, fragment] : cases)
    for (const PluginIsolation isolation : kBoth) {
      SCOPED_TRACE(std::string(path) + " " + to_string(isolation));
      const std::string message = refusal(path, {}, isolation);
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
      EXPECT_NE(message.find("controller.plugin"), std::string::npos) << message;
      EXPECT_NE(message.find(path), std::string::npos) << message;
    }
}

// What the adapter exists for: a C++ exception never crosses the C boundary.
TEST(PluginAbi2, TheAdapterTurnsExceptionsIntoFailuresWithTheirMessages) {
  for (const PluginIsolation isolation : kBoth) {
    SCOPED_TRACE(to_string(isolation));
    EXPECT_NE(refusal(WIPER_ADAPTER_PLUGIN, {{"fault", "1"}}, isolation)
                  .find("adapter plugin: refused in its constructor as asked"),
              std::string::npos);
    const auto throwing_reset = load_plugin(WIPER_ADAPTER_PLUGIN, {{"fault", "2"}}, launch(isolation), PlantKind::kWiper);
    try {
      throwing_reset->reset(wiper_constants(), 0);
      ADD_FAILURE() << "reset returned";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find("failed in reset: adapter plugin: thrown in reset as asked"),
                std::string::npos)
          << error.what();
    }
    const auto throwing_tick =
        load_plugin(WIPER_ADAPTER_PLUGIN, {{"fault", "4"}, {"at", "3"}}, launch(isolation), PlantKind::kWiper);
    throwing_tick->reset(wiper_constants(), 0);
    ArmMeasurement arms;
    EXPECT_NO_THROW(throwing_tick->on_tick(arms));
    EXPECT_NO_THROW(throwing_tick->on_tick(arms));
    EXPECT_THROW(throwing_tick->on_tick(arms), std::runtime_error);
  }
}

TEST(PluginAbi2, TheAdaptersSinusoidIsTheSameToTheBitEitherWay) {
  const std::map<std::string, std::string> parameters = {{"amplitude", "0.15"}, {"omega_radps", "3.4"},
                                                         {"phase_rad", "0.3"}};
  const auto there = load_plugin(WIPER_ADAPTER_PLUGIN, parameters, launch(PluginIsolation::kProcess), PlantKind::kWiper);
  const auto here = load_plugin(WIPER_ADAPTER_PLUGIN, parameters, launch(PluginIsolation::kInProcess), PlantKind::kWiper);
  there->reset(wiper_constants(), 0);
  here->reset(wiper_constants(), 0);
  ArmMeasurement arms;
  for (int tick = 0; tick < 500; tick += 3) {
    arms.t_s = 1e-3 * tick;
    const ArmCommand a = there->on_tick(arms), b = here->on_tick(arms);
    EXPECT_EQ(a.arms[1].position, b.arms[1].position);
    EXPECT_EQ(a.arms[0].acceleration, b.arms[0].acceleration);
    EXPECT_EQ(b.arms[0].position, 0.15 * std::sin(3.4 * arms.t_s + 0.3));
  }
}

// ---------------------------------------------------------------- protocol

TEST(PluginHostProtocol, FramesRoundTripBitForBit) {
  PlantConstants constants = wiper_constants();
  constants.restitution = 0.1 + 0.2;
  constants.arm_min = {-0.25, std::nextafter(-0.5, 0.0)};
  double t0 = 0;
  PlantConstants back;
  host::decode_reset(host::encode_reset(constants, 1.5), back, t0);
  EXPECT_EQ(back.restitution, constants.restitution);
  EXPECT_EQ(back.arm_min[1], constants.arm_min[1]);
  EXPECT_EQ(t0, 1.5);
  PluginDescription d;
  d.name = "law";
  d.abi_version = 2;
  d.plants = {PlantKind::kBall, PlantKind::kWiper};
  d.parameters = {{"k", "1/s", std::numeric_limits<double>::quiet_NaN(), -1, 1, "a gain"}};
  const PluginDescription e = host::decode_describe(host::encode_describe(d));
  EXPECT_EQ(e.name, "law");
  EXPECT_EQ(e.plants, d.plants);
  ASSERT_EQ(e.parameters.size(), 1u);
  EXPECT_TRUE(std::isnan(e.parameters[0].default_value));
  EXPECT_EQ(e.parameters[0].description, "a gain");
  ArmCommand command;
  command.arms[1] = {1e-300, -2.5, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(host::decode_command(host::encode_command(command)).arms[1].acceleration, command.arms[1].acceleration);
  // The bytes are the contract's: IMPACT is f64 t_s then i32 arm, little-endian.
  const std::string impact = host::encode_impact({1.0, 1});
  EXPECT_EQ(impact, std::string("\x00\x00\x00\x00\x00\x00\xf0\x3f\x01\x00\x00\x00", 12));
}

TEST(PluginHostProtocol, MalformedPayloadsAndFramesAreProtocolErrors) {
  EXPECT_THROW(host::decode_impact(std::string(11, '\0')), host::ProtocolError);
  EXPECT_THROW(host::decode_impact(std::string(13, '\0')), host::ProtocolError);
  EXPECT_THROW(host::decode_failed(std::string("\xff\x00\x00\x00", 4)), host::ProtocolError);
  PluginDescription d;
  std::string bad_plants = host::encode_describe(d);
  bad_plants[8] = '\x08';  // bit 3: no such plant
  EXPECT_THROW(host::decode_describe(bad_plants), host::ProtocolError);
  int sockets[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sockets), 0);
  const unsigned char header[8] = {33, 0, 0, 0, 0, 0, 0x20, 0};  // COMMAND of 2 MiB
  ASSERT_EQ(::write(sockets[0], header, sizeof header), 8);
  host::Frame frame;
  EXPECT_THROW(host::receive_frame(sockets[1], frame), host::ProtocolError);
  ASSERT_TRUE(host::send_frame(sockets[0], host::FrameType::kFailed, host::encode_failed("why")));
  ASSERT_EQ(host::receive_frame(sockets[1], frame), host::Received::kWhole);
  EXPECT_EQ(frame.type, host::FrameType::kFailed);
  EXPECT_EQ(host::decode_failed(frame.payload), "why");
  EXPECT_EQ(host::receive_frame(sockets[1], frame, std::chrono::steady_clock::now() + std::chrono::milliseconds(20)),
            host::Received::kTimedOut);
  ::close(sockets[0]);
  EXPECT_EQ(host::receive_frame(sockets[1], frame), host::Received::kClosed);
  ::close(sockets[1]);
}

}  // namespace
}  // namespace wiper::controllers
