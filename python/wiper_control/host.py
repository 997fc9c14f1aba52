"""The Python plugin host: runs one controller class of a law file in this
process and serves the program's calls over the socket it inherited,
speaking the plugin host's wire protocol v2 (wiper_control.protocol).

    python3 -I -B -c BOOTSTRAP --socket N --file LAW.py [--class NAME]

Loading: DESCRIBE (the class's name, parameters and plants) or REFUSED (the
file does not parse, raises while loading, holds no controller class or
several, a class without on_tick, a malformed parameter table). Then CREATE,
RESET, IMPACT, TICK until QUIT or the end of the stream. Whatever a call
raises, and a command of the wrong type, is answered FAILED with the file,
the line and the method. The program sends SIGUSR1 when a call has not
answered within its timeout: it is raised inside the running call, which is
answered FAILED with where it was.

The law's print() goes to standard error: standard output is the program's.
"""

import argparse
import signal
import socket
import sys

from wiper_control import protocol
from wiper_control.controller import PLANTS, Arms, Constants, Impact
from wiper_control.faults import Interrupted, describe_exception
from wiper_control.loading import LoadedLaw, Refusal

CALL_NAMES = {protocol.RESET: "reset", protocol.IMPACT: "on_impact", protocol.TICK: "on_tick"}


class _Calls:
    """Whether the law's code is running (loading, __init__, a call):
    SIGUSR1 interrupts only that, never the host's own reading and writing."""

    running = False


def _law_code(function, *arguments):
    _Calls.running = True
    try:
        return function(*arguments)
    finally:
        _Calls.running = False


def _on_timeout_signal(signum, frame):
    if _Calls.running:
        raise Interrupted()


class CommandError(Exception):
    """on_tick returned something that is not a command."""


def _arm_numbers(values, arm_count, field):
    try:
        numbers = list(values)
    except TypeError:
        raise CommandError(f"its {field} is a {type(values).__name__}, not one number per arm") from None
    if len(numbers) < arm_count or len(numbers) > 2:
        raise CommandError(f"its {field} has {len(numbers)} number(s) for {arm_count} arm(s)")
    out = []
    for value in numbers:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CommandError(f"its {field} holds a {type(value).__name__} ({value!r:.40}), not a number")
        out.append(float(value))
    return out + [0.0] * (2 - len(out))


def command_fields(result, arm_count):
    """A Command (anything with position, velocity and acceleration), or one
    (position, velocity, acceleration) per arm -> three lists of 2 floats."""
    if all(hasattr(result, field) for field in ("position", "velocity", "acceleration")):
        return [_arm_numbers(getattr(result, field), arm_count, field)
                for field in ("position", "velocity", "acceleration")]
    if isinstance(result, (list, tuple)) and len(result) == arm_count and \
            all(isinstance(arm, (list, tuple)) and len(arm) == 3 for arm in result):
        columns = list(zip(*result))
        return [_arm_numbers(column, arm_count, field)
                for column, field in zip(columns, ("position", "velocity", "acceleration"))]
    raise CommandError(f"it returned a {type(result).__name__} ({result!r:.60}), not a wiper_control.Command "
                       "(or one (position, velocity, acceleration) per arm)")


class Host:
    def __init__(self, channel, law):
        self.channel, self.law, self.instance, self.arm_count = channel, law, None, 2

    def _call(self, method, *arguments):
        """The law's method, timed out by SIGUSR1; returns (result, failure message).
        A class without reset or on_impact (no base class) takes them as no-ops."""
        function = getattr(self.instance, method, None)
        if function is None and method != "on_tick":
            return None, None
        try:
            result = _law_code(function, *arguments)
        except BaseException as error:  # noqa: B902 - a law's failure is a reply, never the host's end
            return None, describe_exception(error, self.law.path, method)
        return result, None

    def _reply_done(self, failure):
        self.channel.send(protocol.failed(failure) if failure else protocol.ok())

    def create(self, payload):
        texts = protocol.parse_create(payload)
        try:
            self.instance = _law_code(self.law.create, texts)
        except Refusal as refusal:
            self.channel.send(protocol.failed(str(refusal)))
            return
        except Interrupted:  # the signal came as __init__ returned
            self.channel.send(protocol.failed(f"{self.law.path} in __init__: did not return in time"))
            return
        self.channel.send(protocol.ok())

    def reset(self, payload):
        kind, arms, g, e, theta, d, length, arm_min, arm_max, tick, t0 = protocol.parse_reset(payload)
        self.arm_count = arms
        plant = PLANTS[kind] if 0 <= kind < len(PLANTS) else str(kind)
        constants = Constants(plant, arms, g, e, theta, d, length, arm_min, arm_max, tick)
        self._reply_done(self._call("reset", constants, t0)[1])

    def impact(self, payload):
        t, arm = protocol.parse_impact(payload)
        self._reply_done(self._call("on_impact", Impact(t, arm))[1])

    def tick(self, payload):
        t, arms, position, velocity = protocol.parse_tick(payload)
        result, failure = self._call("on_tick", Arms(t, arms, position, velocity))
        if failure is None:
            try:
                self.channel.send(protocol.command(*command_fields(result, self.arm_count)))
                return
            except CommandError as error:
                line = self.law.cls.on_tick.__code__.co_firstlineno if hasattr(
                    getattr(self.law.cls, "on_tick", None), "__code__") else "?"
                failure = f"{self.law.path}:{line} in on_tick: {error}"
        self.channel.send(protocol.failed(failure))

    def serve(self):
        handlers = {protocol.CREATE: self.create, protocol.RESET: self.reset,
                    protocol.IMPACT: self.impact, protocol.TICK: self.tick}
        while True:
            received = self.channel.receive()
            if received is None:
                return 0
            kind, payload = received
            if kind == protocol.QUIT:
                return 0
            if kind not in handlers:
                raise protocol.ProtocolError(f"unknown request type {kind}")
            if kind != protocol.CREATE and self.instance is None:
                self.channel.send(protocol.failed(f"{self.law.path}: {CALL_NAMES[kind]} before CREATE"))
                continue
            handlers[kind](payload)


def _arguments(argv):
    parser = argparse.ArgumentParser(prog="wiper_control.host", description=__doc__.splitlines()[0])
    parser.add_argument("--socket", type=int, required=True, help="descriptor of the socket to the program")
    parser.add_argument("--file", required=True, help="the law's Python file")
    parser.add_argument("--class", dest="class_name", help="the controller class (if the file holds several)")
    return parser.parse_args(argv)


def main(argv=None):
    options = _arguments(sys.argv[1:] if argv is None else argv)
    # The law's print() must not mix with the program's own output.
    sys.stdout = sys.stderr
    # Ctrl-C is the program's to handle: it ends this process by QUIT or by
    # closing the socket.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGUSR1, _on_timeout_signal)
    channel = protocol.Channel(socket.socket(fileno=options.socket))
    try:
        law = _law_code(LoadedLaw, options.file, options.class_name)
    except Refusal as refusal:
        channel.send(protocol.refused(str(refusal)))
        return 0
    except Interrupted:  # the signal came as loading ended
        channel.send(protocol.refused(f"{options.file}: did not finish loading in time"))
        return 0
    channel.send(protocol.describe(law.name, law.plants, law.parameters))
    try:
        return Host(channel, law).serve()
    except protocol.ProtocolError as error:
        print(f"wiper_control.host: malformed request: {error}", file=sys.stderr)
        return 3
    except (BrokenPipeError, ConnectionResetError):
        return 0


if __name__ == "__main__":
    sys.exit(main())
