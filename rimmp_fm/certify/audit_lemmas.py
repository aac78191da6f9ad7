"""The lemma part of the audit (:mod:`.auditor` step 5).

The bundle's lemmas must be exactly the statements rimmp-fm derives from the
re-loaded spec (so no lemma was swapped for an easier one; compared when the
bundle comes from this tool version), every scope must have its claim with
the status results.json gives, and each ``.smt2`` re-runs on the solvers,
each reading the text with its own parser: a lemma recorded as discharged
must be discharged again.
"""
from __future__ import annotations

from .._version import __version__
from ..check.lemmatext import check_lemma_texts
from . import bundle as B


def check_lemmas(a, manifest: dict, claims: list[dict]) -> None:
    """``a``: the running audit (its spec, directory, fail/ok, solver options)."""
    from .obligations import EXPECT, lemma_set, scope_status
    results = a.read(B.RESULTS)
    if results is None:
        if B.RESULTS not in a.bad_files:
            a.fail(B.RESULTS, "missing")
        return
    lemma_rows = results.get("lemmas") if isinstance(results, dict) else None
    if not isinstance(lemma_rows, list):
        a.fail(B.RESULTS, "needs a 'lemmas' list")
        return
    rows = {r.get("file"): r for r in lemma_rows if isinstance(r, dict)}
    entries, _ = lemma_set(a.spec)
    want = {rel: lem for rel, lem in entries}
    failures, same = check_lemma_texts(a.dir, {rel: lem.smt2() for rel, lem in entries},
                                       rows, frozenset(a.bad_files))
    for f in failures:
        a.fail(f.where, f.detail)
    if not failures and same == len(want):
        a.ok(f"{same} lemma texts are the statements rimmp-fm {__version__} derives "
             "for this spec")
    scopes = scope_status(list(rows.values()))
    claimed = {c.get("id") for c in claims if c.get("kind") == "lemmas"}
    for scope in sorted({lem.scope for lem in want.values()}):
        if f"braking invariant ({scope})" not in claimed:
            a.fail(B.MANIFEST, f"no claim for the braking invariant ({scope})")
    for c in claims:
        if c.get("kind") == "lemmas" and c.get("status") != "not instantiated":
            scope = c["id"].removeprefix("braking invariant (").removesuffix(")")
            if scopes.get(scope) != c.get("status"):
                a.fail(B.MANIFEST, f"claim '{c['id']}' says {c.get('status')}, "
                                      f"results.json says {scopes.get(scope)}")
    if not a.do_lemmas:
        a.ok("lemma solver runs skipped (lemmas=False)")
        return
    from .discharge import discharge, verdict
    files = [rel for rel in sorted(set(want) & set(rows)) if (a.dir / rel).is_file()]
    runs = discharge([a.dir / rel for rel in files], [EXPECT] * len(files),
                     a.solvers, a.timeout, a.jobs)
    good = 0
    for rel, by_solver in zip(files, runs):
        status, reason = verdict(EXPECT, by_solver)
        claimed = rows[rel].get("status")
        if claimed == "discharged" and status != "discharged":
            a.fail(rel, f"recorded as discharged, but on re-run: {status} ({reason})")
        elif claimed != "discharged" and status == "discharged":
            a.ok(f"{rel}: recorded as {claimed}, discharged on re-run")
        else:
            good += 1
    if files and good == len(files):
        a.ok(f"{good} lemmas re-run on {' and '.join(a.solvers)}: as recorded")


__all__ = ["check_lemmas"]
