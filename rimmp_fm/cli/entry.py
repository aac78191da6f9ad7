"""The ``rimmp-check`` console script: Ctrl-C is handled from the first line.

Importing the command line (argument parser, output, commands) takes a tenth
of a second or more; a SIGINT or SIGTERM in that time used to end in a
``KeyboardInterrupt`` traceback.  This module, the script's entry point,
imports nothing but :mod:`signal` and :mod:`sys`, and :func:`run` records the
signals first; it then imports :mod:`.main` and hands a signal that came
meanwhile to :func:`.main.main`, which answers with its one line and 130 or
143.  (Only a signal during the interpreter's own start-up, before this module
runs, is still Python's to report.)  Before that import it pauses the cyclic
garbage collector for the start-up (:func:`.common.pause_collector`; the loader
turns it back on).
"""
from __future__ import annotations

import signal
import sys

_SEEN: list[int] = []


def _record(signum, frame) -> None:
    if not _SEEN:
        _SEEN.append(signum)


def run() -> int:
    """``rimmp-check ARGS``: :func:`.main.main` with the signals seen while starting."""
    # first, before the heavy import (installed here, not at import time, so that
    # importing this module, say in a test, leaves the process's handlers alone)
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, _record)
    from .common import pause_collector
    pause_collector()   # until the spec is loaded (common.end_start_up)
    from .main import main
    code = main(pending=_SEEN)
    # The answer is printed and every child reaped; a signal from here on is recorded
    # and ignored, as it was since main() put _record back.  But the interpreter's
    # teardown resets every Python-level handler to the default action, so a Ctrl-C in
    # that last moment would kill the process (exit -2, not 0 or 130): ignored signals
    # it leaves alone.
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, signal.SIG_IGN)
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(run())
