"""Stopping cleanly on SIGINT (Ctrl-C) and SIGTERM.

Python turns SIGINT into KeyboardInterrupt but lets SIGTERM kill the process at once, so no
``finally`` runs: worker processes are orphaned, temporary folders stay, nothing is written.
:class:`Signals` makes both raise :class:`Interrupted` (a KeyboardInterrupt), and while code runs
inside :meth:`Signals.deferred` it only records the first signal, so that a run can stop at its
next step and keep what it computed (a second signal raises at once). The exit status of a
command stopped this way is ``128 + signum``: 130 for SIGINT, 143 for SIGTERM.
"""

from __future__ import annotations

import contextlib
import functools
import signal
import sys

__all__ = ["Interrupted", "Signals"]

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM (``signum``) stopped the work; ``where`` says what was kept."""

    def __init__(self, signum: int, where: str = ""):
        super().__init__(signum, where)
        self.signum, self.where = signum, where

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


def _quiet_interrupt(previous_hook, unraisable) -> None:
    """An Interrupted that Python could not raise is kept in :attr:`Signals.received`: no
    "Exception ignored" traceback for it; anything else goes to the previous hook."""
    if not isinstance(unraisable.exc_value, Interrupted):
        previous_hook(unraisable)


class Signals:
    """The SIGINT and SIGTERM handler of a command (install it with :meth:`installed`)."""

    def __init__(self):
        self.received: int | None = None
        self.deferring = False
        self._depth = 0  # nested installations: the outermost one starts afresh

    def _handler(self, signum, frame) -> None:
        first = self.received is None
        if first:
            self.received = signum
        if not (self.deferring and first):
            raise Interrupted(self.received)

    @contextlib.contextmanager
    def installed(self):
        """Handle SIGINT and SIGTERM (main thread only) until the block ends. A nested
        installation keeps a signal already received: the raise of its handler can be swallowed
        (Python ignores an exception raised in a weakref callback or a finaliser, e.g. in the
        import system's module locks), and the next :meth:`check` still stops."""
        if self._depth == 0:
            self.received = None
        self._depth += 1
        previous = {s: signal.signal(s, self._handler) for s in STOP_SIGNALS}
        previous_hook = sys.unraisablehook
        sys.unraisablehook = functools.partial(_quiet_interrupt, previous_hook)
        try:
            yield self
        finally:
            self._depth -= 1
            sys.unraisablehook = previous_hook
            for s, handler in previous.items():
                signal.signal(s, handler)

    @contextlib.contextmanager
    def deferred(self):
        """Only record a first signal inside the block (see :meth:`check`)."""
        before, self.deferring = self.deferring, True
        try:
            yield
        finally:
            self.deferring = before

    @property
    def name(self) -> str | None:
        return None if self.received is None else signal.Signals(self.received).name

    def check(self, where: str = "") -> None:
        """Raise :class:`Interrupted` if a signal was received."""
        if self.received is not None:
            raise Interrupted(self.received, where)
