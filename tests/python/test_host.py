"""wiper_control.host end to end in its own process, as the program runs it
(python3 -I -B -c BOOTSTRAP --socket N --file LAW), driven by a harness that
speaks the frames of the wire protocol v2 itself over a socketpair, with its
own packing (not wiper_control.protocol's), so that a layout error in either
shows."""

import math
import os
import signal
import socket
import struct
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
LAWS = os.path.join(HERE, "laws")
PYTHON_DIR = os.environ.get("WIPER_PYTHON_DIR", os.path.join(HERE, "..", "..", "python"))
BOOTSTRAP = ("import sys; sys.path.insert(0, {!r}); from wiper_control.host import main; sys.exit(main())"
             .format(os.path.abspath(PYTHON_DIR)))

RESET, IMPACT, TICK, QUIT, CREATE = 1, 2, 3, 4, 5
DESCRIBE, REFUSED, OK, COMMAND, FAILED = 16, 17, 32, 33, 34


def text(s):
    data = s.encode()
    return struct.pack("<I", len(data)) + data


class Fields:
    def __init__(self, payload):
        self.payload, self.at = payload, 0

    def take(self, layout):
        values = struct.unpack_from(layout, self.payload, self.at)
        self.at += struct.calcsize(layout)
        return values

    def text(self):
        (n,) = self.take("<I")
        s = self.payload[self.at:self.at + n].decode()
        self.at += n
        return s

    def done(self):
        return self.at == len(self.payload)


class Host:
    """One host process and the parent's end of its socket."""

    def __init__(self, law, class_name=None):
        self.parent, child = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        argv = [sys.executable, "-I", "-B", "-c", BOOTSTRAP, "--socket", str(child.fileno()),
                "--file", os.path.join(LAWS, law)]
        if class_name:
            argv += ["--class", class_name]
        self.process = subprocess.Popen(argv, pass_fds=(child.fileno(),), stderr=subprocess.PIPE)
        child.close()
        self.parent.settimeout(20)

    def send(self, kind, payload=b""):
        self.parent.sendall(struct.pack("<II", kind, len(payload)) + payload)

    def receive(self):
        header = self._exactly(8)
        kind, length = struct.unpack("<II", header)
        return kind, Fields(self._exactly(length))

    def _exactly(self, n):
        data = b""
        while len(data) < n:
            chunk = self.parent.recv(n - len(data))
            if not chunk:
                raise EOFError("the host closed its socket")
            data += chunk
        return data

    def call(self, kind, payload=b""):
        self.send(kind, payload)
        return self.receive()

    def create(self, **parameters):
        payload = struct.pack("<I", len(parameters)) + b"".join(text(k) + text(v) for k, v in parameters.items())
        return self.call(CREATE, payload)

    def reset(self, t0=0.25, kind=2, arms=2, g=2.539):
        return self.call(RESET, struct.pack("<2i11d", kind, arms, g, 0.7, 0.698, 0.0, 1.2,
                                            -0.6, -0.6, 0.6, 0.6, 1e-3, t0))

    def tick(self, t, arms=2):
        return self.call(TICK, struct.pack("<di4d", t, arms, 0.01, 0.02, 0.03, 0.04))

    def impact(self, t, arm=0):
        return self.call(IMPACT, struct.pack("<di", t, arm))

    def quit(self):
        self.send(QUIT)
        status = self.process.wait(timeout=20)
        self.close()
        return status

    def close(self):
        self.parent.close()
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait(timeout=20)
        self.process.stderr.close()


def path_of(law):
    return os.path.join(LAWS, law)


