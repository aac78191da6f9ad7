"""The audit's solver re-runs on the page: per claim, the K range re-run, the
solvers with this run's versions, and the wall time each took.

Everything comes from the audit's ``reruns`` (``AuditResult.to_json()``), one
entry per re-run job (a refuted pair is a job of its own); the versions are
those of the run that made the page.  Times are informational: measured, not
checked, and never part of a verdict.
"""
from __future__ import annotations

from html import escape
from typing import Any

from .collect import Evidence


def for_claim(ev: Evidence, claim: str, statement: str) -> list[dict[str, Any]]:
    """The re-run entries of one claim part (its claim id and statement)."""
    return [r for r in ev.audit.get("reruns") or []
            if isinstance(r, dict) and r.get("claim") == claim
            and r.get("statement") == statement]


def _k_range(r: dict[str, Any]) -> str:
    lo, hi = (list(r.get("k_range") or []) + [None, None])[:2]
    if not isinstance(lo, int) or not isinstance(hi, int) or hi < lo:
        return "no K"
    return f"K = {lo}..{hi}"


def _solvers(r: dict[str, Any], versions: dict[str, str]) -> str:
    return " and ".join(f"{s} {versions.get(s, '(version unknown)')}"
                        for s in r.get("solvers") or ()) or "no solver"


def _seconds(rs: list[dict[str, Any]]) -> float:
    return sum(float(r.get("seconds") or 0.0) for r in rs)


def words(rs: list[dict[str, Any]], versions: dict[str, str]) -> str:
    """One claim part's re-runs in a line: ``K = 0..9 on z3 V and cvc5 W: 1.2 s``
    (refuted pairs: how many, each's K range, the total time)."""
    if not rs:
        return ""
    first = rs[0]
    many = f"{len(rs)} re-runs, each " if len(rs) > 1 else ""
    return (f"{many}{_k_range(first)} on {_solvers(first, versions)}: "
            f"{_seconds(rs):.2f} s wall{' in all' if len(rs) > 1 else ''}")


def cell(ev: Evidence, claim: str, statement: str) -> str:
    """The re-run line of a claim row (empty when the audit re-ran nothing for it)."""
    rs = for_claim(ev, claim, statement)
    if not rs:
        return ""
    return (f'<div class="rerun" data-seconds="{_seconds(rs):.6f}">re-run by this audit: '
            f'{escape(words(rs, ev.versions))}</div>')


def table(ev: Evidence) -> str:
    """The provenance's table of every re-run job, with its time."""
    rs = [r for r in ev.audit.get("reruns") or [] if isinstance(r, dict)]
    if not rs:
        return ""
    rows = "".join(
        f'<tr class="rerun-row" data-claim="{escape(str(r.get("claim")))}" '
        f'data-seconds="{float(r.get("seconds") or 0.0):.6f}">'
        f'<td>{escape(str(r.get("claim")))}</td>'
        f'<td>{escape(str(r.get("statement")))}'
        f'{escape(" (pair " + str(r["pair"]) + ")") if r.get("pair") is not None else ""}</td>'
        f'<td>{escape(_k_range(r))}</td><td>{escape(_solvers(r, ev.versions))}</td>'
        f'<td>{float(r.get("seconds") or 0.0):.2f} s</td></tr>' for r in rs)
    return ('<details class="reruns" open><summary>solver re-runs of this audit '
            f'({len(rs)}, {_seconds(rs):.1f} s wall in all; times are informational)</summary>'
            '<table class="reruns"><thead><tr><th>claim</th><th>statement</th><th>K range</th>'
            f'<th>solvers (this audit)</th><th>time</th></tr></thead><tbody>{rows}</tbody>'
            '</table></details>')


__all__ = ["cell", "for_claim", "table", "words"]
