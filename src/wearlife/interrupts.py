"""SIGINT and SIGTERM while a command runs: raised as exceptions, never lost.

:func:`handling` (the command line's boundary holds it around a command) installs handlers
that record the signal and raise :class:`KeyboardInterrupt` (SIGINT) or :class:`Terminated`
(SIGTERM) at the next Python instruction, so the output folder's clean-up
(:func:`wearlife.outdir.claim_output`) runs for both. A signal that lands where Python cannot
raise (a callback of compiled code or a finaliser, such as numba writing its object cache)
stays recorded, and Python's report of it ("Exception ignored in ...", with a traceback) is
kept off the terminal; :func:`raise_pending` raises it again before a command reports
success, so an interrupted command never ends with its results written and status 0.
"""

from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType

#: Exit status of a command ended by SIGTERM (128 + 15).
TERMINATED = 128 + signal.SIGTERM


class Terminated(BaseException):
    """SIGTERM arrived while a command ran (a ``BaseException``, like ``KeyboardInterrupt``)."""


_received: list[int] = []


def _raise(signum: int) -> None:
    if signum == signal.SIGTERM:
        raise Terminated("terminated")
    raise KeyboardInterrupt


def _handler(signum: int, frame: FrameType | None) -> None:
    _received.append(signum)
    _raise(signum)


def _quiet_unraisable(previous):
    """An unraisable-exception hook that drops the interrupts :func:`_handler` recorded."""

    def hook(unraisable) -> None:
        if _received and isinstance(unraisable.exc_value, (Terminated, KeyboardInterrupt)):
            return  # recorded: raise_pending raises it where Python can
        previous(unraisable)

    return hook


def raise_pending() -> None:
    """Raise the interrupt recorded by the handlers, if any (see the module docstring)."""
    if _received:
        _raise(_received[-1])


@contextmanager
def handling() -> Iterator[None]:
    """Raise SIGINT and SIGTERM as exceptions inside the block (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _received.clear()
    previous = {s: signal.signal(s, _handler) for s in (signal.SIGINT, signal.SIGTERM)}
    previous_hook = sys.unraisablehook
    sys.unraisablehook = _quiet_unraisable(previous_hook)
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        sys.unraisablehook = previous_hook
        _received.clear()
