"""The progress bar of mission graph construction (rich, on stderr, only on a terminal)."""
from __future__ import annotations

import sys
from collections import Counter


class PairBar:
    """``show(counts)`` for :class:`rimmp_fm.mission.progress.PairProgress`."""

    def __init__(self):
        self._bar = None
        self._task = None

    def _start(self) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn
        self._bar = Progress(
            TextColumn("mission graph"), BarColumn(), MofNCompleteColumn(),
            TextColumn("pruned {task.fields[pruned]}  sat {task.fields[sat]}  "
                       "unsat {task.fields[unsat]}  unknown {task.fields[unknown]}"),
            console=Console(stderr=True), transient=True)
        self._task = self._bar.add_task("pairs", total=0, pruned=0, sat=0, unsat=0, unknown=0)
        self._bar.start()

    def __call__(self, c: "Counter | None") -> None:
        if c is None:
            if self._bar is not None:
                self._bar.stop()
                self._bar = None
            return
        if self._bar is None:
            self._start()
        done = c["pruned"] + c["sat"] + c["unsat"] + c["unknown"]
        self._bar.update(self._task, completed=done, total=c["pairs"], pruned=c["pruned"],
                         sat=c["sat"], unsat=c["unsat"], unknown=c["unknown"])


def pair_bar(enabled: bool):
    """The ``progress`` argument of synthesize/certify: a bar on a terminal, else False."""
    return PairBar() if enabled and sys.stderr.isatty() else False
