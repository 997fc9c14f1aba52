// Whole frames over the plugin host's socket (plugin_host_protocol.h).

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>

#include "controllers/plugin_host_protocol.h"

namespace wiper::controllers::host {

namespace {

constexpr std::size_t kHeaderSize = 8;

std::uint32_t read_u32(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
         static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
}

// `size` bytes, or the end of the stream, or the deadline. Bytes already
// there are taken without a poll (the usual case for a reply's payload, and
// a round trip per control tick is the isolation's whole cost).
Received receive_bytes(int socket, char* bytes, std::size_t size, Deadline deadline) {
  using Clock = std::chrono::steady_clock;
  const int flags = deadline == kNoDeadline ? 0 : MSG_DONTWAIT;
  while (size > 0) {
    const ssize_t got = ::recv(socket, bytes, size, flags);
    if (got > 0) {
      bytes += got;
      size -= static_cast<std::size_t>(got);
      continue;
    }
    if (got == 0) return Received::kClosed;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return Received::kClosed;
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Received::kTimedOut;
    pollfd wait_for{socket, POLLIN, 0};
    const int ready = ::poll(&wait_for, 1, static_cast<int>(std::min<long long>(left, 60000)));
    if (ready < 0 && errno != EINTR) return Received::kClosed;
  }
  return Received::kWhole;
}

}  // namespace

bool send_frame(int socket, FrameType type, const std::string& payload) {
  std::string bytes;
  bytes.reserve(kHeaderSize + payload.size());
  const std::uint32_t header[2] = {static_cast<std::uint32_t>(type), static_cast<std::uint32_t>(payload.size())};
  for (std::uint32_t word : header)
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((word >> (8 * i)) & 0xffu));
  bytes += payload;
  const char* data = bytes.data();
  std::size_t size = bytes.size();
  while (size > 0) {
    // MSG_NOSIGNAL: a peer that died is a false return, not a SIGPIPE.
    const ssize_t sent = ::send(socket, data, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

Received receive_frame(int socket, Frame& frame, Deadline deadline) {
  unsigned char header[kHeaderSize];
  const Received got = receive_bytes(socket, reinterpret_cast<char*>(header), sizeof header, deadline);
  if (got != Received::kWhole) return got;
  const std::uint32_t length = read_u32(header + 4);
  frame.type = static_cast<FrameType>(read_u32(header));
  if (length > kMaxPayload)
    throw ProtocolError("a " + to_string(frame.type) + " frame announces " + std::to_string(length) +
                        " bytes, over the protocol's limit of " + std::to_string(kMaxPayload));
  frame.payload.assign(length, '\0');
  return receive_bytes(socket, frame.payload.data(), length, deadline);
}

}  // namespace wiper::controllers::host
