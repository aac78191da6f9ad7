"""Ctrl-C and SIGTERM: stop every command within about a second, leave nothing behind.

:class:`SignalGuard` installs handlers for SIGINT and SIGTERM around a command:

- the Python-level handler only records the signal: an exception raised at an
  arbitrary bytecode (inside ``z3.Context.__init__``, a ``__del__``) corrupts
  z3's reference counts and can abort the process;
- a watchdog thread woken through :func:`signal.set_wakeup_fd` runs, at the
  moment the signal arrives, :func:`rimmp_fm.cancel.cancel` (``z3.Context.interrupt``
  of every live z3 session, the pool and dask hooks) and terminates every child
  process (worker processes, the yices and lemma-solver processes).  The main
  thread then stops at the next safe point: a z3 check returns "canceled" and
  :func:`rimmp_fm.cancel.check` raises :class:`~rimmp_fm.cancel.Interrupted`,
  a pool whose workers were stopped raises, every runner polls ``check``;
- if the main thread has not unwound after ``grace`` seconds, the watchdog runs
  the registered emergency clean-ups (temporary bundle directories), kills the
  remaining children and ends the process with the same exit code.

Either way, before the process exits every child process is ended and reaped
(:func:`end_children`, repeated until none is left), one line says what was
interrupted and the exit code is 130 (SIGINT) or 143 (SIGTERM).  z3's own Ctrl-C handler (``ctrl_c``), which would turn the
signal into a silent "unknown" answer, is switched off in every z3 session the
command makes (:func:`rimmp_fm.cancel.take_signals`).
"""
from __future__ import annotations

import os
import signal
import threading
from typing import Callable

from .. import cancel

_CLEANUPS: dict[int, Callable[[], None]] = {}
_LOCK = threading.Lock()
_SAID: list[bool] = []


def add_cleanup(fn: Callable[[], None]) -> Callable[[], None]:
    """Run ``fn`` if the process must be ended hard; returns the remover."""
    key = id(fn)
    with _LOCK:
        _CLEANUPS[key] = fn

    def remove() -> None:
        with _LOCK:
            _CLEANUPS.pop(key, None)
    return remove


def run_cleanups() -> None:
    with _LOCK:
        fns = list(_CLEANUPS.values())
        _CLEANUPS.clear()
    for fn in fns:
        try:
            fn()
        except Exception:
            pass


def reset() -> None:
    """Forget that the interrupt line was printed (in-process callers of ``main``)."""
    with _LOCK:
        _SAID.clear()


def exit_code(signum: int) -> int:
    return 128 + int(signum)


def say_interrupted(signum: int, what) -> None:
    """The one line (printed once per process, whichever path gets here first)."""
    with _LOCK:
        if _SAID:
            return
        _SAID.append(True)
    if callable(what):
        what = what()
    name = signal.Signals(signum).name
    msg = f"rimmp-check: interrupted by {name}: {what}; no answer was given\n"
    try:
        os.write(2, msg.encode("ascii", "replace"))
    except OSError:
        pass


def children(recursive: bool = True) -> list:
    try:
        import psutil
        return psutil.Process().children(recursive=recursive)
    except Exception:  # pragma: no cover - psutil comes with dask.distributed
        return []


def kill_children(grace: float = 0.3) -> None:
    """SIGTERM every descendant, then SIGKILL those still alive after ``grace`` s."""
    procs = children()
    if not procs:
        return
    import psutil
    for p in procs:
        try:
            p.terminate()
        except psutil.Error:
            pass
    _, alive = psutil.wait_procs(procs, timeout=grace)
    for p in alive:
        try:
            p.kill()
        except psutil.Error:
            pass
    psutil.wait_procs(alive, timeout=grace)


def end_children(grace: float = 0.3, rounds: int = 20) -> None:
    """Before the CLI exits on a signal: every descendant ended *and reaped*, again until
    none is left.  A process may be started while the first ones die (a lemma solver the
    main thread had already launched, a pool's replacement worker), so one sweep is not
    enough; waiting on them (``psutil.wait_procs``) reaps them, so none is left for init."""
    for _ in range(rounds):
        if not children():
            return
        kill_children(grace)