class Describe(unittest.TestCase):
    def test_a_law_describes_its_name_abi_plants_and_parameter_table(self):
        host = Host("good_law.py")
        kind, f = host.receive()
        self.assertEqual(kind, DESCRIBE)
        self.assertEqual(f.text(), "counting")
        abi, plants, count = f.take("<iII")
        self.assertEqual((abi, plants, count), (2, (1 << 2) | (1 << 1), 2))
        self.assertEqual(f.text(), "gain")
        self.assertEqual(f.text(), "rad")
        self.assertEqual(f.take("<3d"), (0.5, 0.0, 2.0))
        self.assertEqual(f.text(), "position per impact seen")
        self.assertEqual(f.text(), "offset")
        self.assertEqual(f.text(), "rad")
        default, low, high = f.take("<3d")
        self.assertTrue(math.isnan(default))
        self.assertEqual((low, high), (-1.0, 1.0))
        self.assertEqual(f.text(), "optional offset (NaN: none)")
        self.assertTrue(f.done())
        self.assertEqual(host.quit(), 0)

    def test_the_class_is_chosen_by_name_when_the_file_holds_several(self):
        host = Host("two_classes.py")
        kind, f = host.receive()
        self.assertEqual(kind, REFUSED)
        name, value, allowed, message = f.text(), f.text(), f.text(), f.text()
        self.assertEqual(name, "")
        self.assertIn(path_of("two_classes.py") + ": several controller classes: Left (line 4), Right (line 9)",
                      message)
        host.close()
        for class_name, right_position in (("Left", 0.0), ("Right", 0.2)):
            host = Host("two_classes.py", class_name)
            kind, f = host.receive()
            self.assertEqual((kind, f.text()), (DESCRIBE, class_name))
            self.assertEqual(host.create()[0], OK)
            self.assertEqual(host.reset()[0], OK)
            kind, f = host.tick(0.5)
            self.assertEqual(kind, COMMAND)
            self.assertEqual(f.take("<6d")[0], right_position)
            self.assertEqual(host.quit(), 0)


class Calls(unittest.TestCase):
    def test_each_call_reaches_the_law_and_each_command_comes_back(self):
        host = Host("good_law.py")
        self.assertEqual(host.receive()[0], DESCRIBE)
        self.assertEqual(host.create(gain="0.75", offset="nan")[0], OK)
        self.assertEqual(host.reset(t0=0.25)[0], OK)
        kind, f = host.tick(1.5)
        self.assertEqual(kind, COMMAND)
        self.assertEqual(f.take("<6d"), (0.0, -0.0, 1.5, 0.25, 2.539, 0.0))
        self.assertTrue(f.done())
        for t in (1.6, 1.7):
            self.assertEqual(host.impact(t)[0], OK)
        kind, f = host.tick(1.8)
        self.assertEqual(f.take("<6d")[:2], (1.5, -1.5))
        self.assertEqual(host.reset(t0=3.0)[0], OK)  # a second run starts afresh
        kind, f = host.tick(3.5)
        self.assertEqual(f.take("<6d")[:4], (0.0, -0.0, 3.5, 3.0))
        self.assertEqual(host.quit(), 0)

    def test_a_list_of_setpoints_needs_one_per_arm(self):
        host = Host("two_classes.py", "Left")
        host.receive()
        host.create()
        host.reset(kind=0, arms=1)
        self.assertEqual(host.call(TICK, struct.pack("<di4d", 0.5, 1, 0, 0, 0, 0))[0], FAILED)
        host.close()

    def test_the_end_of_the_stream_ends_the_host(self):
        host = Host("good_law.py")
        host.receive()
        host.parent.close()
        self.assertEqual(host.process.wait(timeout=20), 0)
        host.process.stderr.close()


