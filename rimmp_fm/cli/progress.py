"""Progress on stderr, only on a terminal (rich): the mission graph, deepening, audits.

Each display shows the elapsed time and disappears when its work ends
(``transient``).  Nothing is drawn when stderr is not a terminal or with
``--quiet``: the library calls get ``False``/``None`` then and stay silent.
"""
from __future__ import annotations

import contextlib
import sys
from collections import Counter


def _on_terminal(enabled: bool) -> bool:
    return bool(enabled) and sys.stderr.isatty()


def _progress(*columns):
    from rich.console import Console
    from rich.progress import Progress, TimeElapsedColumn
    return Progress(*columns, TimeElapsedColumn(), console=Console(stderr=True),
                    transient=True)


class PairBar:
    """``show(counts)`` for :class:`rimmp_fm.mission.progress.PairProgress`:
    pairs done out of pairs known, by outcome, and the elapsed time."""

    def __init__(self):
        self._bar = None
        self._task = None

    def _start(self) -> None:
        from rich.progress import BarColumn, MofNCompleteColumn, TextColumn
        self._bar = _progress(
            TextColumn("mission graph"), BarColumn(), MofNCompleteColumn(),
            TextColumn("pruned {task.fields[pruned]}  sat {task.fields[sat]}  "
                       "unsat {task.fields[unsat]}  unknown {task.fields[unknown]}"))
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
    return PairBar() if _on_terminal(enabled) else False


@contextlib.contextmanager
def deepening(enabled: bool):
    """``with deepening(on) as show``: ``show(k, k_max)`` (the ``progress`` argument of
    :func:`rimmp_fm.tmp.plan`) draws the horizon being solved, or None off a terminal."""
    if not _on_terminal(enabled):
        yield None
        return
    from rich.progress import SpinnerColumn, TextColumn
    bar = _progress(SpinnerColumn(), TextColumn("deepening  K = {task.fields[k]} "
                                                "of at most {task.fields[k_max]}"))
    task = bar.add_task("deepening", total=None, k="-", k_max="-")
    with bar:
        yield lambda k, k_max: bar.update(task, k=k, k_max=k_max)


@contextlib.contextmanager
def audit_steps(enabled: bool):
    """``with audit_steps(on) as show``: ``show(done, total, what)`` (the ``progress``
    argument of :func:`rimmp_fm.certify.auditing.auditor.audit`) draws the claims audited so far
    and the one under way, or None off a terminal."""
    if not _on_terminal(enabled):
        yield None
        return
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn
    bar = _progress(TextColumn("audit"), BarColumn(), MofNCompleteColumn(),
                    TextColumn("{task.fields[what]}"))
    task = bar.add_task("audit", total=None, what="")
    with bar:
        yield lambda done, total, what: bar.update(task, completed=done, total=total,
                                                   what=what)
