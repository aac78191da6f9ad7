"""The progress of mission graph construction, as counts (this package never prints).

:class:`PairProgress` counts the (state, state) pairs known so far, how many
were pruned by the relaxation and how many ITMP found SAT, UNSAT or unknown.
``show`` is what draws them: ``False``/``True`` draw nothing (a library call
stays silent), a callable ``show(counts)`` is called after every change and
``show(None)`` at the end.  The command line passes its rich progress bar
(:class:`rimmp_fm.cli.progress.PairBar`).
"""
from __future__ import annotations

from collections import Counter
from typing import Callable

Show = Callable[["Counter | None"], None]


class PairProgress:
    """Counts pair outcomes and hands them to ``show`` (if callable)."""

    def __init__(self, show: "bool | Show" = False):
        self.counts: Counter = Counter()
        self._show = show if callable(show) else None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self._show is not None:
            self._show(None)

    def _refresh(self) -> None:
        if self._show is not None:
            self._show(self.counts)

    def add_pairs(self, total: int, pruned: int) -> None:
        """A layer brought ``total`` new pairs of which ``pruned`` need no ITMP call."""
        self.counts["pairs"] += total
        self.counts["pruned"] += pruned
        self._refresh()

    def done(self, status: str) -> None:
        """One ITMP call finished with ``status``."""
        self.counts[status] += 1
        self._refresh()
