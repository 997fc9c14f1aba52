#pragma once
// The plugin host's wire protocol, version 2 (docs/controllers.md): frames
// between the program and a separate host process (the C host,
// src/plugin_host/, or the Python one), over a stream socket. Both sides of
// the C host use these functions; the Python host speaks the same bytes.
//
// A frame is `u32 type`, `u32 length` (payload bytes), then the payload. All
// numbers little-endian: i32, u32, f64 (IEEE 754 binary64); a str is a u32
// byte count and that many UTF-8 bytes (no NUL). One request, one reply, in
// turn. The host's first frame, unprompted, is DESCRIBE or REFUSED.
//
//   parent -> host   CREATE  u32 count, count x (str name, str text)
//                    RESET   i32 plant_kind, i32 arm_count, f64 g_mps2, f64 restitution,
//                            f64 theta_rad, f64 pivot_separation_m, f64 arm_length_m,
//                            f64 arm_min[2], f64 arm_max[2], f64 tick_s, f64 t0_s
//                    IMPACT  f64 t_s, i32 arm
//                    TICK    f64 t_s, i32 arm_count, f64 position[2], f64 velocity[2]
//                    QUIT    (empty; no reply: the host destroys the instance and exits 0)
//   host -> parent   DESCRIBE str name, i32 abi_version, u32 plants (bit k: PlantKind k; 0 any),
//                            u32 count, count x (str name, str unit, f64 default,
//                            f64 min, f64 max, str description)
//                    REFUSED str name, str value, str allowed, str message (a ParameterError;
//                            empty name: a general refusal whose reason is the message)
//                    OK      (empty)
//                    COMMAND f64 position[2], f64 velocity[2], f64 acceleration[2]
//                    FAILED  str message
//
// Replies: CREATE, RESET and IMPACT get OK or FAILED; TICK gets COMMAND or
// FAILED. A payload that does not parse exactly, or a length over
// kMaxPayload, is a ProtocolError.

#include <chrono>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "controllers/plugin_description.h"
#include "core/control_types.h"

namespace wiper::controllers::host {

enum class FrameType : std::uint32_t {
  kReset = 1,
  kImpact = 2,
  kTick = 3,
  kQuit = 4,
  kCreate = 5,
  kDescribe = 16,
  kRefused = 17,
  kOk = 32,
  kCommand = 33,
  kFailed = 34,
};
// "reset", "on_impact", "on_tick", "quit", "create", "describe", "refused",
// "ok", "command", "failed"; "frame type N" for a number outside the protocol.
std::string to_string(FrameType type);

inline constexpr std::uint32_t kMaxPayload = 1u << 20;  // 1 MiB

// A frame that breaks the protocol: the message says how.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Frame {
  FrameType type = FrameType::kQuit;
  std::string payload;
};

// ------------------------------------------------------------ payloads

class PayloadWriter {
 public:
  PayloadWriter& u32(std::uint32_t value);
  PayloadWriter& i32(std::int32_t value);
  PayloadWriter& f64(double value);
  PayloadWriter& str(const std::string& value);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads a payload from the start; every read past its end, and finish() with
// bytes left over, is a ProtocolError naming `what` (the frame's type).
class PayloadReader {
 public:
  PayloadReader(const std::string& payload, std::string what) : payload_(payload), what_(std::move(what)) {}
  std::uint32_t u32();
  std::int32_t i32();
  double f64();
  std::string str();
  void finish() const;

 private:
  const std::string& payload_;
  std::string what_;
  std::size_t at_ = 0;
  const char* take(std::size_t size);
};

// The fields of a ParameterError, as REFUSED carries them.
struct Refusal {
  std::string name, value, allowed, message;
};

std::string encode_describe(const PluginDescription& description);
PluginDescription decode_describe(const std::string& payload);
std::string encode_refused(const Refusal& refusal);
Refusal decode_refused(const std::string& payload);
std::string encode_create(const std::map<std::string, std::string>& parameters);
std::map<std::string, std::string> decode_create(const std::string& payload);
std::string encode_reset(const PlantConstants& constants, double t0_s);
void decode_reset(const std::string& payload, PlantConstants& constants, double& t0_s);
std::string encode_impact(const ImpactEvent& event);
ImpactEvent decode_impact(const std::string& payload);
std::string encode_tick(const ArmMeasurement& arms);
ArmMeasurement decode_tick(const std::string& payload);
std::string encode_command(const ArmCommand& command);
ArmCommand decode_command(const std::string& payload);
std::string encode_failed(const std::string& message);
std::string decode_failed(const std::string& payload);

// ------------------------------------------------------------ transport

// Sends one whole frame; false when the peer is gone (never SIGPIPE).
bool send_frame(int socket, FrameType type, const std::string& payload = {});

enum class Received { kWhole, kClosed, kTimedOut };
using Deadline = std::chrono::steady_clock::time_point;
inline constexpr Deadline kNoDeadline = Deadline::max();

// Receives one whole frame before `deadline`: kWhole, kClosed (end of stream
// or error, also mid-frame) or kTimedOut. A header announcing more than
// kMaxPayload is a ProtocolError. The type is not checked: the caller knows
// what it expects.
Received receive_frame(int socket, Frame& frame, Deadline deadline = kNoDeadline);

}  // namespace wiper::controllers::host
