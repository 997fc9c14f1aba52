// The payloads of the plugin host's protocol (plugin_host_protocol.h), byte
// by byte in little-endian order, whatever the machine's own order.
#include "controllers/plugin_host_protocol.h"

#include <bit>
#include <cmath>

namespace wiper::controllers::host {

std::string to_string(FrameType type) {
  switch (type) {
    case FrameType::kReset: return "reset";
    case FrameType::kImpact: return "on_impact";
    case FrameType::kTick: return "on_tick";
    case FrameType::kQuit: return "quit";
    case FrameType::kCreate: return "create";
    case FrameType::kDescribe: return "describe";
    case FrameType::kRefused: return "refused";
    case FrameType::kOk: return "ok";
    case FrameType::kCommand: return "command";
    case FrameType::kFailed: return "failed";
  }
  return "frame type " + std::to_string(static_cast<std::uint32_t>(type));
}

namespace {

void put_le(std::string& bytes, std::uint64_t value, int size) {
  for (int i = 0; i < size; ++i) bytes.push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
}

std::uint64_t get_le(const char* bytes, int size) {
  std::uint64_t value = 0;
  for (int i = 0; i < size; ++i) value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  return value;
}

constexpr int kPlantKinds = 3;  // PlantKind's values, bits 0..2 of DESCRIBE's plants

}  // namespace

PayloadWriter& PayloadWriter::u32(std::uint32_t value) {
  put_le(bytes_, value, 4);
  return *this;
}
PayloadWriter& PayloadWriter::i32(std::int32_t value) { return u32(static_cast<std::uint32_t>(value)); }
PayloadWriter& PayloadWriter::f64(double value) {
  put_le(bytes_, std::bit_cast<std::uint64_t>(value), 8);
  return *this;
}
PayloadWriter& PayloadWriter::str(const std::string& value) {
  u32(static_cast<std::uint32_t>(value.size()));
  bytes_ += value;
  return *this;
}

const char* PayloadReader::take(std::size_t size) {
  if (payload_.size() - at_ < size)
    throw ProtocolError("a " + what_ + " frame ends early (" + std::to_string(payload_.size()) + " bytes)");
  const char* bytes = payload_.data() + at_;
  at_ += size;
  return bytes;
}
std::uint32_t PayloadReader::u32() { return static_cast<std::uint32_t>(get_le(take(4), 4)); }
std::int32_t PayloadReader::i32() { return static_cast<std::int32_t>(u32()); }
double PayloadReader::f64() { return std::bit_cast<double>(get_le(take(8), 8)); }
std::string PayloadReader::str() {
  const std::uint32_t size = u32();
  return std::string(take(size), size);
}
void PayloadReader::finish() const {
  if (at_ != payload_.size())
    throw ProtocolError("a " + what_ + " frame has " + std::to_string(payload_.size() - at_) + " bytes too many");
}

std::string encode_describe(const PluginDescription& description) {
  PayloadWriter out;
  std::uint32_t plants = 0;
  for (PlantKind kind : description.plants) plants |= 1u << static_cast<int>(kind);
  out.str(description.name).i32(description.abi_version).u32(plants);
  out.u32(static_cast<std::uint32_t>(description.parameters.size()));
  for (const ParameterSpec& spec : description.parameters)
    out.str(spec.name).str(spec.unit).f64(spec.default_value).f64(spec.min).f64(spec.max).str(spec.description);
  return out.bytes();
}

PluginDescription decode_describe(const std::string& payload) {
  PayloadReader in(payload, "describe");
  PluginDescription description;
  description.name = in.str();
  description.abi_version = in.i32();
  const std::uint32_t plants = in.u32();
  if (plants >> kPlantKinds)
    throw ProtocolError("a describe frame names unknown plants (bits " + std::to_string(plants) + ")");
  for (int kind = 0; kind < kPlantKinds; ++kind)
    if (plants & (1u << kind)) description.plants.push_back(static_cast<PlantKind>(kind));
  const std::uint32_t count = in.u32();
  for (std::uint32_t i = 0; i < count; ++i) {
    ParameterSpec spec;
    spec.name = in.str();
    spec.unit = in.str();
    spec.default_value = in.f64();
    spec.min = in.f64();
    spec.max = in.f64();
    spec.description = in.str();
    description.parameters.push_back(std::move(spec));
  }
  in.finish();
  return description;
}

std::string encode_refused(const Refusal& refusal) {
  return PayloadWriter().str(refusal.name).str(refusal.value).str(refusal.allowed).str(refusal.message).bytes();
}

Refusal decode_refused(const std::string& payload) {
  PayloadReader in(payload, "refused");
  Refusal refusal;
  refusal.name = in.str();
  refusal.value = in.str();
  refusal.allowed = in.str();
  refusal.message = in.str();
  in.finish();
  return refusal;
}

std::string encode_create(const std::map<std::string, std::string>& parameters) {
  PayloadWriter out;
  out.u32(static_cast<std::uint32_t>(parameters.size()));
  for (const auto& [name, text] : parameters) out.str(name).str(text);
  return out.bytes();
}

std::map<std::string, std::string> decode_create(const std::string& payload) {
  PayloadReader in(payload, "create");
  std::map<std::string, std::string> parameters;
  const std::uint32_t count = in.u32();
  for (std::uint32_t i = 0; i < count; ++i) {
    std::string name = in.str();
    if (!parameters.emplace(name, in.str()).second)
      throw ProtocolError("a create frame gives parameter " + name + " twice");
  }
  in.finish();
  return parameters;
}

std::string encode_reset(const PlantConstants& c, double t0_s) {
  PayloadWriter out;
  out.i32(static_cast<std::int32_t>(c.kind)).i32(c.arm_count).f64(c.g_mps2).f64(c.restitution).f64(c.theta_rad);
  out.f64(c.pivot_separation_m).f64(c.arm_length_m).f64(c.arm_min[0]).f64(c.arm_min[1]);
  out.f64(c.arm_max[0]).f64(c.arm_max[1]).f64(c.tick_s).f64(t0_s);
  return out.bytes();
}

void decode_reset(const std::string& payload, PlantConstants& c, double& t0_s) {
  PayloadReader in(payload, "reset");
  const std::int32_t kind = in.i32();
  if (kind < 0 || kind >= kPlantKinds) throw ProtocolError("a reset frame names plant kind " + std::to_string(kind));
  c.kind = static_cast<PlantKind>(kind);
  c.arm_count = in.i32();
  if (c.arm_count < 1 || c.arm_count > kMaxArms)
    throw ProtocolError("a reset frame gives " + std::to_string(c.arm_count) + " arms");
  c.g_mps2 = in.f64();
  c.restitution = in.f64();
  c.theta_rad = in.f64();
  c.pivot_separation_m = in.f64();
  c.arm_length_m = in.f64();
  c.arm_min[0] = in.f64();
  c.arm_min[1] = in.f64();
  c.arm_max[0] = in.f64();
  c.arm_max[1] = in.f64();
  c.tick_s = in.f64();
  t0_s = in.f64();
  in.finish();
}

std::string encode_impact(const ImpactEvent& event) { return PayloadWriter().f64(event.t_s).i32(event.arm).bytes(); }

ImpactEvent decode_impact(const std::string& payload) {
  PayloadReader in(payload, "on_impact");
  ImpactEvent event;
  event.t_s = in.f64();
  event.arm = in.i32();
  in.finish();
  return event;
}

std::string encode_tick(const ArmMeasurement& arms) {
  PayloadWriter out;
  out.f64(arms.t_s).i32(arms.arm_count);
  out.f64(arms.arms[0].position).f64(arms.arms[1].position).f64(arms.arms[0].velocity).f64(arms.arms[1].velocity);
  return out.bytes();
}

ArmMeasurement decode_tick(const std::string& payload) {
  PayloadReader in(payload, "on_tick");
  ArmMeasurement arms;
  arms.t_s = in.f64();
  arms.arm_count = in.i32();
  if (arms.arm_count < 1 || arms.arm_count > kMaxArms)
    throw ProtocolError("an on_tick frame gives " + std::to_string(arms.arm_count) + " arms");
  arms.arms[0].position = in.f64();
  arms.arms[1].position = in.f64();
  arms.arms[0].velocity = in.f64();
  arms.arms[1].velocity = in.f64();
  in.finish();
  return arms;
}

std::string encode_command(const ArmCommand& command) {
  PayloadWriter out;
  for (int i = 0; i < kMaxArms; ++i) out.f64(command.arms[i].position);
  for (int i = 0; i < kMaxArms; ++i) out.f64(command.arms[i].velocity);
  for (int i = 0; i < kMaxArms; ++i) out.f64(command.arms[i].acceleration);
  return out.bytes();
}

ArmCommand decode_command(const std::string& payload) {
  PayloadReader in(payload, "command");
  ArmCommand command;
  for (int i = 0; i < kMaxArms; ++i) command.arms[i].position = in.f64();
  for (int i = 0; i < kMaxArms; ++i) command.arms[i].velocity = in.f64();
  for (int i = 0; i < kMaxArms; ++i) command.arms[i].acceleration = in.f64();
  in.finish();
  return command;
}

std::string encode_failed(const std::string& message) { return PayloadWriter().str(message).bytes(); }

std::string decode_failed(const std::string& payload) {
  PayloadReader in(payload, "failed");
  std::string message = in.str();
  in.finish();
  return message;
}

}  // namespace wiper::controllers::host
