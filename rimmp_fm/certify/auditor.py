"""``audit``: re-verify a certificate bundle without trusting the tool's encoder.

The checking itself is done by the trusted core :mod:`rimmp_fm.check`; this
module runs it over a bundle and gives every claim a verdict:
*certified* (a witness in the bundle re-checked by the core), *confirmed*
(an unsat claim regenerated and answered unsat by two solvers now, see
:mod:`.rerun`), *not re-checked* (``use_solvers=False``, or a claim that
claims nothing) or *failed*.  Checked, every failure with its file, claim and
reason (a checker returns, it does not raise, so one failure does not hide the
others):

1. the manifest, read strictly (:mod:`rimmp_fm.check.reader`; else the bundle
   is *malformed*, exit 2); its sha256 is printed first, for comparison with a
   published one; the sha256 of every listed file, and no unlisted file;
2. the spec, re-loaded from the bundle's copy (byte-identical to the
   reviewer's ``spec_file`` if one is given), and the work the bundle asks
   for, counted against :class:`rimmp_fm.check.limits.AuditLimits` before any
   check or solver runs (beyond a limit: malformed); solver runs share the
   ``solver_budget`` (what does not fit is *not re-checked*);
3. the claims as typed records (:mod:`.claims`): exactly one per problem, one
   for the mission and one per lemma set — no duplicate, missing, unknown or
   extra claim, and each exactly what its facts give (``certified`` included);
4. every plan: K = the number of actions <= the problem's horizon (and the
   recorded ``kmax``), re-checked by :func:`rimmp_fm.check.plan.check_plan`;
5. the strategy or counter-strategy by
   :func:`rimmp_fm.check.strategy.check_outcome`, every computed move's plan
   (K <= the mission's horizon) by ``check_plan``, and the refuted pairs a
   counter-strategy over computed moves rests on;
6. the lemmas (texts always regenerated from the spec and compared, then
   re-run on two solvers) and README.txt (regenerated from the claims);
7. the unsat claims, re-run on two solvers (skipped without solvers).
"""
from __future__ import annotations

import enum
from dataclasses import dataclass, field
from pathlib import Path

from ..check import reader as R
from ..check.limits import LIMITS, AuditLimits
from ..check.decode import plan_from_json
from ..status import CheckFailure, CheckStatus, ExitCode, GameStatus, SolverStatus
from . import bundle as B
from .claims import (REFUTED_FILE, LemmaClaim, MissionClaim, ProblemClaim, claim_from_json)

SOLVERS = ("z3", "cvc5")


class Verdict(enum.StrEnum):
    CERTIFIED = "certified"            # a witness re-checked by the trusted core
    CONFIRMED = "confirmed"            # re-run now by two solvers, both unsat
    NOT_RECHECKED = "not re-checked"   # no solver run (or nothing claimed)
    FAILED = "failed"


@dataclass(frozen=True)
class AuditFailure(CheckFailure):
    """A failure of the audit: ``where`` is the file, ``claim`` the claim it concerns."""

    claim: str | None = None

    @property
    def file(self) -> str:
        return self.where

    @property
    def reason(self) -> str:
        return self.detail

    def __str__(self) -> str:
        about = f" [{self.claim}]" if self.claim else ""
        return f"{self.where}{about}: {self.detail}"


@dataclass(frozen=True)
class ClaimVerdict:
    claim: str          # the claim's id
    statement: str      # what is claimed (one part of the claim)
    verdict: Verdict
    detail: str = ""


