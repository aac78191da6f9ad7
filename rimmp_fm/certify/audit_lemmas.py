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
from . import bundle as B
from .discharge import discharge, verdict


def check_lemmas(a, manifest: dict, claims: list[dict]) -> None:
    """``a``: the running audit (its spec, directory, fail/ok, solver options)."""
    from .obligations import EXPECT, lemma_set, scope_status
    results = a.read(B.RESULTS)
    if results is None:
        if B.RESULTS not in a.bad_files:
            a.fail(B.RESULTS, "missing")
        return
    rows = {r.get("file"): r for r in results.get("lemmas") or [] if isinstance(r, dict)}
    entries, _ = lemma_set(a.spec)
    want = {rel: lem for rel, lem in entries}
    for rel in sorted(set(want) - set(rows)):
        a.fail(B.RESULTS, f"lemma {rel} is missing")
    for rel in sorted(set(rows) - set(want)):
        a.fail(B.RESULTS, f"{rel} is not a lemma rimmp-fm derives for this spec")
    same_tool = manifest.get("tool_version") == __version__
    texts_ok = 0
    for rel in sorted(set(want) & set(rows)):
        path = a.dir / rel
        if not path.is_file():
            if rel not in a.bad_files:
                a.fail(rel, "missing")
        elif same_tool and path.read_text(encoding="utf-8") != want[rel].smt2():
            a.fail(rel, "the lemma text differs from the statement rimmp-fm derives "
                           "from the spec")
        else:
            texts_ok += 1
    if texts_ok == len(want):
        a.ok(f"{texts_ok} lemma texts are the statements rimmp-fm {__version__} derives "
                "for this spec" if same_tool else
                f"lemma texts not compared: the bundle is from rimmp-fm "
                f"{manifest.get('tool_version')}, this is {__version__}")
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
    from .obligations import audit_certificates      # exact, no solver involved
    audit_certificates(a, entries, rows, claims)
    if not a.do_lemmas:
        a.ok("lemma solver runs skipped (lemmas=False)")
        return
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
