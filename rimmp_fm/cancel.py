"""Cancellation shared by every layer: who to tell when the user interrupts.

A leaf module (it imports nothing of rimmp-fm).  Code that blocks in native
code or in other processes registers how to stop it: :func:`track` an object
with an ``interrupt()`` method (a ``z3.Context``), or :func:`on_cancel` a
callable (terminate a process pool, cancel dask futures).  The command line
calls :func:`cancel` from its signal watchdog thread; every registered stop
runs once, and :func:`check` raises :class:`Interrupted` from then on, so a
loop that polls it never starts new work after an interrupt.

Nothing here catches signals: that is the CLI's job (``rimmp_fm.cli.interrupt``).
A library caller that never calls :func:`cancel` sees no change.
"""
from __future__ import annotations

import signal
import threading
import weakref
from typing import Callable

_LOCK = threading.Lock()
_NATIVE: "weakref.WeakSet" = weakref.WeakSet()
_HOOKS: dict[int, Callable[[], None]] = {}
_NEXT = [0]
_SIGNAL: list[int] = []


class Interrupted(KeyboardInterrupt):
    """The run was stopped by a signal (SIGINT or SIGTERM); nothing it computed is an answer."""

    def __init__(self, signum: int = signal.SIGINT):
        super().__init__(signum)
        self.signum = int(signum)

    def __str__(self) -> str:
        return signal.Signals(self.signum).name


def track(obj) -> None:
    """Call ``obj.interrupt()`` on cancellation (held weakly: it may be collected first)."""
    with _LOCK:
        _NATIVE.add(obj)
    if _SIGNAL:  # created after the interrupt: stop it at once
        _safe(obj.interrupt)


def on_cancel(fn: Callable[[], None]) -> Callable[[], None]:
    """Register ``fn`` to run on cancellation; returns a function that unregisters it."""
    with _LOCK:
        _NEXT[0] += 1
        key = _NEXT[0]
        _HOOKS[key] = fn
    if _SIGNAL:
        _safe(fn)

    def remove() -> None:
        with _LOCK:
            _HOOKS.pop(key, None)
    return remove


def cancel(signum: int = signal.SIGINT) -> None:
    """Stop everything registered (callable from any thread; idempotent per object)."""
    with _LOCK:
        if not _SIGNAL:
            _SIGNAL.append(int(signum))
        natives = list(_NATIVE)
        hooks = list(_HOOKS.values())
    for obj in natives:
        _safe(obj.interrupt)
    for fn in hooks:
        _safe(fn)


def cancelled() -> int | None:
    """The signal that cancelled the run, or None."""
    return _SIGNAL[0] if _SIGNAL else None


def check() -> None:
    """Raise :class:`Interrupted` if the run was cancelled."""
    if _SIGNAL:
        raise Interrupted(_SIGNAL[0])


def reset() -> None:
    """Forget a cancellation (tests that call the CLI in-process several times)."""
    with _LOCK:
        _SIGNAL.clear()


_SOLE_HANDLER: list[bool] = []


def take_signals() -> None:
    """Say that this process handles SIGINT itself (the command line does): the native
    solvers made from now on must not catch it (z3's ``ctrl_c`` would turn it into a
    silent "unknown").  A library caller that never says so keeps z3's default."""
    _SOLE_HANDLER[:] = [True]


def signals_taken() -> bool:
    """Whether :func:`take_signals` was called in this process (or before a fork)."""
    return bool(_SOLE_HANDLER)


def _safe(fn) -> None:
    try:
        fn()
    except Exception:  # a stop that fails must not keep the others from running
        pass


__all__ = ["Interrupted", "track", "on_cancel", "cancel", "cancelled", "check", "reset",
           "take_signals", "signals_taken"]