@dataclass
class AuditResult:
    """``status``: passed / failed / malformed; ``failures``: every (file, claim,
    reason); ``verdicts``: one per claim part; ``checked``: what was verified."""

    path: Path
    status: CheckStatus = CheckStatus.PASSED
    failures: list[AuditFailure] = field(default_factory=list)
    checked: list[str] = field(default_factory=list)
    claims: list[dict] = field(default_factory=list)
    verdicts: list[ClaimVerdict] = field(default_factory=list)
    manifest_sha256: str | None = None
    usage: dict[str, int] = field(default_factory=dict)   # counts against the AuditLimits

    @property
    def ok(self) -> bool:
        return self.status == CheckStatus.PASSED

    @property
    def exit_code(self) -> int:
        return {CheckStatus.PASSED: ExitCode.OK, CheckStatus.FAILED: ExitCode.FAILS}.get(
            self.status, ExitCode.USAGE)

    def fail(self, file: str, reason: str, claim: str | None = None, code: str = "audit"
             ) -> None:
        self.failures.append(AuditFailure(code, file, reason, claim))
        if self.status == CheckStatus.PASSED:
            self.status = CheckStatus.FAILED

    def malformed(self, file: str, reason: str) -> "AuditResult":
        self.failures.append(AuditFailure("malformed", file, reason))
        self.status = CheckStatus.MALFORMED
        return self

    def lines(self) -> list[str]:
        out = [f"manifest sha256 {self.manifest_sha256 or '(none)'} (compare with the "
               "published one)", f"audit of {self.path}: {self.status}"]
        for v in self.verdicts:
            out.append(f"  {v.verdict.upper():<15} {v.claim}: {v.statement}"
                       + (f" ({v.detail})" if v.detail else ""))
        out += [f"  ok    {c}" for c in self.checked]
        out += [f"  FAIL  {f}" for f in self.failures]
        return out

    def to_json(self) -> dict:
        return {"manifest_sha256": self.manifest_sha256, "path": str(self.path),
                "status": str(self.status), "ok": self.ok,
                "verdicts": [{"claim": v.claim, "statement": v.statement,
                              "verdict": str(v.verdict), "detail": v.detail}
                             for v in self.verdicts],
                "failures": [{"file": f.file, "claim": f.claim, "reason": f.reason}
                             for f in self.failures],
                "checked": list(self.checked)}


def audit(bundle_dir, *, solvers=SOLVERS, lemma_timeout: float | None = 60.0, jobs: int = 1,
          lemmas: bool = True, use_solvers: bool = True, spec_file=None,
          rerun_timeout: float | None = 120.0, limits: AuditLimits = LIMITS,
          solver_budget: float | None = None) -> AuditResult:
    """Audit the bundle at ``bundle_dir``.

    ``lemmas=False`` skips the lemma solver runs; ``use_solvers=False`` runs no
    solver at all (no lemma re-runs, no re-run of unsat claims, which are then
    *not re-checked*).  ``spec_file``: the reviewer's own copy of the spec; the
    audit fails unless the bundle's copy is byte-identical.  ``limits``: the most
    work a bundle may ask for (:class:`rimmp_fm.check.limits.AuditLimits`;
    beyond it the bundle is malformed).  ``solver_budget``: seconds (wall clock)
    that all solver runs together may take, from the first one (the command line
    gives ``limits.solver_seconds``; None: no budget); a claim whose re-run did
    not fit is *not re-checked*, never confirmed."""
    res = AuditResult(Path(bundle_dir))
    try:
        _Audit(res, solvers, lemma_timeout, jobs, lemmas and use_solvers, use_solvers,
               spec_file, rerun_timeout, limits, solver_budget).run()
    except Exception as e:  # a checker returns: an unforeseen defect is a failure too
        res.fail("(bundle)", f"could not be audited: {type(e).__name__}: {e}")
    return res