class BadInput(unittest.TestCase):
    def refusal(self, law):
        host = Host(law)
        kind, f = host.receive()
        self.assertEqual(kind, REFUSED)
        fields = f.text(), f.text(), f.text(), f.text()
        self.assertTrue(f.done())
        self.assertEqual(host.process.wait(timeout=20), 0)
        host.close()
        return fields

    def failure(self, kind, f):
        self.assertEqual(kind, FAILED)
        message = f.text()
        self.assertTrue(f.done())
        return message

    def test_a_file_that_does_not_parse_is_refused_naming_its_line(self):
        name, _, _, message = self.refusal("does_not_parse.py")
        self.assertEqual(name, "")
        self.assertIn(path_of("does_not_parse.py") + ":5:", message)
        self.assertIn("SyntaxError", message)
        self.assertIn("does not parse", message)

    def test_a_class_without_on_tick_is_refused_naming_the_class_and_the_method(self):
        _, _, _, message = self.refusal("no_on_tick.py")
        self.assertIn(path_of("no_on_tick.py") + ":4 in class Forgetful: no method on_tick", message)

    def test_a_malformed_parameter_table_is_refused_naming_the_entry(self):
        _, _, _, message = self.refusal("bad_table.py")
        self.assertIn(path_of("bad_table.py") + ":4 in class Inverted: parameters[1] ('inverted'): the range "
                      "[3.0, 2.0]", message)

    def test_an_exception_in_on_impact_fails_the_call_naming_file_line_and_method(self):
        host = Host("raises_in_on_impact.py")
        host.receive()
        host.create()
        host.reset()
        message = self.failure(*host.impact(0.5))
        self.assertEqual(message, path_of("raises_in_on_impact.py") +
                         ":6 in on_impact: ZeroDivisionError: float division by zero")
        self.assertEqual(host.tick(0.6)[0], COMMAND)  # the host still answers; the program decides
        self.assertEqual(host.quit(), 0)

    def test_an_exception_in_a_helper_names_its_line_and_the_calling_method(self):
        host = Host("raises_in_helper.py")
        host.receive()
        host.create()
        host.reset()
        self.assertEqual(self.failure(*host.impact(0.5, arm=1)),
                         path_of("raises_in_helper.py") + ":9 in plan (called by on_impact): KeyError: 1")
        self.assertEqual(host.quit(), 0)

    def test_a_wrong_return_type_fails_on_tick_naming_the_method(self):
        host = Host("wrong_return.py")
        host.receive()
        host.create()
        host.reset()
        message = self.failure(*host.tick(0.5))
        self.assertIn(path_of("wrong_return.py") + ":5 in on_tick: it returned a float (0.25), not a "
                      "wiper_control.Command", message)
        self.assertEqual(host.quit(), 0)

    def test_a_blocking_call_answers_where_it_was_on_sigusr1(self):
        host = Host("blocks_in_on_tick.py")
        host.receive()
        host.create()
        host.reset()
        host.send(TICK, struct.pack("<di4d", 0.5, 2, 0, 0, 0, 0))
        time.sleep(0.2)
        host.process.send_signal(signal.SIGUSR1)
        start = time.monotonic()
        message = self.failure(*host.receive())
        self.assertLess(time.monotonic() - start, 0.5)  # the program's grace after its timeout
        self.assertRegex(message, "^" + path_of("blocks_in_on_tick.py") +
                         r":[67] in on_tick: did not return in time: interrupted here$")
        self.assertEqual(host.quit(), 0)

    def test_sigusr1_between_calls_is_ignored(self):
        host = Host("good_law.py")
        host.receive()
        host.create()
        host.process.send_signal(signal.SIGUSR1)
        time.sleep(0.1)
        self.assertEqual(host.reset()[0], OK)
        self.assertEqual(host.quit(), 0)

    def test_a_parameter_the_law_does_not_declare_fails_create(self):
        host = Host("good_law.py")
        host.receive()
        message = self.failure(*host.create(gian="0.5"))
        self.assertIn("parameter gian is not declared by CountingLaw", message)
        host.close()

    def test_a_call_before_create_fails(self):
        host = Host("good_law.py")
        host.receive()
        self.assertIn("reset before CREATE", self.failure(*host.reset()))
        host.close()

    def test_an_unknown_request_ends_the_host_with_a_message(self):
        host = Host("good_law.py")
        host.receive()
        host.send(99)
        self.assertEqual(host.process.wait(timeout=20), 3)
        self.assertIn(b"unknown request type 99", host.process.stderr.read())
        host.close()


if __name__ == "__main__":
    unittest.main()
