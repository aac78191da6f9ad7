"""The lemma part of the audit (:mod:`.auditor` step 5): orchestration around the core.

The bundle's lemmas must be exactly the statements the trusted core derives
from the re-loaded spec (so no lemma was swapped for an easier one), every
scope must have its claim with the status results.json gives, and the core
decides each scope's verdict (:func:`rimmp_fm.check.brakingaudit.audit_lemmas`:
certificates read through the strict reader, counted, checked; identities
expanded; margins decided), the archive regenerated and compared byte for
byte.  A recorded release confirmation must be the package's.  Only a lemma
set the core does not certify is re-run on the solvers (each reading the
text with its own parser): a lemma recorded as discharged must be
discharged again.
"""
from __future__ import annotations

from ..._version import __version__
from ...check import reader as R
from ...check.brakingaudit import KYX, audit_lemmas
from ...check.claims import confirmation_of
from ...check.lemmatext import check_lemma_texts
from ...check.verdict import SKIPPED
from ..bundle import bundle as B


def check_lemmas(a, manifest: dict, claims: list) -> None:
    """``a``: the running audit (its spec, directory, fail/ok/verdict, solver options);
    ``claims``: the typed lemma claims (:class:`.claims.LemmaClaim`)."""
    from ...check.verdict import Verdict
    from ..braking.obligations import EXPECT, results_json, scope_status
    n0 = len(a.res.failures)
    results = a.read(B.RESULTS)
    if results is None:
        if B.RESULTS not in a.bad_files:
            a.fail(B.RESULTS, "missing")
        _verdicts(a, claims, Verdict.FAILED, "see the failures")
        return
    lemma_rows = results.get("lemmas") if isinstance(results, dict) else None
    if not isinstance(lemma_rows, list) or not all(isinstance(r, dict) for r in lemma_rows):
        a.fail(B.RESULTS, "needs a 'lemmas' list of objects")
        return
    rows = {r.get("file"): r for r in lemma_rows}
    entries, robots = a.lemma_set()
    want = {rel: lem for rel, lem in entries}
    texts = {rel: lem.smt2() for rel, lem in entries}      # each written out once
    failures, same = check_lemma_texts(a.dir, texts, rows, frozenset(a.bad_files))
    for f in failures:
        a.fail(f.where, f.detail)
    if not failures and same == len(want):
        a.ok(f"{same} lemma texts are the statements rimmp-fm {__version__} derives "
             "for this spec")
    # everything in results.json but the solvers' answers is regenerated and compared
    regen = results_json([], {}, robots, list(results.get("solvers") or ()))
    for key in ("invariant", "definitions", "form", "robots", "recorded_steps"):
        if results.get(key) != regen[key]:
            a.fail(B.RESULTS, f"'{key}' is not what rimmp-fm derives for this spec")
    for rel, lem in want.items():
        row = rows.get(rel)
        if row is None:
            continue
        for key, value in (("id", lem.id), ("scope", lem.scope), ("title", lem.title),
                           ("uses", list(lem.uses)), ("expect", EXPECT)):
            if row.get(key) != value:
                a.fail(B.RESULTS, f"{rel}: '{key}' is not the lemma's")
    scopes = scope_status(list(rows.values()))
    if results.get("scopes") != scopes:
        a.fail(B.RESULTS, "'scopes' is not what the lemmas' statuses give")
    for c in claims:
        if c.status == "not instantiated":
            row = next((r for r in robots if f"robot {r['robot']}" == c.scope), None)
            if row is None or row.get("reason") != c.reason:
                a.fail(B.MANIFEST, "the reason is not what rimmp-fm derives", c.id)
            continue
        mine = [r for r in lemma_rows if r.get("scope") == c.scope]
        if scopes.get(c.scope) != c.status:
            a.fail(B.MANIFEST, f"claim '{c.id}' says {c.status}, results.json says "
                               f"{scopes.get(c.scope)}", c.id)
        certs = [r["certificate"]["file"] for r in mine
                 if isinstance(r.get("certificate"), dict) and "file" in r["certificate"]]
        if list(c.files) != [r.get("file") for r in mine] + [B.RESULTS] + certs:
            a.fail(B.MANIFEST, "the claim's files are not its lemmas'", c.id)
        solvers = list(dict.fromkeys(s for r in mine for s in r.get("answers") or {}))
        if list(c.solvers) != (solvers if c.status == "discharged" else []):
            a.fail(B.MANIFEST, "the claim's solvers are not those of results.json", c.id)
        if c.confirmed != confirmation_of(mine):
            a.fail(B.MANIFEST, f"the claim says '{c.confirmed}', the confirmation of its lemmas "
                               f"in results.json is '{confirmation_of(mine)}'", c.id)
    # the verdicts: the trusted core re-derives every lemma and checks its certificate
    core = audit_lemmas(a.dir, entries, rows, frozenset(a.bad_files), a.limits)
    bad_scopes = {scope for _, _, scope in core.failures}
    for file, reason, scope in core.failures:
        a.fail(file, reason, f"braking invariant ({scope})" if scope else None)
    for what in core.passed:
        a.ok(what)
    _check_kyx(a)
    _check_confirmation(a, want, rows, texts)
    static_ok = len(a.res.failures) == n0
    # a failure outside the core's per-lemma checks (texts, results.json, the archive)
    # concerns every scope; a certificate that fails concerns its own scope only, so a
    # refuted or broken robot scope leaves the universal claim standing
    everyone = len(a.res.failures) - n0 > len(core.failures)
    for c in claims:
        if c.status == "not instantiated" or not c.certified:
            continue
        got = core.scopes.get(c.scope)
        # the core skips a file that failed an earlier check (its hash): the set rests on it
        skipped = sorted(set(c.files) & set(a.bad_files))
        if everyone or c.scope in bad_scopes:
            a.verdict(c.id, _statement(c), Verdict.FAILED, "see the failures")
        elif skipped and got == "failed":
            a.verdict(c.id, _statement(c), Verdict.FAILED,
                      f"{SKIPPED.removeprefix('not checked: ')}: {', '.join(skipped)}")
        elif got == "certified" and not c.refuted_by:
            a.verdict(c.id, _statement(c), Verdict.CERTIFIED,
                      "every lemma re-checked exactly by the trusted core in this audit")
            said = recorded_confirmation(c)
            if said:
                a.note(f"{c.id}: {said}")
        elif got == "refuted" and c.refuted_by and \
                dict(c.counterexample) != core.counterexamples.get(c.scope):
            a.fail(B.MANIFEST, "the claim's counterexample is not the one the trusted core "
                               "re-checked", c.id)
            a.verdict(c.id, _statement(c), Verdict.FAILED, "see the failures")
        elif got == "refuted" and c.refuted_by:
            a.verdict(c.id, _statement(c), Verdict.CERTIFIED,
                      "refuted: the exact counterexample re-checked by the trusted core")
        else:
            a.fail(B.MANIFEST, f"claim '{c.id}' is certified{' refuted' if c.refuted_by else ''}"
                               f", but the trusted core finds the scope {got}", c.id)
            a.verdict(c.id, _statement(c), Verdict.FAILED, "see the failures")
    claims = [c for c in claims if not c.certified and c.status != "not instantiated"]
    if not a.do_lemmas:
        a.note("lemma solver runs skipped (--no-lemmas or --no-solvers)")
        _verdicts(a, claims, Verdict.NOT_RECHECKED if static_ok else Verdict.FAILED,
                  "no solvers were run" if static_ok else "see the failures")
        return
    from ..braking.discharge import discharge, verdict
    asked = {c.scope for c in claims}        # a certified set needs no solver
    files = [rel for rel in sorted(set(want) & set(rows))
             if want[rel].scope in asked and (a.dir / rel).is_file()]
    if not files:
        a.note("no lemma set needs a solver: each is decided by the trusted core")
        return
    runs = discharge([a.dir / rel for rel in files], [EXPECT] * len(files),
                     a.solvers, a.timeout, a.jobs, deadline=a.deadline())
    good, bad_scopes, late_scopes = 0, set(), set()
    for rel, by_solver in zip(files, runs):
        status, reason = verdict(EXPECT, by_solver)
        claimed = rows[rel].get("status")
        if status == "unknown" and any(r.budget for r in by_solver.values()):
            late_scopes.add(want[rel].scope)      # not re-run in time: neither way
        elif claimed == "discharged" and status != "discharged":
            a.fail(rel, f"recorded as discharged, but on re-run: {status} ({reason})")
            bad_scopes.add(want[rel].scope)
        elif claimed != "discharged" and status == "discharged":
            a.ok(f"{rel}: recorded as {claimed}, discharged on re-run")
        else:
            good += 1
    if files and good == len(files):
        a.ok(f"{good} lemmas re-run on {' and '.join(a.solvers)}: as recorded")
    for c in claims:
        if c.scope in bad_scopes or not static_ok:
            a.verdict(c.id, _statement(c), Verdict.FAILED, "see the failures")
        elif c.scope in late_scopes:
            a.verdict(c.id, _statement(c), Verdict.NOT_RECHECKED, a.budget_note())
        elif c.status == "discharged":
            a.verdict(c.id, _statement(c), Verdict.CONFIRMED,
                      f"re-run now: discharged on {' and '.join(a.solvers)}")
        else:
            a.verdict(c.id, _statement(c), Verdict.NOT_RECHECKED, "nothing is claimed")