_EARLY: list[int] = []


def _early_handler(signum, frame) -> None:
    if not _EARLY:
        _EARLY.append(signum)


def install_early(pending: list[int] | None = None) -> Callable[[], None]:
    """Record SIGINT/SIGTERM from the start of ``main`` until :class:`SignalGuard` acts;
    returns the function that puts the previous handlers back.  ``pending``: a list
    an earlier handler records signals in (the console script's); read after this
    handler is installed, so a signal that came before is not lost."""
    _EARLY.clear()
    if threading.current_thread() is not threading.main_thread():
        return lambda: None
    old = {s: signal.signal(s, _early_handler) for s in (signal.SIGINT, signal.SIGTERM)}
    if pending and not _EARLY:
        _EARLY.append(pending[0])

    def restore() -> None:
        for s, h in old.items():
            signal.signal(s, h)
    return restore


def _name_thread(name: bytes) -> None:
    """Name the calling thread: its ``comm`` file is what ``prctl(PR_SET_NAME)`` sets, and
    writing it spares every command the import of ctypes (Linux >= 3.17; else prctl)."""
    try:
        with open("/proc/thread-self/comm", "wb") as fh:
            fh.write(name)
        return
    except OSError:
        pass
    try:
        import ctypes
        ctypes.CDLL(None).prctl(15, name, 0, 0, 0)  # PR_SET_NAME (Linux)
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        pass


class SignalGuard:
    """Context manager: SIGINT/SIGTERM -> Interrupted, watchdog, hard stop after ``grace``."""

    def __init__(self, what: str, grace: float = 0.8):
        self.what = what
        self.grace = grace
        self._done = threading.Event()
        self._old: dict = {}
        self._fds: tuple[int, int] | None = None
        self._old_wakeup = -1
        self.signum: int | None = None

    def _handler(self, signum, frame):
        if self.signum is None:
            self.signum = signum
            self._wake(signum)  # a signal that came before the wakeup fd was set

    def _wake(self, signum: int) -> None:
        try:
            os.write(self._fds[1], bytes([signum]))
        except (OSError, TypeError):
            pass

    def __enter__(self):
        if threading.current_thread() is not threading.main_thread():
            return self
        r, w = os.pipe()
        os.set_blocking(w, False)
        self._fds = (r, w)
        for s in (signal.SIGINT, signal.SIGTERM):
            self._old[s] = signal.signal(s, self._handler)
        self._old_wakeup = signal.set_wakeup_fd(w, warn_on_full_buffer=False)
        threading.Thread(target=self._watch, name="rimmp-watchdog", daemon=True).start()
        if _EARLY:  # a signal came while the command was starting: it must not start
            cancel.cancel(_EARLY[0])
            self._handler(_EARLY[0], None)
        return self

    def _watch(self) -> None:
        _name_thread(b"rimmp-watchdog")  # visible in /proc/PID/task/*/comm
        r = self._fds[0]
        try:
            data = os.read(r, 1)
        except OSError:
            return
        if not data or self._done.is_set():
            os.close(r)
            return
        signum = data[0]
        if signum not in (signal.SIGINT, signal.SIGTERM):
            signum = signal.SIGINT
        cancel.cancel(signum)
        kill_children()
        if self._done.wait(self.grace):
            return
        # the main thread is stuck in native code: clean up and leave from here
        run_cleanups()
        end_children(grace=0.1)
        say_interrupted(signum, self.what)
        os._exit(exit_code(signum))

    def __exit__(self, *exc):
        self._done.set()
        if self._fds is None:
            return None
        signal.set_wakeup_fd(self._old_wakeup)
        for s, h in self._old.items():
            signal.signal(s, h)
        r, w = self._fds
        try:
            os.write(w, b"\0")  # wake the watchdog so it ends
        except OSError:
            pass
        os.close(w)
        return None


__all__ = ["SignalGuard", "add_cleanup", "run_cleanups", "say_interrupted", "kill_children",
           "end_children",
           "exit_code"]
