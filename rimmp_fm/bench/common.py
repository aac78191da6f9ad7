"""What the bench suite and its figures share: a measurement run in a forked child,
and the record of one instance's limit figures.

Its own module so that the figures (:mod:`.audit_figure`, :mod:`.game_figure`,
:mod:`.sim_figure`) need not import :mod:`.suite`, which imports them.
"""
from __future__ import annotations

import os
import shutil
import sys
from dataclasses import dataclass, field
from typing import Callable


@dataclass
class Limits:
    """The limit figures of one instance (see the module doc); None where not measured."""

    instance: str
    kind: str
    figures: dict = field(default_factory=dict)


def forked(fn: Callable, *args, timeout: float | None = None):
    """``fn(*args)`` in a forked child: (value, seconds, peak MB) or raises its error
    (RuntimeError; also when ``timeout`` seconds pass first: the child is killed).
    ``fn`` returns a dict; its ``"seconds"``, if any, is the time reported."""
    import multiprocessing as mp
    import pickle
    ctx = mp.get_context("fork")
    r, w = ctx.Pipe(duplex=False)

    def child():
        import resource
        try:
            out = fn(*args)
            dt = out.pop("seconds", 0.0)
            peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
            w.send(("ok", out, dt, peak))
        except BaseException as e:  # reported to the parent, never lost
            try:
                w.send(("error", f"{type(e).__name__}: {e}", 0.0, None))
            except (pickle.PicklingError, OSError):
                pass
        finally:
            w.close()
            os._exit(0)
    p = ctx.Process(target=child)
    p.start()
    w.close()
    try:
        if r.poll(timeout):
            kind, out, dt, peak = r.recv()
        else:
            kind, out, dt, peak = "error", f"over {timeout:g} s", 0.0, None
            p.kill()
    except EOFError:
        kind, out, dt, peak = "error", f"the cell's process died (exit {p.exitcode})", 0.0, None
    p.join()
    if kind == "error":
        raise RuntimeError(out)
    return out, dt, peak


__all__ = ["Limits", "forked", "binary", "compile_bytecode"]


#: the solver binaries figures (a), (b') and (d) run, per backend
BINARIES = {"z3": ("z3",), "yices": ("yices-smt2",), "cvc5": ("cvc5",)}


def timed(argv: list[str], timeout: float | None
          ) -> tuple[float, float, "subprocess.CompletedProcess[str]"]:
    """(wall s, CPU s of the child and its children, the completed process) of one
    whole process (``RUSAGE_CHILDREN``: a solver's own processes count)."""
    import resource
    import subprocess
    import time
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run = subprocess.run(argv, capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, run


def binary(backend: str) -> str | None:
    """The path of ``backend``'s solver binary (the venv's first, then PATH), or None."""
    for name in BINARIES.get(backend, ()):
        here = os.path.join(os.path.dirname(sys.executable), name)
        if os.path.isfile(here) and os.access(here, os.X_OK):
            return here
        found = shutil.which(name)
        if found:
            return found
    return None


def compile_bytecode() -> bool:
    """Write the package's up-to-date ``.pyc`` files before a whole process is timed.

    An installed wheel has them from ``pip install``; an editable checkout gets them
    on its first run, except where ``PYTHONDONTWRITEBYTECODE`` is set: there every
    edited module was compiled again in every timed process (about 60 ms of ``parse``
    after an edit of the spec language), a cost no user pays twice.  False when the
    package directory cannot be written (then nothing is compiled and nothing fails)."""
    import compileall
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        return bool(compileall.compile_dir(root, quiet=2))
    except OSError:
        return False
