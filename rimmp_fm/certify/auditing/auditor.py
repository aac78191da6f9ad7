"""``audit``: re-verify a certificate bundle without trusting the tool's encoder.

Everything that decides a verdict lives in the trusted core :mod:`rimmp_fm.check`:
the strict reader (:mod:`~rimmp_fm.check.reader`), the work bounds
(:mod:`~rimmp_fm.check.limits`), the claim records and table, the bounds and the
records against their claims (:mod:`~rimmp_fm.check.claims`,
:mod:`~rimmp_fm.check.records`), the plan and strategy checkers, and the verdict
rules (:mod:`~rimmp_fm.check.verdict`).  This module only orchestrates: it reads
the bundle through the reader, calls the core in order, and re-runs the unsat
questions on two solvers (:mod:`.rerun`) under the audit's own schedule.  Every
claim part gets a verdict: *certified*, *confirmed*, *not re-checked* or
*failed*; a checker returns, it does not raise.

1. the manifest, read strictly (else the bundle is *malformed*, exit 2); its
   sha256 is printed first, for comparison with a published one; the sha256 of
   every listed file, and no unlisted file;
2. the spec, re-loaded from the bundle's copy as text (equal, up to line endings
   and a byte-order mark, to the reviewer's ``spec_file`` if one is given), and
   the work the bundle asks for, counted against the limits before any check or
   solver runs;
3. the claim table (one claim per problem, the mission, each lemma set, each
   exactly what its facts give), and every listed file one that a claim needs;
4. every plan, the strategy or counter-strategy and its computed moves, the
   refuted pairs' records; the lemmas (texts regenerated, certificates checked
   exactly) and README.txt (regenerated from the claims);
5. the solver re-runs ("no plan within K", "no shorter plan", the refuted pairs
   a counter-strategy relies on, the lemmas): ordered by the audit, cheapest
   first, each with a fair share of what is left of the solver budget, so no
   claim's order in the manifest decides which claims are re-checked.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from ...check import reader as R
from ...check import records as REC
from ...check.claims import Claim, LemmaClaim, MissionClaim, ProblemClaim
from ...check.limits import LIMITS, AuditLimits
from ...check.verdict import (NO_SOLVERS, NOTHING_CLAIMED, NOTHING_TO_CONFIRM, SEE_FAILURES,
                             AuditFailure, ClaimVerdict, Verdict, budget_note, exit_code,
                             fully_checked, missing, on_bad_files, pairs_verdict, rerun_verdict,
                             resting_on, shown, witness)
from ...status import CheckStatus, GameStatus, SolverStatus
from ..bundle import bundle as B

SOLVERS = ("z3", "cvc5")


@dataclass
class AuditResult:
    """``status``: passed / failed / malformed (no check failed / some did / the
    bundle is unreadable); ``failures``: every (file, claim, reason); ``verdicts``:
    one per claim part; ``checked``: what was verified and passed; ``notes``: what
    was skipped, fell back to a weaker check, or is the bundle's own record rather
    than this audit's work (never shown as passed).  ``ok`` means no check
    failed; ``fully_checked`` that, besides, every claim part is certified or
    confirmed: only then is ``exit_code`` 0 (3 when a part was not re-checked)."""

    path: Path
    status: CheckStatus = CheckStatus.PASSED
    failures: list[AuditFailure] = field(default_factory=list)
    checked: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    claims: list[dict[str, Any]] = field(default_factory=list)
    verdicts: list[ClaimVerdict] = field(default_factory=list)
    manifest_sha256: str | None = None
    usage: dict[str, int] = field(default_factory=dict)   # counts against the AuditLimits
    # one per solver re-run job that ran: claim, statement, k_range, solvers, wall seconds
    reruns: list[dict[str, Any]] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.status == CheckStatus.PASSED

    @property
    def fully_checked(self) -> bool:
        return self.ok and fully_checked(self.verdicts)

    @property
    def not_rechecked(self) -> list[ClaimVerdict]:
        return [v for v in self.verdicts if v.verdict == Verdict.NOT_RECHECKED]

    @property
    def exit_code(self) -> int:
        return exit_code(self.status, self.verdicts)

    def fail(self, file: str, reason: str, claim: str | None = None, code: str = "audit"
             ) -> None:
        self.failures.append(AuditFailure(code, file, reason, claim))
        if self.status == CheckStatus.PASSED:
            self.status = CheckStatus.FAILED

    def malformed(self, file: str, reason: str) -> "AuditResult":
        self.failures.append(AuditFailure("malformed", file, reason))
        self.status = CheckStatus.MALFORMED
        return self

    def summary(self) -> str:
        """The verdict line: passed (fully checked), not fully checked, failed, malformed."""
        if self.status != CheckStatus.PASSED:
            return f"audit of {shown(self.path)}: {self.status}"
        if self.fully_checked:
            return f"audit of {shown(self.path)}: passed (every claim certified or confirmed)"
        n = len(self.not_rechecked)
        return (f"audit of {shown(self.path)}: passed, but NOT FULLY CHECKED: {n} claim "
                f"part(s) not re-checked (exit 3)" if n else
                f"audit of {shown(self.path)}: passed, but NOT FULLY CHECKED: no claim "
                "reached a verdict (exit 3)")

    def head(self) -> list[str]:
        return [f"manifest sha256 {self.manifest_sha256 or '(none)'} (compare with the "
                "published one)", self.summary()]

    def lines(self) -> list[str]:
        out = self.head()
        for v in self.verdicts:
            out.append(f"  {v.verdict.upper():<15} {shown(v.claim)}: {shown(v.statement)}"
                       + (f" ({shown(v.detail)})" if v.detail else ""))
        out += [f"  ok    {shown(c)}" for c in self.checked]
        out += [f"  note  {shown(c)}" for c in self.notes]
        out += [f"  FAIL  {f}" for f in self.failures]
        return out

    def to_json(self) -> dict[str, Any]:
        return {"manifest_sha256": self.manifest_sha256, "path": str(self.path),
                "status": str(self.status), "ok": self.ok,
                "verdicts": [{"claim": v.claim, "statement": v.statement,
                              "verdict": str(v.verdict), "detail": v.detail}
                             for v in self.verdicts],
                "failures": [{"file": f.file, "claim": f.claim, "reason": f.reason}
                             for f in self.failures],
                "checked": list(self.checked), "notes": list(self.notes),
                "fully_checked": self.fully_checked, "exit_code": self.exit_code,
                "not_rechecked": len(self.not_rechecked), "summary": self.summary(),
                "reruns": [dict(r) for r in self.reruns]}


def audit(bundle_dir: str | os.PathLike[str], *, solvers: Sequence[str] = SOLVERS,
          lemma_timeout: float | None = 60.0, jobs: int = 1,
          lemmas: bool = True, use_solvers: bool = True,
          spec_file: str | os.PathLike[str] | None = None,
          rerun_timeout: float | None = 120.0, limits: AuditLimits = LIMITS,
          solver_budget: float | None = None,
          progress: Callable[[int, int, str], None] | None = None) -> AuditResult:
    """Audit the bundle at ``bundle_dir``.

    ``lemmas=False`` skips the lemma solver runs; ``use_solvers=False`` runs no
    solver at all (no lemma re-runs, no re-run of unsat claims, which are then
    *not re-checked*: exit code 3).  ``spec_file``: the reviewer's own copy of
    the spec; the audit fails unless the bundle's copy is the same text (line
    endings and a byte-order mark aside).  ``limits``: the most work a bundle
    may ask for (:class:`rimmp_fm.check.limits.AuditLimits`; beyond it the
    bundle is malformed).  ``solver_budget``: seconds (wall clock) that all
    solver runs together may take, from the first one (the command line gives
    ``limits.solver_seconds``; None: no budget); the audit orders the re-runs
    cheapest first and gives each a fair share of what is left, and a claim
    whose re-run did not fit is *not re-checked*, never confirmed.  ``progress``:
    ``progress(done, total, what)`` is called as each step (a claim, the lemmas,
    the README) starts."""
    res = AuditResult(Path(bundle_dir))
    try:
        _Audit(res, solvers, lemma_timeout, jobs, lemmas and use_solvers, use_solvers,
               spec_file, rerun_timeout, limits, solver_budget, progress).run()
    except Exception as e:  # a checker returns: an unforeseen defect is a failure too
        res.fail("(bundle)", f"could not be audited: {type(e).__name__}: {e}")
    return res


@dataclass(order=True)
class _Job:
    """One solver re-run the audit schedules: ``cost`` (K values times solvers) orders
    them, ``tie`` makes the order independent of the manifest's; ``what`` (claim,
    statement, k_range, solvers) is what the audit's ``reruns`` say it ran."""

    cost: int
    tie: str
    run: Callable[[], None] = field(compare=False)
    what: dict[str, Any] = field(compare=False, default_factory=dict)


