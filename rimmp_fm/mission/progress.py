"""The progress bar of mission graph construction (rich, on stderr).

It shows the (state, state) pairs done out of those known so far, and how many
were pruned by the relaxation, found SAT, UNSAT or unknown by ITMP.  It is
off unless asked for and stderr is a terminal.
"""
from __future__ import annotations

import sys
from collections import Counter


class PairProgress:
    """Counts pair outcomes and, when enabled, draws them with rich."""

    def __init__(self, enabled: bool = False):
        self.counts: Counter = Counter()
        self._bar = None
        self._task = None
        if enabled and sys.stderr.isatty():
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn
            self._bar = Progress(
                TextColumn("mission graph"), BarColumn(), MofNCompleteColumn(),
                TextColumn("pruned {task.fields[pruned]}  sat {task.fields[sat]}  "
                           "unsat {task.fields[unsat]}  unknown {task.fields[unknown]}"),
                console=Console(stderr=True), transient=True)
            self._task = self._bar.add_task("pairs", total=0, pruned=0, sat=0, unsat=0, unknown=0)

    def __enter__(self):
        if self._bar is not None:
            self._bar.start()
        return self

    def __exit__(self, *exc):
        if self._bar is not None:
            self._bar.stop()

    def _refresh(self, advance: int = 0) -> None:
        if self._bar is not None:
            c = self.counts
            self._bar.update(self._task, advance=advance, total=c["pairs"],
                             pruned=c["pruned"], sat=c["sat"], unsat=c["unsat"],
                             unknown=c["unknown"])

    def add_pairs(self, total: int, pruned: int) -> None:
        """A layer brought ``total`` new pairs of which ``pruned`` need no ITMP call."""
        self.counts["pairs"] += total
        self.counts["pruned"] += pruned
        self._refresh(advance=pruned)

    def done(self, status: str) -> None:
        """One ITMP call finished with ``status``."""
        self.counts[status] += 1
        self._refresh(advance=1)