class _Audit:
    def __init__(self, res: AuditResult, solvers, timeout, jobs, lemmas: bool,
                 use_solvers: bool = True, spec_file=None, rerun_timeout=120.0,
                 limits: AuditLimits = LIMITS, solver_budget: float | None = None):
        self.res, self.dir = res, res.path
        self.solvers, self.timeout, self.jobs, self.do_lemmas = solvers, timeout, jobs, lemmas
        self.use_solvers, self.spec_file, self.rerun_timeout = use_solvers, spec_file, \
            rerun_timeout
        self.limits, self.budget, self._deadline = limits, solver_budget, None
        self.spec = None
        self.manifest_data: dict = {}
        self.docs: dict[str, object] = {}   # parsed JSON files, each read once
        self.bad_files: set[str] = set()
        self.refuted_rows: list[dict] = []
        self.refuted_used: set = set()      # the refuted pairs the strategy check relied on

    # ---------------------------------------------------------- plumbing
    def fail(self, file, reason, claim=None):
        self.res.fail(file, reason, claim)

    def ok(self, what):
        self.res.checked.append(what)

    def verdict(self, claim: str, statement: str, verdict: Verdict, detail: str = "") -> None:
        self.res.verdicts.append(ClaimVerdict(claim, statement, verdict, detail))

    def deadline(self) -> float | None:
        """When the solver budget ends (it starts with the first solver run)."""
        if self.budget is None:
            return None
        if self._deadline is None:
            import time
            self._deadline = time.monotonic() + self.budget
        return self._deadline

    def budget_note(self) -> str:
        return (f"the audit's solver budget of {self.budget:g} s ran out before this re-run "
                "finished (--solver-budget S gives more)")

    def failures(self) -> int:
        return len(self.res.failures)

    def guard(self, file: str, claim, check, *args) -> bool:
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

    def read(self, name: str):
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

    def run_strict(self) -> None:
        manifest, self.res.manifest_sha256 = R.read_manifest(self.dir)
        self.manifest_data = manifest
        self.res.claims = manifest["claims"]
        self.hashes(manifest["files"])
        if not self.load_spec(manifest):
            return
        self.work_bounds(manifest)
        claims = self.claim_table(manifest["claims"])
        for c in claims:
            if isinstance(c, ProblemClaim):
                self.problem(c)
        mission = next((c for c in claims if isinstance(c, MissionClaim)), None)
        if mission is not None:
            self.mission(mission)
        lemma_claims = [c for c in claims if isinstance(c, LemmaClaim)]
        self.guard(B.RESULTS, None, self.lemmas, manifest, lemma_claims)
        self.guard(B.README, None, self.readme, manifest)

    # ---------------------------------------------------------- 1. hashes
    def hashes(self, files: dict) -> None:
        present = R.list_files(self.dir)          # refuses symlinks and special files
        good = 0
        for name, digest in files.items():
            if not (self.dir / name).is_file():
                self.fail(name, "missing (listed in the manifest)")
                self.bad_files.add(name)
            elif R.sha256_file(self.dir, name) != digest:
                self.fail(name, "sha256 differs from the manifest: modified after signing")
                self.bad_files.add(name)
            else:
                good += 1
        for name in present:
            if name not in files and name != B.MANIFEST and name not in R.UNSIGNED:
                self.fail(name, "not listed in the manifest (unsigned content)")
        if good == len(files):
            self.ok(f"sha256 of all {good} files matches the manifest")

    # ---------------------------------------------------------- 1b. work bounds
    def work_bounds(self, manifest) -> None:
        """Every count the audit's work grows with, against ``self.limits``, before any
        plan, strategy or solver is run (BundleFormatError: the bundle is malformed)."""
        from ..check.limits import check_bundle, check_spec
        check_spec(self.spec, manifest.get("options") or {}, self.limits, self.res.usage)
        names = [f"plans/{p.name}.json" for p in self.spec.problems]
        names += ["strategy.json", "counter_strategy.json", REFUTED_FILE]
        # every such file present is counted, listed or not (an unlisted one fails
        # the hashes, but is still read by the checks below)
        docs = {n: self.read(n) for n in names
                if n not in self.bad_files and (self.dir / n).is_file()}
        check_bundle(self.spec, docs, self.limits, self.res.usage)

    # ---------------------------------------------------------- 2. spec
    def load_spec(self, manifest) -> bool:
        from ..errors import RimmpError
        from ..lang.limits import SpecLimitError
        from ..lang.load import load_spec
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
                mine = Path(self.spec_file).read_bytes()
            except OSError as e:          # bad input of the reviewer: exit 2
                self.res.malformed(str(self.spec_file), f"the reviewer's spec is unreadable: "
                                                        f"{e.strerror or e}")
                return False
            if mine != data:
                self.fail(name, f"not byte-identical to the reviewer's spec {self.spec_file}")
                return False
            self.ok(f"{name} is byte-identical to {self.spec_file}")
        try:
            self.spec = load_spec(R.read_text(self.dir, name), file=name,
                                  limits=self.limits.grounding())
        except SpecLimitError as e:       # the loader's limits are the audit's: malformed
            raise R.BundleFormatError(name, f"line {e.line}:{e.column}: {e.message}") from None
        except RimmpError as e:
            self.fail(name, f"the spec copy does not load: {e}")
            return False
        except Exception as e:     # a loader defect on hostile input is still this file's
            self.fail(name, f"the spec copy does not load: {type(e).__name__}: "
                            f"{str(e).strip().splitlines()[-1] if str(e).strip() else ''}")
            return False
        if self.spec.name != manifest["spec"]:
            self.fail(name, f"spec '{self.spec.name}', but the manifest says "
                            f"'{manifest['spec']}'")
        self.ok(f"spec '{self.spec.name}' re-loaded from the bundle's {name}")
        self.vacuity(name)
        return True

    def vacuity(self, name: str) -> None:
        """The core's vacuity rule: a vacuous mission's claims are refused."""
        from ..check.vacuity import ERROR, findings
        for v in findings(self.spec.mission):
            if v.severity == ERROR:
                at = f"line {v.pos.line}: " if v.pos is not None else ""
                self.fail(name, f"{at}{v.message}")

    # ---------------------------------------------------------- 3. claims
    def expected_ids(self) -> list[str]:
        from .obligations import lemma_set
        ids = [f"problem {p.name}" for p in self.spec.problems]
        if self.spec.mission is not None:
            ids.append("mission")
        entries, robots = lemma_set(self.spec)
        scopes = list(dict.fromkeys(lem.scope for _, lem in entries))
        scopes += [f"robot {r['robot']}" for r in robots if r["status"] != "instantiated"]
        return ids + [f"braking invariant ({s})" for s in scopes]

    def claim_table(self, raw: list[dict]) -> list:
        """The typed claims, exactly one per expected id (failures for the rest)."""
        want = self.expected_ids()
        seen: dict[str, object] = {}
        for i, d in enumerate(raw):
            cid = d.get("id")
            if not isinstance(cid, str):
                self.fail(B.MANIFEST, f"claim {i} has no id")
                continue
            if cid in seen:
                self.fail(B.MANIFEST, "a second claim with this id (claims must be unique)",
                          cid)
                seen[cid] = None
                continue
            try:
                seen[cid] = claim_from_json(d)
            except ValueError as e:
                self.fail(B.MANIFEST, str(e), cid)
                seen[cid] = None
                continue
            if cid not in want:
                self.fail(B.MANIFEST, "not a claim this spec has (unknown problem, mission "
                                      "or lemma set)", cid)
                seen[cid] = None
        for cid in want:
            if cid not in seen:
                self.fail(B.MANIFEST, "missing: the spec needs this claim", cid)
        for cid, c in seen.items():
            if c is not None and cid != getattr(c, "id", None):
                self.fail(B.MANIFEST, "the id does not match the claim's subject", cid)
                seen[cid] = None
        good = [c for c in seen.values() if c is not None]
        if len(good) == len(want) == len(raw):
            self.ok(f"{len(good)} claims: one per problem, mission and lemma set, each "
                    "exactly what its facts give")
        return good

    # ---------------------------------------------------------- 4. problems
    def problem(self, c: ProblemClaim) -> None:
        n = self.failures()
        self.guard(c.file, c.id, self.problem_record, c)
        ok = self.failures() == n
        if c.status == SolverStatus.SAT:
            self.verdict(c.id, f"plan K={c.k}", Verdict.CERTIFIED if ok else Verdict.FAILED,
                         "re-checked by the trusted core" if ok else "see the failures")
        elif c.status == SolverStatus.UNKNOWN:
            self.verdict(c.id, f"unknown within K_max = {c.k_max}", Verdict.NOT_RECHECKED,
                         "nothing is claimed")
        if c.unsat_upto:
            text = (f"no plan within K_max = {c.k_max}" if c.status == SolverStatus.UNSAT
                    else f"no plan with K < {c.k}")
            self.unsat_part(c.id, text, c.file, ok, c.unsat_upto, problem=c.problem)

    def problem_record(self, c: ProblemClaim) -> None:
        from ..check.plan import check_plan
        problem = self.spec.problem(c.problem)
        d = self.read(c.file)
        if d is None:
            return
        if not isinstance(d, dict):
            raise ValueError("a plan record must be an object")
        if d.get("status") != str(c.status):
            self.fail(c.file, f"the claim is '{c.to_json()['claim']}' but the record's status "
                              f"is {d.get('status')!r}", c.id)
            return
        if d.get("k_max") != c.k_max or d.get("problem") != c.problem:
            self.fail(c.file, f"the record's k_max {d.get('k_max')!r} / problem "
                              f"{d.get('problem')!r} do not match the claim", c.id)
        horizons = d.get("horizons")
        mine = [h.get("status") for h in horizons] if isinstance(horizons, list) \
            and all(isinstance(h, dict) for h in horizons) else None
        primary = dict(c.answers).get(d.get("backend"))
        if mine is None or primary is None or [str(x) for x in primary] != mine:
            self.fail(c.file, "the record's per-K answers are not the claim's answers of "
                              f"{d.get('backend')!r}", c.id)
        kmax_option = (self.manifest_data.get("options") or {}).get("kmax")
        bound = problem.horizon if problem.horizon is not None else (
            self.spec.mission.horizon if self.spec.mission is not None else None)
        searched = kmax_option if kmax_option is not None else bound
        if c.k_max != searched:
            self.fail(B.MANIFEST, f"k_max {c.k_max} is not the K_max the bundle's options give "
                                  f"({searched})", c.id)
        if c.status != SolverStatus.SAT:
            return
        k = len(d.get("actions") or [])
        if d.get("k") != k or c.k != k:
            self.fail(c.file, f"the claim says K={c.k}, the record k={d.get('k')!r}, but it has "
                              f"{k} actions", c.id)
        for what, limit in (("the problem's horizon", bound), ("the recorded kmax", kmax_option),
                            ("K_max", c.k_max)):
            if isinstance(limit, int) and k > limit:
                self.fail(c.file, f"a plan with K={k} exceeds {what} ({limit})", c.id)
        types = self.spec.task(problem.task).var_types()
        check = check_plan(self.spec, plan_from_json(d, types), problem=problem)
        for f in check.failures:
            self.fail(c.file, f"check_plan: {f}", c.id)
        if check.ok:
            self.ok(f"{c.file}: plan K={k} re-checked by check_plan (exact)")

    def unsat_part(self, cid: str, text: str, file: str, record_ok: bool, upto: int,
                   **query) -> None:
        if not record_ok:
            self.verdict(cid, text, Verdict.FAILED, "see the failures")
            return
        if not self.use_solvers:
            self.verdict(cid, text, Verdict.NOT_RECHECKED, "no solvers were run")
            return
        from .rerun import rerun
        r = rerun(self.spec, upto, timeout=self.rerun_timeout, deadline=self.deadline(), **query)
        if r.budget and not r.refuted_by:
            self.verdict(cid, text, Verdict.NOT_RECHECKED, self.budget_note())
            return
        if r.confirmed:
            self.verdict(cid, text, Verdict.CONFIRMED,
                         f"re-run now: unsat on {' and '.join(b for b, _ in r.answers)}")
            return
        found = r.refuted_by
        why = (f"{found[0][0]} finds a plan at K = {found[0][1]}" if found else
               f"not unsat on two solvers: {r.summary()}")
        self.fail(file, f"'{text}' is not confirmed on re-run: {why}", cid)
        self.verdict(cid, text, Verdict.FAILED, why)

    # ---------------------------------------------------------- 5. mission
    def mission(self, c: MissionClaim) -> None:
        if c.status == GameStatus.UNKNOWN:
            self.verdict(c.id, "unknown", Verdict.NOT_RECHECKED, "nothing is claimed")
            return
        if c.computed != (self.spec.mission.system is None):
            self.fail(B.MANIFEST, "computed_moves does not match the spec's mission", c.id)
            self.verdict(c.id, str(c.status), Verdict.FAILED, "see the failures")
            return
        if c.rests_on_refuted and not self.guard(REFUTED_FILE, c.id, self.refuted, c):
            self.refuted_rows = []
            refuted_ok = False
        else:
            refuted_ok = True
        ok = self.guard(c.file, c.id, self.strategy, c)
        what = ("realizable: the strategy" if c.status == GameStatus.REALIZABLE
                else "unrealizable: the counter-strategy" + (
                    " against the recorded system moves" if c.computed else ""))
        self.verdict(c.id, what, Verdict.CERTIFIED if ok else Verdict.FAILED,
                     "re-checked by the trusted core" if ok else "see the failures")
        if c.rests_on_refuted:
            self.refuted_part(c, refuted_ok and ok)

    def refuted(self, c: MissionClaim) -> None:
        doc = self.read(REFUTED_FILE)
        if doc is None:
            self.fail(REFUTED_FILE, "missing: the claim rests on refuted pairs", c.id)
            return
        mission = self.spec.mission
        rows = doc.get("pairs") if isinstance(doc, dict) else None
        if not isinstance(rows, list) or doc.get("k_max") != mission.horizon \
                or doc.get("task") != mission.task:
            raise ValueError("needs 'pairs', the mission's task and its horizon as 'k_max'")
        if len(rows) != c.refuted:
            self.fail(REFUTED_FILE, f"{len(rows)} pairs, the claim says {c.refuted}", c.id)
        names = {v.name for v in mission.variables}
        for i, r in enumerate(rows):
            if not isinstance(r, dict) or set(r) != {"source", "target", "k_max", "answers"}:
                raise ValueError(f"pair {i} needs exactly source, target, k_max and answers")
            if not all(isinstance(r[k], dict) and set(r[k]) == names
                       for k in ("source", "target")):
                raise ValueError(f"pair {i}: source and target must value the mission "
                                 "variables")
            if r["k_max"] != mission.horizon or not isinstance(r["answers"], dict) \
                    or not r["answers"] or any(a != ["unsat"] * (mission.horizon + 1)
                                                for a in r["answers"].values()):
                self.fail(REFUTED_FILE, f"pair {i}: K_max must be the mission's horizon "
                                        f"({mission.horizon}) and every K's answer unsat", c.id)
        self.refuted_rows = rows

    def refuted_part(self, c: MissionClaim, ok: bool) -> None:
        used = [r for r in self.refuted_rows
                if (_key(r["source"]), _key(r["target"])) in self.refuted_used]
        text = (f"no other system move: {len(used)} refuted pair(s) the counter-strategy "
                f"relies on (of {len(self.refuted_rows)} recorded)")
        if not ok:
            self.verdict(c.id, text, Verdict.FAILED, "see the failures")
            return
        from ..check.limits import check_reruns
        check_reruns(len(used), self.limits, self.res.usage)      # before any pair is re-run
        if not self.use_solvers:
            self.verdict(c.id, text, Verdict.NOT_RECHECKED, "no solvers were run")
            return
        from .rerun import rerun
        upto = self.spec.mission.horizon + 1
        bad, late = [], 0
        for i, r in enumerate(self.refuted_rows):
            if r not in used:
                continue
            rr = rerun(self.spec, upto, source=r["source"], target=r["target"],
                       timeout=self.rerun_timeout, deadline=self.deadline())
            if rr.budget and not rr.refuted_by:
                late += 1
            elif not rr.confirmed:
                found = rr.refuted_by
                why = (f"{found[0][0]} finds a plan at K = {found[0][1]}" if found else
                       f"not unsat on two solvers: {rr.summary()}")
                self.fail(REFUTED_FILE, f"pair {i} ({_show(r['source'])} -> "
                                        f"{_show(r['target'])}) is not confirmed: {why}", c.id)
                bad.append(i)
        if bad:
            self.verdict(c.id, text, Verdict.FAILED, f"{len(bad)} pair(s) not confirmed")
        elif late:
            self.verdict(c.id, text, Verdict.NOT_RECHECKED,
                         f"{len(used) - late} of {len(used)} pair(s) re-run now and unsat on two "
                         f"solvers; {self.budget_note().replace('this re-run', 'the rest')}")
        else:
            self.verdict(c.id, text, Verdict.CONFIRMED, "every pair re-run now: unsat on two "
                                                        "solvers")

    def strategy(self, c: MissionClaim) -> None:
        from ..check.plan import check_plan
        from ..check.strategy import Evidence, check_outcome
        mission = self.spec.mission
        owner = "sys" if c.status == GameStatus.REALIZABLE else "env"
        file = c.file
        doc = self.read(file)
        if doc is None:
            if file not in self.bad_files:
                self.fail(file, f"missing: the mission claim is '{c.status}'", c.id)
            return
        if not isinstance(doc, dict) or doc.get("owner") != owner:
            self.fail(file, f"owner {doc.get('owner') if isinstance(doc, dict) else None!r}, "
                            f"but the claim needs {owner!r}", c.id)
            return
        plans, task = {}, None
        if c.computed:
            task = self.spec.task(mission.task)
            types = task.var_types()
            for i, mv in enumerate(doc.get("moves") or []):
                src, dst, rec = mv.get("source"), mv.get("target"), mv.get("plan") or {}
                plans[(_key(src), _key(dst))] = rec
                where = f"move {i} ({_show(src)} -> {_show(dst)})"
                k = len(rec.get("actions") or [])
                if rec.get("k") != k:
                    self.fail(file, f"{where}: k {rec.get('k')!r} but {k} actions", c.id)
                if mission.horizon is not None and k > mission.horizon:
                    self.fail(file, f"{where}: a plan with K={k} exceeds the mission's horizon "
                                    f"({mission.horizon})", c.id)
                check = check_plan(self.spec, plan_from_json(rec, types), source=src,
                                   target=dst, task=task.name)
                for f in check.failures:
                    self.fail(file, f"{where}: check_plan: {f}", c.id)
        refuted = frozenset((_key(r["source"]), _key(r["target"])) for r in self.refuted_rows) \
            if c.rests_on_refuted else None
        graph = {k: doc.get(k) for k in ("owner", "nodes", "initial", "edges")}
        check = check_outcome(mission, graph, None,
                              Evidence(plans, task, refuted, mission.horizon))
        self.refuted_used = check.refuted_used
        for f in check.failures:
            self.fail(file, f"verify: {f}", c.id)
        if check.ok:
            what = "strategy" if owner == "sys" else "counter-strategy"
            self.ok(f"{file}: {what} re-checked ({len(graph['nodes'])} nodes, Spot emptiness"
                    + (f"; {len(plans)} computed moves re-checked by check_plan)" if c.computed
                       else ")"))

    # ---------------------------------------------------------- 6. lemmas, README
    def lemmas(self, manifest, claims: list[LemmaClaim]) -> None:
        from .audit_lemmas import check_lemmas
        check_lemmas(self, manifest, claims)

    def readme(self, manifest) -> None:
        from .readme import readme_text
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


def _key(s) -> tuple:
    return tuple(sorted(dict(s or {}).items()))


def _show(s) -> str:
    return ", ".join(f"{k}={v}" for k, v in sorted(dict(s or {}).items()))


__all__ = ["audit", "AuditResult", "AuditFailure", "ClaimVerdict", "Verdict"]
