"""A suite's results as Markdown, spliced into a document between markers.

``rimmp-check bench --suite quick --markdown README.md`` regenerates the
README's benchmark tables in place: the text between

    <!-- bench --suite quick: begin -->
    <!-- bench --suite quick: end -->

is replaced by this run's tables, and nothing else in the file changes.  A
file that does not exist yet is written with the markers around the tables;
an existing file without the markers is refused, so that a typo cannot
overwrite a document.
"""
from __future__ import annotations

import os
import platform
import time
from typing import Sequence

from .suite import SuiteResult, limit_rows

#: the figures of a plan instance that end in a backend name, in the column order
#: of the per-backend table (label, figure key without the backend)
PLAN_COLUMNS = (("(c) fresh / incremental", "fresh/incremental"),
                ("(a) deciding queries, binary s", "deciding_s"),
                ("deepening s", "deepening s"),
                ("(b) deepening / deciding", "deepening/deciding"),
                ("(b') plan process / deciding", "process/deciding"),
                ("(b') CPU", "process/deciding cpu"),
                ("(b') start-up / deciding CPU", "start-up/deciding cpu"),
                ("rimmp call s", "rimmp_call_s"),
                ("(d) rimmp call / binary", "rimmp call/binary"))
BACKENDS = ("z3", "cvc5", "yices")


def begin_marker(suite: str) -> str:
    return f"<!-- bench --suite {suite}: begin -->"


def end_marker(suite: str) -> str:
    return f"<!-- bench --suite {suite}: end -->"


def _row(cells: Sequence[str]) -> str:
    return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    return [_row(header), _row(["---"] * len(header)), *(_row(r) for r in rows)]


def _split(figure: str) -> tuple[str, str | None]:
    """``"deepening s z3"`` -> (``"deepening s"``, ``"z3"``); no backend -> (figure, None)."""
    head, _, last = figure.rpartition(" ")
    return (head, last) if head and last in BACKENDS else (figure, None)


def render(res: SuiteResult, suite: str, *, load: tuple[float, float, float] | None = None,
           when: str | None = None) -> str:
    """The cells table and the limit figures of ``res`` as Markdown (no markers).

    ``load``: the load averages at the start of the run (they say how busy the
    machine was; read ratios within one run, not absolute seconds)."""
    from .._version import __version__
    when = when or time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    la = "" if load is None else f", load average {load[0]:.1f} at the start"
    out = [f"`rimmp-check bench --suite {suite}`: rimmp-fm {__version__}, Python "
           f"{platform.python_version()}, {os.cpu_count()} CPUs{la}, {when}; "
           f"{res.seconds:.0f} s in all.", ""]
    rows = []
    for c in res.cells:
        d = c.as_dict(res.best(c))
        rows.append([c.instance, c.backend, c.variant, c.status, str(d["k"]), d["median_s"],
                     d["ratio_to_best"], d["peak_mb"]])
    out += _table(["instance", "backend", "variant", "status", "K", "median s", "× best",
                   "peak MB"], rows)
    per_backend: dict[tuple[str, str], dict[str, str]] = {}
    other: list[tuple[str, str, str]] = []
    for inst, fig, val in limit_rows(res):
        head, backend = _split(fig)
        keys = {k for _, k in PLAN_COLUMNS}
        if backend is not None and head in keys:
            per_backend.setdefault((inst, backend), {})[head] = val
        elif backend is None or not head.startswith("binary_"):
            other.append((inst, fig, val))
    if per_backend:
        out += ["", "Limit figures of the planning instances, per backend:", ""]
        out += _table(["instance", "backend", *(label for label, _ in PLAN_COLUMNS)],
                      [[inst, b, *(vals.get(k, "—") for _, k in PLAN_COLUMNS)]
                       for (inst, b), vals in per_backend.items()])
    if other:   # one row per instance: its figures side by side
        grouped: dict[str, list[str]] = {}
        for inst, fig, val in other:
            grouped.setdefault(inst, []).append(f"{fig} {val}")
        out += ["", "The other figures (missions, games, audit, unsat certificates, simulation, whole commands), per instance:", ""]
        out += _table(["instance", "figures"], [[i, " · ".join(fs)] for i, fs in grouped.items()])
    return "\n".join(out) + "\n"


def splice(document: str | None, suite: str, block: str) -> str:
    """``document`` with the text between ``suite``'s markers replaced by ``block``;
    ``None`` (no document yet) gives the block between markers.  Raises
    :class:`ValueError` when the markers are missing, repeated or out of order."""
    b, e = begin_marker(suite), end_marker(suite)
    if document is None:
        return f"{b}\n{block}{e}\n"
    if document.count(b) != 1 or document.count(e) != 1:
        raise ValueError(f"needs exactly one '{b}' and one '{e}' line (found "
                         f"{document.count(b)} and {document.count(e)})")
    i, j = document.index(b), document.index(e)
    if j < i:
        raise ValueError(f"'{e}' comes before '{b}'")
    return document[:i + len(b)] + "\n" + block + document[j:]
