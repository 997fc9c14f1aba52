"""wiper_control's pieces in this process: the built-ins' clamp, number for
number, and the frame reader's refusals of malformed frames."""

import math
import os
import socket
import struct
import sys
import unittest

sys.path.insert(0, os.environ.get("WIPER_PYTHON_DIR",
                                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")))

from wiper_control import Command, Constants, clamp_to_range  # noqa: E402
from wiper_control import protocol  # noqa: E402

CONSTANTS = Constants("wiper", 2, 2.539, 0.7, 0.698, 0.0, 1.2, (-0.6, -0.5), (0.6, 0.5), 1e-3)


class Clamp(unittest.TestCase):
    def test_inside_the_range_nothing_changes(self):
        c = clamp_to_range(Command((0.1, -0.2), (1.0, 2.0), (3.0, 4.0)), CONSTANTS)
        self.assertEqual((list(c.position), list(c.velocity), list(c.acceleration)),
                         ([0.1, -0.2], [1.0, 2.0], [3.0, 4.0]))

    def test_at_a_bound_what_pushes_beyond_it_is_zeroed(self):
        c = clamp_to_range(Command((0.7, -0.9), (1.0, -1.0), (2.0, 3.0)), CONSTANTS)
        self.assertEqual(c.position, [0.6, -0.5])
        self.assertEqual(c.velocity, [0.0, 0.0])  # outward rates zeroed
        self.assertEqual(c.acceleration, [0.0, 3.0])  # the left arm's inward acceleration kept

    def test_a_non_finite_setpoint_becomes_the_middle_at_rest(self):
        c = clamp_to_range(Command((math.nan, 0.1), (0.0, math.inf), (0.0, 0.0)), CONSTANTS)
        self.assertEqual((c.position, c.velocity, c.acceleration), ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0]))

    def test_only_the_plants_arms_are_clamped(self):
        one = Constants("ball", 1, 9.81, 0.7, 0.0, 0.0, 0.0, (-0.1, 0.0), (0.1, 0.0), 1e-3)
        self.assertEqual(clamp_to_range(Command((0.5,), (1.0,), (0.0,)), one).position, [0.1])


class Frames(unittest.TestCase):
    def channel_receiving(self, data):
        mine, theirs = socket.socketpair()
        theirs.sendall(data)
        theirs.close()
        self.addCleanup(mine.close)
        return protocol.Channel(mine)

    def test_a_frame_over_one_mebibyte_is_malformed(self):
        channel = self.channel_receiving(struct.pack("<II", protocol.TICK, (1 << 20) + 1))
        with self.assertRaisesRegex(protocol.ProtocolError, "over 1 MiB"):
            channel.receive()

    def test_a_frame_cut_short_is_malformed(self):
        channel = self.channel_receiving(struct.pack("<II", protocol.TICK, 44) + b"\0" * 10)
        with self.assertRaisesRegex(protocol.ProtocolError, "cut short"):
            channel.receive()

    def test_a_payload_of_the_wrong_size_is_malformed(self):
        with self.assertRaisesRegex(protocol.ProtocolError, "TICK: payload of 10 bytes is too short"):
            protocol.parse_tick(b"\0" * 10)
        with self.assertRaisesRegex(protocol.ProtocolError, "IMPACT: 4 bytes after its fields"):
            protocol.parse_impact(b"\0" * 16)
        with self.assertRaisesRegex(protocol.ProtocolError, "overruns"):
            protocol.parse_create(struct.pack("<II", 1, 99))

    def test_the_end_of_the_stream_between_frames_is_the_end(self):
        self.assertIsNone(self.channel_receiving(b"").receive())

    def test_the_reset_layout_is_the_contracts(self):
        payload = struct.pack("<ii", 2, 2) + struct.pack("<11d", *range(11))
        self.assertEqual(len(payload), 96)
        kind, arms, g, e, theta, d, length, low, high, tick, t0 = protocol.parse_reset(payload)
        self.assertEqual((kind, arms, g, e, theta, d, length, low, high, tick, t0),
                         (2, 2, 0.0, 1.0, 2.0, 3.0, 4.0, (5.0, 6.0), (7.0, 8.0), 9.0, 10.0))


if __name__ == "__main__":
    unittest.main()