class _Audit:
    def __init__(self, res: AuditResult, solvers: Sequence[str], timeout: float | None,
                 jobs: int, lemmas: bool, use_solvers: bool = True,
                 spec_file: str | os.PathLike[str] | None = None,
                 rerun_timeout: float | None = 120.0,
                 limits: AuditLimits = LIMITS, solver_budget: float | None = None,
                 progress: Callable[[int, int, str], None] | None = None):
        self.res, self.dir = res, res.path
        self.solvers, self.timeout, self.jobs, self.do_lemmas = solvers, timeout, jobs, lemmas
        self.use_solvers, self.spec_file, self.rerun_timeout = use_solvers, spec_file, \
            rerun_timeout
        self.limits, self.budget = limits, solver_budget
        self._end: float | None = None       # the budget's end (set by the first re-run)
        self._job_end: float | None = None   # the running job's share of it
        self.spec: Any = None
        self.manifest_data: dict[str, Any] = {}
        self.docs: dict[str, object] = {}   # parsed JSON files, each read once
        self.bad_files: set[str] = set()
        self.refuted_rows: list[dict[str, Any]] = []
        self.refuted_used: frozenset[Any] = frozenset()
        self.queue: list[_Job] = []
        self.after: list[Callable[[], None]] = []   # verdicts that wait for re-runs
        self.expected: list[str] = []
        self.claim_files: dict[str, list[str]] = {}   # claim id -> the files it rests on
        self.progress = progress            # progress(done, total, what), or None
        self._lemma_set: tuple[list[Any], list[dict[str, Any]]] | None = None
        self._kyx: str | None = None

    # ---------------------------------------------------------- derived once per audit
    def lemma_set(self) -> tuple[list[Any], list[dict[str, Any]]]:
        """The spec's (bundle path, lemma) entries and robot rows, derived once (the
        claim table, the files and the lemma step each need them)."""
        if self._lemma_set is None:
            from ..braking.obligations import lemma_set
            self._lemma_set = lemma_set(self.spec)
        return self._lemma_set

    def kyx_text(self) -> str:
        """The KeYmaera X archive rimmp-fm derives from the spec ('' when it has none),
        generated once."""
        if self._kyx is None:
            from ...check.brakingkyx import archive      # the core's (what is compared)
            self._kyx = archive(None, self.lemma_set()[0]) or ""
        return self._kyx

    # ---------------------------------------------------------- plumbing
    def fail(self, file: str, reason: str, claim: str | None = None) -> None:
        self.res.fail(file, reason, claim)

    def report(self, found: list[AuditFailure]) -> None:
        for f in found:
            self.res.fail(f.file, f.reason, f.claim)

    def ok(self, what: str) -> None:
        """``what`` was checked, and passed."""
        self.res.checked.append(what)

    def note(self, what: str) -> None:
        """``what`` was skipped, fell back to a weaker check, or is what the bundle
        records rather than what this audit did: said, never shown as passed."""
        self.res.notes.append(what)

    def verdict(self, claim: str, statement: str, verdict: Verdict, detail: str = "") -> None:
        self.res.verdicts.append(ClaimVerdict(claim, statement, verdict, detail))

    def deadline(self) -> float | None:
        """When the running solver job must end: its fair share of the budget left
        (the budget starts with the first solver run)."""
        if self.budget is None:
            return None
        if self._end is None:
            self._end = time.monotonic() + self.budget
        return self._job_end if self._job_end is not None else self._end

    def budget_note(self) -> str:
        return budget_note(self.budget)

    def failures(self) -> int:
        return len(self.res.failures)

    def guard(self, file: str, claim: str | None, check: Callable[..., None], *args: Any
              ) -> bool:
        """Run one check; True iff it added no failure.  Malformed content it trips
        over is a failure of ``file`` (unreadable files make the bundle malformed)."""
        n = self.failures()
        try:
            check(*args)
        except R.BundleFormatError:
            raise
        except R.BadNumber as e:
            raise R.BundleFormatError(file, f"a number in a form the reader refuses: {e}") \
                from None
        except Exception as e:
            self.fail(file, f"malformed content: {type(e).__name__}: {e}", claim)
        return self.failures() == n

    def read(self, name: str) -> Any:
        if name in self.bad_files:
            return None
        if name not in self.docs:
            if not (self.dir / name).is_file():
                self.fail(name, "missing")
                return None
            self.docs[name] = R.read_json(self.dir, name)   # BundleFormatError: malformed
        return self.docs[name]

    # ---------------------------------------------------------- the run
    def run(self) -> None:
        if not self.dir.is_dir() or self.dir.is_symlink():
            self.res.malformed(str(self.dir), "not a directory")
            return
        try:
            self.run_strict()
        except R.BundleFormatError as e:
            self.res.malformed(e.file, e.reason)
            return
        if not self.expected:    # no spec to say which claims: the manifest's, as written
            self.expected = list(dict.fromkeys(
                c["id"] for c in self.res.claims if isinstance(c.get("id"), str)))
        self.res.verdicts += missing(self.expected, self.res.verdicts,
                                     self.res.status != CheckStatus.PASSED)
        self.res.verdicts = on_bad_files(self.res.verdicts, self.claim_files, self.bad_files)
        order = {c: i for i, c in enumerate(self.expected)}
        self.res.verdicts.sort(key=lambda v: (order.get(v.claim, len(order)),
                                              v.statement.startswith("no other system move")))

    def run_strict(self) -> None:
        manifest, self.res.manifest_sha256 = R.read_manifest(self.dir)
        self.manifest_data = manifest
        self.res.claims = manifest["claims"]
        self.hashes(manifest["files"])
        self.report(REC.manifest_head(manifest))
        if not self.load_spec(manifest):
            return
        self.work_bounds(manifest)
        claims = self.claim_table(manifest["claims"])
        self.needed(manifest["files"], claims)
        problems = [c for c in claims if isinstance(c, ProblemClaim)]
        mission = next((c for c in claims if isinstance(c, MissionClaim)), None)
        steps = len(problems) + (mission is not None) + 3
        done = 0

        def step(what: str) -> None:
            nonlocal done
            if self.progress is not None:
                self.progress(done, steps, what)
            done += 1
        for c in problems:
            step(f"problem {c.problem}")
            self.problem(c)
        if mission is not None:
            step("mission")
            self.mission(mission)
        lemma_claims = [c for c in claims if isinstance(c, LemmaClaim)]
        step("README")
        self.guard(B.README, None, self.readme, manifest)
        step("solver re-runs")
        self.run_jobs()
        results = self.read(B.RESULTS) if (self.dir / B.RESULTS).is_file() else None
        if isinstance(results, dict):
            self.report(REC.duplicate_rows(results.get("lemmas"), B.RESULTS))
        # the lemma step re-runs its lemmas on the solvers: it takes what is left
        self._job_end = None
        step("lemmas")
        self.guard(B.RESULTS, None, self.lemmas, manifest, lemma_claims)
        self.lemma_rerun_line(lemma_claims)
        for then in self.after:
            then()
        if self.progress is not None:
            self.progress(done, steps, "done")

    def run_jobs(self) -> None:
        """The queued re-runs, cheapest first, each with a fair share of the budget
        left (what one does not use passes on), the lemma step's share kept back."""
        jobs = sorted(self.queue)
        for i, job in enumerate(jobs):
            end = self.deadline()
            if end is not None:
                shares = len(jobs) - i + (1 if self.do_lemmas else 0)
                self._job_end = time.monotonic() + max(0.0, end - time.monotonic()) / shares
            t0 = time.monotonic()
            job.run()
            # informational wall time (unsigned, not part of any verdict)
            self.res.reruns.append({**job.what, "seconds": time.monotonic() - t0})
        self._job_end = None

    def lemma_rerun_line(self, claims: list[LemmaClaim]) -> None:
        """The lemma re-runs get a line whatever happened to them (at load some may not
        finish: that is said, never left out)."""
        if not self.do_lemmas or not claims:
            return
        said = ("lemmas re-run on", "no lemma set needs a solver")
        if not any(w in c for c in self.res.checked + self.res.notes for w in said) \
                and not any(f.file.endswith(".smt2") for f in self.res.failures):
            self.note("lemma re-runs on the solvers: not every lemma was re-run as recorded "
                    "within the solver budget (not re-checked; a certified lemma set rests on "
                    "its certificates, not on the solvers)")

    # ---------------------------------------------------------- 1. hashes
    def hashes(self, files: dict[str, str]) -> None:
        found, self.bad_files, good = REC.file_hashes(self.dir, files)
        self.report(found)
        if good == len(files):
            self.ok(f"sha256 of all {good} files matches the manifest")

    # ---------------------------------------------------------- 1b. work bounds
    def work_bounds(self, manifest: dict[str, Any]) -> None:
        """Every count the audit's work grows with, against ``self.limits``, before any
        plan, strategy or solver is run (BundleFormatError: the bundle is malformed)."""
        from ...check.limits import check_bundle, check_spec
        check_spec(self.spec, manifest.get("options") or {}, self.limits, self.res.usage)
        names = [f"plans/{p.name}.json" for p in self.spec.problems]
        names += ["strategy.json", "counter_strategy.json", REC.REFUTED_FILE]
        # every such file present is counted, listed or not (an unlisted one fails
        # the hashes, but is still read by the checks below)
        docs = {n: self.read(n) for n in names
                if n not in self.bad_files and (self.dir / n).is_file()}
        check_bundle(self.spec, docs, self.limits, self.res.usage)
        from ...check.unsat import check_size
        for name in manifest["files"]:      # each unsat certificate, before any is checked
            if name.startswith("unsat/") and name not in self.bad_files:
                check_size(self.read(name), name, self.limits, self.res.usage)

    # ---------------------------------------------------------- 2. spec
    def load_spec(self, manifest: dict[str, Any]) -> bool:
        from ...errors import RimmpError
        from ...lang.limits import SpecLimitError
        from ...lang.load import load_spec
        name = manifest.get("spec_file")
        if name != B.SPEC_FILE or name in self.bad_files or name not in manifest["files"] \
                or not (self.dir / name).is_file():
            self.fail(str(name), "the spec copy is missing or not signed")
            return False
        data = R.read_bytes(self.dir, name)
        self.res.usage["spec_bytes"] = len(data)
        if len(data) > self.limits.spec_bytes:
            raise R.BundleFormatError(name, f"{len(data):,} bytes exceeds the audit's limit of "
                                            f"{self.limits.spec_bytes:,} for the spec copy")
        if self.spec_file is not None:
            try:
                mine = R.read_reviewer_file(Path(self.spec_file), self.limits.spec_bytes)
            except OSError as e:          # bad input of the reviewer: exit 2
                self.res.malformed(str(self.spec_file), f"the reviewer's spec is unreadable: "
                                                        f"{e.strerror or e}")
                return False
            if R.spec_text(mine) != R.spec_text(data):
                self.fail(name, f"not the text of the reviewer's spec {self.spec_file} (compared "
                                "byte for byte, line endings and a byte-order mark aside)")
                return False
            self.ok(f"{name} is the text of {self.spec_file}")
        try:   # bytes: always spec text, never a path to follow
            self.spec = load_spec(data, file=name, limits=self.limits.grounding())
        except SpecLimitError as e:       # the loader's limits are the audit's: malformed
            raise R.BundleFormatError(name, f"line {e.line}:{e.column}: {e.message}") from None
        except RimmpError as e:
            self.fail(name, f"the spec copy does not load: {e}")
            return False
        except Exception as e:     # a loader defect on hostile input is still this file's
            self.fail(name, f"the spec copy does not load: {type(e).__name__}: "
                            f"{str(e).strip().splitlines()[-1] if str(e).strip() else ''}")
            return False
        self.report(REC.spec_name(self.spec, manifest))
        self.ok(f"spec '{self.spec.name}' re-loaded from the bundle's {name}")
        self.vacuity(name)
        return True

    def vacuity(self, name: str) -> None:
        """The core's vacuity rule: a vacuous mission's claims are refused."""
        from ...check.vacuity import ERROR, NOTE, findings
        for v in findings(self.spec.mission):
            at = f"line {v.pos.line}: " if v.pos is not None else ""
            if v.severity == ERROR:
                self.fail(name, f"{at}{v.message}")
            elif v.severity == NOTE:        # not checked: said, never taken for "none"
                self.note(f"{name}: {at}{v.message}")

    # ---------------------------------------------------------- 3. claims, files
    def lemma_scopes(self) -> list[str]:
        entries, robots = self.lemma_set()
        scopes = list(dict.fromkeys(lem.scope for _, lem in entries))
        return scopes + [f"robot {r['robot']}" for r in robots if r["status"] != "instantiated"]

    def claim_table(self, raw: list[dict[str, Any]]) -> list[Claim]:
        """The typed claims, exactly one per expected id (failures for the rest)."""
        self.expected = REC.expected_ids(self.spec, self.lemma_scopes())
        good, found = REC.claim_table(raw, self.expected)
        self.report(found)
        self.claim_files = {c.id: list(c.to_json().get("files") or ()) for c in good}
        if not found and len(good) == len(self.expected) == len(raw):
            self.ok(f"{len(good)} claims: one per problem, mission and lemma set, each "
                    "exactly what its facts give")
        return good

    def fixed_files(self) -> list[str]:
        """The files every bundle of this spec has besides its claims' own."""
        from ..braking.obligations import REFUTATION
        return [B.SPEC_FILE, B.README, REFUTATION, *self.kyx_files()]

    def kyx_files(self) -> list[str]:
        """The KeYmaera X archive, when the spec has a robot whose lemmas are
        instantiated (the hook for its byte-for-byte regeneration check)."""
        from ..braking.obligations import KYX
        return [KYX] if self.kyx_text() else []

    def needed(self, files: dict[str, str], claims: list[Claim]) -> None:
        have = {c.id for c in claims}
        need = REC.needed_files(claims, self.fixed_files())
        if any(isinstance(c, MissionClaim) and c.rests_on_refuted for c in claims):
            # the refuted pairs' unsat certificates: which rows they are for is known only
            # once refuted.json is read, so each is checked there (pairs_certified)
            need |= {n for n in files if REC.pair_certificate(n) is not None}
        found = REC.unneeded(files, need,
                             [cid for cid in self.expected if cid not in have])
        self.report(found)
        for f in found:
            self.bad_files.add(f.file)

    # ---------------------------------------------------------- 4. problems
    def problem(self, c: ProblemClaim) -> None:
        checked: list[bool] = []
        ok = self.guard(c.file, c.id, self.problem_record, c, checked)
        if c.status == SolverStatus.SAT:
            self.verdict(c.id, f"plan K={c.k}", *witness(bool(checked) or not ok, ok))
        elif c.status == SolverStatus.UNKNOWN:
            self.verdict(c.id, f"unknown within K_max = {c.k_max}", Verdict.NOT_RECHECKED,
                         NOTHING_CLAIMED)
        if c.unsat_upto:
            text = (f"no plan within K_max = {c.k_max}" if c.status == SolverStatus.UNSAT
                    else f"no plan with K < {c.k}")
            if not self.unsat_certified(c, text, ok and bool(checked)):
                self.unsat_part(c.id, text, c.file, ok and bool(checked), c.unsat_upto,
                                problem=c.problem)

    def unsat_certified(self, c: ProblemClaim, text: str, record_ok: bool) -> bool:
        """The "no" of ``c`` decided by its unsat certificates (the core's
        check/unsat_claims.py): True if a verdict was given, False to fall back to
        two solvers (no certificate, a spec the core cannot encode)."""
        from ...check.unsat_claims import check_no_plan
        if not record_ok:
            return False
        got = check_no_plan(self.spec, c.unsat_upto or 0, c.unsat_certificates, c.problem,
                            self.read, problem=c.problem, limits=self.limits,
                            usage=self.res.usage)
        if got.ok:
            self.ok(f"{c.id}: '{text}' certified by {len(c.unsat_certificates)} unsat "
                    f"certificate(s); conflicting: {', '.join(got.why)}")
            self.verdict(c.id, text, Verdict.CERTIFIED,
                         "every K refuted by an unsat certificate the trusted core re-checks")
            return True
        if got.fallback:
            said = ""
            if c.no_certificate is not None:
                from ...check.claims import NO_CERTIFICATE_TEXT
                k, why = c.no_certificate
                said = f"; the bundle says: none at K = {k}, {NO_CERTIFICATE_TEXT[why]}"
            self.note(f"{c.id}: '{text}' is not certified ({got.reason}{said}): falls back to "
                      "two solvers, which can confirm it, never certify it")
            return False
        self.fail(got.file, f"unsat certificate rejected: {got.reason}", c.id)
        self.verdict(c.id, text, Verdict.FAILED, got.reason)
        return True

    def problem_record(self, c: ProblemClaim, checked: list[bool]) -> None:
        d = self.read(c.file)
        if d is None:
            return
        n = self.failures()
        self.report(REC.problem_record(self.spec, c, d, self.manifest_data.get("options") or {}))
        checked.append(True)
        if self.failures() == n and c.status == SolverStatus.SAT:
            self.ok(f"{c.file}: plan K={c.k} re-checked by check_plan (exact)")

    def unsat_part(self, cid: str, text: str, file: str, record_ok: bool, upto: int,
                   **query: Any) -> None:
        """An unsat part without an accepted unsat certificate, re-run on two solvers:
        at best *confirmed*, and its verdict says it is not certified."""
        if not record_ok:
            self.verdict(cid, text, Verdict.FAILED, SEE_FAILURES)
            return
        if not self.use_solvers:
            self.verdict(cid, text, Verdict.NOT_RECHECKED, NO_SOLVERS)
            return

        def job() -> None:
            from .rerun import rerun
            r = rerun(self.spec, upto, timeout=self.rerun_timeout, deadline=self.deadline(),
                      **query)
            verdict, detail = rerun_verdict(r, self.budget)
            if verdict == Verdict.CONFIRMED:
                detail = f"not certified (no unsat certificate accepted); {detail}"
            if verdict == Verdict.FAILED:
                self.fail(file, f"'{text}' is not confirmed on re-run: {detail}", cid)
            self.verdict(cid, text, verdict, detail)
        self.queue.append(_Job(upto * len(SOLVERS), f"{cid}\0{text}", job, dict(
            claim=cid, statement=text, k_range=[0, upto - 1], solvers=list(SOLVERS))))

    # ---------------------------------------------------------- 5. mission
    def mission(self, c: MissionClaim) -> None:
        if c.status == GameStatus.UNKNOWN:
            self.verdict(c.id, "unknown", Verdict.NOT_RECHECKED, NOTHING_CLAIMED)
            return
        shape = REC.mission_shape(self.spec, c)
        if shape:
            self.report(shape)
            self.verdict(c.id, str(c.status), Verdict.FAILED, SEE_FAILURES)
            return
        refuted_ok = True
        if c.rests_on_refuted:
            refuted_ok = self.guard(REC.REFUTED_FILE, c.id, self.refuted, c)
            if not refuted_ok:
                self.refuted_rows = []
        checked: list[bool] = []
        ok = self.guard(str(c.file), c.id, self.strategy, c, checked)
        what = ("realizable: the strategy" if c.status == GameStatus.REALIZABLE
                else "unrealizable: the counter-strategy" + (
                    " against the recorded system moves" if c.computed else ""))
        own = witness(bool(checked) or not ok, ok)
        if not c.rests_on_refuted:
            self.verdict(c.id, what, *own)
            return
        parts: list[Verdict] = []
        self.refuted_part(c, refuted_ok and ok and bool(checked), parts)
        # the counter-strategy's verdict rests on its refuted pairs: decided after them
        def then() -> None:
            if not parts:      # a re-run that never reported: not re-checked, said so
                parts.append(Verdict.NOT_RECHECKED)
                self.verdict(c.id, "no other system move: the refuted pairs",
                             Verdict.NOT_RECHECKED, "their re-runs did not all report")
            self.verdict(c.id, what, *resting_on(own, parts))
        self.after.append(then)

    def refuted(self, c: MissionClaim) -> None:
        doc = self.read(REC.REFUTED_FILE)
        if doc is None:
            if REC.REFUTED_FILE not in self.bad_files:
                self.fail(REC.REFUTED_FILE, "missing: the claim rests on refuted pairs", c.id)
            else:
                self.fail(REC.REFUTED_FILE, "not checked (an earlier check failed): the claim "
                                            "rests on its refuted pairs", c.id)
            return
        rows, found = REC.refuted_record(self.spec, c, doc)
        self.report(found)
        self.refuted_rows = rows

    def refuted_part(self, c: MissionClaim, ok: bool, parts: list[Verdict]) -> None:
        used = REC.used_pairs(self.refuted_rows, self.refuted_used)
        text = (f"no other system move: {len(used)} refuted pair(s) the counter-strategy "
                f"relies on (of {len(self.refuted_rows)} recorded)")

        def say(verdict: Verdict, detail: str) -> None:
            parts.append(verdict)
            self.verdict(c.id, text, verdict, detail)
        if not ok:
            say(Verdict.FAILED, SEE_FAILURES)
            return
        from ...check.limits import check_reruns
        check_reruns(len(used), self.limits, self.res.usage)      # before any pair is re-run
        if self.pairs_certified(c, used, say):
            return
        if not self.use_solvers:
            say(Verdict.NOT_RECHECKED, NO_SOLVERS)
            return
        upto = self.spec.mission.horizon + 1
        tally = {"bad": 0, "late": 0, "done": 0}

        def pair(i: int, r: Mapping[str, Any]) -> Callable[[], None]:
            def job() -> None:
                from .rerun import rerun
                rr = rerun(self.spec, upto, source=r["source"], target=r["target"],
                           timeout=self.rerun_timeout, deadline=self.deadline())
                if rr.late:
                    tally["late"] += 1
                elif not rr.confirmed:
                    self.fail(REC.REFUTED_FILE, f"pair {i} ({REC.show_state(r['source'])} -> "
                                                f"{REC.show_state(r['target'])}) is not "
                                                f"confirmed: {rr.why_not()}", c.id)
                    tally["bad"] += 1
                tally["done"] += 1
                if tally["done"] == len(used):
                    say(*pairs_verdict(len(used), tally["bad"], tally["late"], self.budget))
            return job
        if not used:
            say(*pairs_verdict(0, 0, 0, self.budget))
        for n, (i, r) in enumerate(used):
            self.queue.append(_Job(upto * len(SOLVERS), f"{c.id}\0{n:09d}", pair(i, r), dict(
                claim=c.id, statement=text, pair=i, k_range=[0, upto - 1],
                solvers=list(SOLVERS))))

    def pairs_certified(self, c: MissionClaim, used: list[tuple[int, Any]],
                        say: Callable[[Verdict, str], None]) -> bool:
        """Every refuted pair ``c`` relies on decided by its unsat certificates
        (``unsat/pair-<i>/k<K>.json``, the core's check/unsat_claims.py): True if a
        verdict was given, False to fall back to two solvers."""
        from ...check.unsat_claims import cert_file, check_no_plan
        mission, files = self.spec.mission, self.manifest_data.get("files") or {}
        upto = mission.horizon + 1
        for i, r in used:
            subject = f"pair-{i}"
            mine = [n for n in (cert_file(subject, k) for k in range(upto)) if n in files]
            got = check_no_plan(self.spec, upto, mine, subject, self.read, source=r["source"],
                                target=r["target"], task=mission.task, limits=self.limits,
                                usage=self.res.usage)
            if got.fallback:
                self.note(f"pair {i}: not certified ({got.reason}): the refuted pairs fall "
                          "back to two solvers")
                return False
            if not got.ok:
                self.fail(got.file, f"unsat certificate of pair {i} rejected: {got.reason}", c.id)
                say(Verdict.FAILED, got.reason)
                return True
        # every other pair certificate listed is checked too: no listed file goes unread
        done = {i for i, _ in used}
        for name in sorted(files):
            at = REC.pair_certificate(name)
            if at is None or at[0] in done:
                continue
            i, k = at
            if i >= len(self.refuted_rows) or k >= upto:
                self.fail(name, f"no refuted pair {i} at K = {k} needs this certificate", c.id)
                say(Verdict.FAILED, SEE_FAILURES)
                return True
            done.add(i)
            r = self.refuted_rows[i]
            subject = f"pair-{i}"
            mine = [n for n in (cert_file(subject, k) for k in range(upto)) if n in files]
            got = check_no_plan(self.spec, upto, mine, subject, self.read, source=r["source"],
                                target=r["target"], task=mission.task, limits=self.limits,
                                usage=self.res.usage)
            if not got.ok:
                self.fail(got.file or name, f"unsat certificate of pair {i} rejected: "
                                            f"{got.reason}", c.id)
                say(Verdict.FAILED, SEE_FAILURES)
                return True
        if not used:       # no pair needed: no certificate was what decided it
            say(Verdict.CERTIFIED, NOTHING_TO_CONFIRM)
            return True
        say(Verdict.CERTIFIED, f"every one of the {len(used)} pair(s) "
                     f"refuted at every K <= {mission.horizon} by unsat certificates the "
                     "trusted core re-checks")
        return True

    def strategy(self, c: MissionClaim, checked: list[bool]) -> None:
        file = str(c.file)
        doc = self.read(file)
        if doc is None:
            if file not in self.bad_files:
                self.fail(file, f"missing: the mission claim is '{c.status}'", c.id)
            return
        check = REC.mission_record(self.spec, c, doc, self.refuted_rows)
        self.refuted_used = check.refuted_used
        self.report(check.failures)
        checked.append(True)
        if not check.failures:
            what = "strategy" if c.status == GameStatus.REALIZABLE else "counter-strategy"
            self.ok(f"{file}: {what} re-checked ({check.nodes} nodes, Spot emptiness"
                    + (f"; {check.moves} computed moves re-checked by check_plan)" if c.computed
                       else ")"))

    # ---------------------------------------------------------- 6. lemmas, README
    def lemmas(self, manifest: dict[str, Any], claims: list[LemmaClaim]) -> None:
        from .audit_lemmas import check_lemmas
        check_lemmas(self, manifest, claims)

    def readme(self, manifest: dict[str, Any]) -> None:
        from ..bundle.readme import readme_text
        if B.README in self.bad_files:
            return
        results = self.read(B.RESULTS) if B.RESULTS not in self.bad_files else None
        if not isinstance(results, dict):
            return
        head = {k: v for k, v in manifest.items()
                if k not in ("format", "format_version", "unsigned", "files")}
        if R.read_text(self.dir, B.README) != readme_text(head, results):
            self.fail(B.README, "differs from the text regenerated from the claims: a README "
                                "may say only what the claims say")
        else:
            self.ok(f"{B.README} is the text regenerated from the claims")


__all__ = ["audit", "AuditResult", "AuditFailure", "ClaimVerdict", "Verdict"]
