"""Where a law went wrong, as one line: `FILE:LINE in FUNCTION: Type: message`,
the line being the innermost one of the law's own file in the traceback
(a helper module it imports is named after it)."""

import os
import traceback

# The frame of the SIGUSR1 handler that raised Interrupted is the host's, not the law's.
_HOST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "host.py")


class Interrupted(BaseException):
    """Raised inside a call that did not answer in time (the program's SIGUSR1)."""


def describe_exception(error, path, call):
    frames = [f for f in traceback.extract_tb(error.__traceback__) if f.filename != _HOST]
    own = [f for f in frames if f.filename == path]
    deeper = frames[-1] if frames else None
    if isinstance(error, Interrupted):
        what = "did not return in time: interrupted here"
    else:
        text = str(error)
        what = type(error).__name__ + (f": {text}" if text else "")
    if not own:
        return f"{path} in {call}: {what}"
    at = own[-1]
    where = f"{path}:{at.lineno} in {at.name}"
    if at.name != call:
        where += f" (called by {call})"
    if deeper is not None and deeper.filename != path and not deeper.filename.startswith("<"):
        where += f", in {deeper.filename}:{deeper.lineno} in {deeper.name}"
    return f"{where}: {what}"
