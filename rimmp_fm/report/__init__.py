"""The reviewer's report: one self-contained HTML page per certificate bundle.

Made by running the audit (:mod:`rimmp_fm.certify.auditing.auditor`) and drawing what
it checked: the verdicts, what they rest on, every plan and the strategy.  It
never copies the bundle's own words (README, claim sentences) as authority.
"""
from __future__ import annotations

from .collect import AuditOptions, Evidence, collect


def build_report(bundle_dir, *, options: AuditOptions = AuditOptions(),
                 argv: list[str] | None = None, result=None,
                 seconds: float | None = None) -> tuple[str, Evidence]:
    """(the page's HTML, the evidence it was made from; ``evidence.exit_code`` is the
    audit's).  ``result``: an audit already run with ``options`` (``audit --html``);
    otherwise the audit is run here."""
    from .page import render
    ev = collect(bundle_dir, options=options, argv=argv, result=result, seconds=seconds)
    return render(ev), ev


__all__ = ["build_report", "AuditOptions", "Evidence", "collect"]