def _check_confirmation(a, want: dict, rows: dict, texts: dict) -> None:
    """A row confirmed "at release" carries exactly the release record's answers for
    its text; a row confirmed "now" names the solvers whose answers it holds."""
    from ..braking.confirm import AT_RELEASE, NOT_CONFIRMED, NOW, at_release
    for rel, lem in want.items():
        row = rows.get(rel)
        if row is None:
            continue
        how = row.get("confirmed")
        if how == AT_RELEASE:
            rec = at_release(rel, texts[rel]) if lem.scope == "universal" else None
            if rec is None or row.get("answers") != rec:
                a.fail(B.RESULTS, f"{rel}: 'confirmed at release', but the release record "
                                  "has other answers for this text (or none)")
        elif how == NOT_CONFIRMED:
            if row.get("answers") or row.get("status") not in ("not confirmed", "refuted"):
                a.fail(B.RESULTS, f"{rel}: 'not confirmed', but it records solver answers "
                                  "or a solver's status")
        elif how != NOW:
            a.fail(B.RESULTS, f"{rel}: 'confirmed' must be now, at release or not confirmed")


def _check_kyx(a) -> None:
    """The archive is regenerated from the spec copy and compared byte for byte."""
    want = a.kyx_text()
    present = (a.dir / KYX).is_file()
    if not want:
        if present:
            a.fail(KYX, "the spec has no instantiated robot, so rimmp-fm writes no archive")
        return
    if KYX in a.bad_files:
        return
    if not present:
        a.fail(KYX, "missing")
    elif R.read_text(a.dir, KYX) != want:
        a.fail(KYX, "the KeYmaera X archive differs from the one rimmp-fm derives from the "
                    "spec (regenerated and compared byte for byte)")
    else:
        a.ok(f"{KYX} is the archive rimmp-fm derives from the spec")


def recorded_confirmation(c) -> str:
    """What a certified lemma set's solver confirmation is: the bundle's record, told
    apart from what this audit did (its own work is the certificate check)."""
    solvers = " and ".join(c.solvers) or "no solver"
    if c.confirmed == "now":
        return (f"the bundle records that {solvers} confirmed these lemmas when it was "
                "built ('confirmed ... now' is the bundle's word); this audit did not re-run "
                "them (the lemma set rests on its certificates)")
    if c.confirmed == "at release":
        return (f"the bundle records the release's confirmation by {solvers}; this audit "
                "checked that the recorded answers are the release record's for these "
                "texts, and did not re-run the solvers")
    return ""


def _statement(c) -> str:
    if c.refuted_by:
        return "the margin is refuted"
    return "the lemmas hold" if c.certified else f"lemmas {c.status}"


def _verdicts(a, claims, verdict, detail: str) -> None:
    for c in claims:
        a.verdict(c.id, _statement(c), verdict, detail)


__all__ = ["check_lemmas"]
