"""The plugin host's wire protocol, version 2 (the program's side is
src/controllers/plugin_host_protocol.h): frames of `u32 type, u32 length,
payload`, little-endian, over a stream socket; `str` is a u32 byte count and
UTF-8 bytes. One request from the program, one reply from the host, in turn;
the host speaks first, once, with DESCRIBE or REFUSED."""

import math
import struct

# Program -> host.
RESET, IMPACT, TICK, QUIT, CREATE = 1, 2, 3, 4, 5
# Host -> program.
DESCRIBE, REFUSED = 16, 17
OK, COMMAND, FAILED = 32, 33, 34

ABI_VERSION = 2
MAX_PAYLOAD = 1 << 20  # a longer frame is malformed, either way

_HEADER = struct.Struct("<II")
_U32 = struct.Struct("<I")
_RESET = struct.Struct("<2i11d")  # kind, arms; g, e, theta, d, L, min[2], max[2], tick, t0
_IMPACT = struct.Struct("<di")
_TICK = struct.Struct("<di4d")  # t, arms, position[2], velocity[2]
_COMMAND = struct.Struct("<6d")  # position[2], velocity[2], acceleration[2]


class ProtocolError(Exception):
    """A frame that does not parse."""


def pack_str(text):
    data = text.encode("utf-8")
    return _U32.pack(len(data)) + data


class Reader:
    """Reads the fields of one payload in order."""

    def __init__(self, payload, what):
        self._payload, self._at, self._what = payload, 0, what

    def take(self, layout):
        if self._at + layout.size > len(self._payload):
            raise ProtocolError(f"{self._what}: payload of {len(self._payload)} bytes is too short")
        values = layout.unpack_from(self._payload, self._at)
        self._at += layout.size
        return values

    def text(self):
        (size,) = self.take(_U32)
        if self._at + size > len(self._payload):
            raise ProtocolError(f"{self._what}: a string of {size} bytes overruns the payload")
        data = self._payload[self._at : self._at + size]
        self._at += size
        try:
            return data.decode("utf-8")
        except UnicodeDecodeError as error:
            raise ProtocolError(f"{self._what}: a string that is not UTF-8 ({error})") from None

    def end(self):
        if self._at != len(self._payload):
            raise ProtocolError(f"{self._what}: {len(self._payload) - self._at} bytes after its fields")


def frame(kind, payload=b""):
    return _HEADER.pack(kind, len(payload)) + payload


def describe(name, plants_mask, parameters):
    """DESCRIBE: parameters are wiper_control.Parameter (default None: NaN)."""
    body = [pack_str(name), struct.pack("<iII", ABI_VERSION, plants_mask, len(parameters))]
    for p in parameters:
        default = math.nan if p.default is None else float(p.default)
        body += [pack_str(p.name), pack_str(p.unit), struct.pack("<3d", default, float(p.min), float(p.max)),
                 pack_str(p.meaning)]
    return frame(DESCRIBE, b"".join(body))


def refused(message, name="", value="", allowed=""):
    return frame(REFUSED, pack_str(name) + pack_str(value) + pack_str(allowed) + pack_str(message))


def failed(message):
    return frame(FAILED, pack_str(message))


def ok():
    return frame(OK)


def command(position, velocity, acceleration):
    return frame(COMMAND, _COMMAND.pack(*position, *velocity, *acceleration))


def parse_create(payload):
    """CREATE -> [(name, text)] in the order sent."""
    reader = Reader(payload, "CREATE")
    (count,) = reader.take(_U32)
    pairs = [(reader.text(), reader.text()) for _ in range(count)]
    reader.end()
    return pairs


def parse_reset(payload):
    """RESET -> (plant_kind, arm_count, g, e, theta, d, L, arm_min, arm_max, tick_s, t0_s)."""
    reader = Reader(payload, "RESET")
    kind, arms, g, e, theta, d, length, min0, min1, max0, max1, tick, t0 = reader.take(_RESET)
    reader.end()
    return kind, arms, g, e, theta, d, length, (min0, min1), (max0, max1), tick, t0


def parse_impact(payload):
    """IMPACT -> (t_s, arm)."""
    reader = Reader(payload, "IMPACT")
    values = reader.take(_IMPACT)
    reader.end()
    return values


def parse_tick(payload):
    """TICK -> (t_s, arm_count, position, velocity)."""
    reader = Reader(payload, "TICK")
    t, arms, p0, p1, v0, v1 = reader.take(_TICK)
    reader.end()
    return t, arms, (p0, p1), (v0, v1)


class Channel:
    """Whole frames over a connected stream socket."""

    def __init__(self, sock):
        self._socket = sock

    def send(self, data):
        self._socket.sendall(data)

    def _exactly(self, size):
        chunks, left = [], size
        while left > 0:
            chunk = self._socket.recv(left)
            if not chunk:
                return None
            chunks.append(chunk)
            left -= len(chunk)
        return b"".join(chunks)

    def receive(self):
        """(type, payload), or None at the end of the stream."""
        header = self._exactly(_HEADER.size)
        if header is None:
            return None
        kind, length = _HEADER.unpack(header)
        if length > MAX_PAYLOAD:
            raise ProtocolError(f"frame of type {kind} with a payload of {length} bytes (over 1 MiB)")
        payload = self._exactly(length) if length else b""
        if payload is None:
            raise ProtocolError(f"frame of type {kind} cut short by the end of the stream")
        return kind, payload
