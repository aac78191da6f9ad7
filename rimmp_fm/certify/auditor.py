"""``audit``: re-verify a certificate bundle without trusting the tool's encoder.

Checked (every failure is listed with its file and reason; a checker returns,
it does not raise — STYLE item 11):

1. the manifest: readable, of this format (else the bundle is *malformed*);
   the sha256 of every file it lists, and no unlisted file.  The manifest is
   the root: its own sha256 (printed) is what a reviewer compares with the
   published one, and its claims are checked for consistency below;
2. the spec, re-loaded from the bundle's own copy; a claim for every problem
   and for the mission, and no unsat-based claim marked ``certified``;
3. every plan claim: the plan re-checked from its JSON by
   :func:`rimmp_fm.tmp.check.check_plan` (exact rationals; it shares no code
   with the encoder);
4. the strategy or counter-strategy: its outcome graph by
   :func:`rimmp_fm.mission.verify.check_outcome` (moves by brute force, Spot
   emptiness), and the plan of every computed move by ``check_plan`` from its
   source to its target state;
5. the lemmas: their text is the statement rimmp-fm derives from the spec
   (no lemma swapped for an easier one), and each ``.smt2`` re-runs on two
   solvers, each with its own parser, and must give what results.json says.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

from . import bundle as B
from .discharge import SOLVERS
from .serialize import bundle_plan_types, plan_from_json, read_json, sha256

PASSED, FAILED, MALFORMED = "passed", "failed", "malformed"
CHECKABLE = {"plan", "realizable", "unrealizable", "lemmas"}   # lemmas: polynomial certificates


@dataclass(frozen=True)
class AuditFailure:
    file: str
    reason: str

    def __str__(self) -> str:
        return f"{self.file}: {self.reason}"


@dataclass
class AuditResult:
    """``status``: passed / failed / malformed; ``failures``: every (file, reason);
    ``checked``: what was verified; ``claims``: the manifest's claims."""

    path: Path
    status: str = PASSED
    failures: list[AuditFailure] = field(default_factory=list)
    checked: list[str] = field(default_factory=list)
    claims: list[dict] = field(default_factory=list)
    manifest_sha256: str | None = None

    @property
    def ok(self) -> bool:
        return self.status == PASSED

    @property
    def exit_code(self) -> int:
        return {PASSED: 0, FAILED: 1}.get(self.status, 2)

    def fail(self, file: str, reason: str) -> None:
        self.failures.append(AuditFailure(file, reason))
        if self.status == PASSED:
            self.status = FAILED

    def malformed(self, file: str, reason: str) -> "AuditResult":
        self.failures.append(AuditFailure(file, reason))
        self.status = MALFORMED
        return self

    def lines(self) -> list[str]:
        out = [f"audit of {self.path}: {self.status}"]
        if self.manifest_sha256:
            out.append(f"  manifest sha256 {self.manifest_sha256} (compare with the published one)")
        out += [f"  ok    {c}" for c in self.checked]
        out += [f"  FAIL  {f}" for f in self.failures]
        return out

    def to_json(self) -> dict:
        return {"path": str(self.path), "status": self.status, "ok": self.ok,
                "manifest_sha256": self.manifest_sha256,
                "failures": [{"file": f.file, "reason": f.reason} for f in self.failures],
                "checked": list(self.checked)}


def audit(bundle_dir, *, solvers=SOLVERS, lemma_timeout: float | None = 60.0, jobs: int = 1,
          lemmas: bool = True) -> AuditResult:
    """Audit the bundle at ``bundle_dir`` (``lemmas=False`` skips the solver runs)."""
    res = AuditResult(Path(bundle_dir))
    try:
        _Audit(res, solvers, lemma_timeout, jobs, lemmas).run()
    except Exception as e:  # a checker returns: an unforeseen defect is a failure too
        res.fail("(bundle)", f"could not be audited: {type(e).__name__}: {e}")
    return res


def _safe_name(name) -> bool:
    p = PurePosixPath(str(name))
    return isinstance(name, str) and not p.is_absolute() and ".." not in p.parts and name != ""


class _Audit:
    def __init__(self, res: AuditResult, solvers, timeout, jobs, lemmas: bool):
        self.res, self.dir = res, res.path
        self.solvers, self.timeout, self.jobs, self.do_lemmas = solvers, timeout, jobs, lemmas
        self.spec = None
        self.bad_files: set[str] = set()

    def fail(self, file, reason):
        self.res.fail(file, reason)

    def ok(self, what):
        self.res.checked.append(what)

    def run(self) -> None:
        if not self.dir.is_dir():
            self.res.malformed(str(self.dir), "not a directory")
            return
        manifest = self.manifest()
        if manifest is None:
            return
        self.hashes(manifest["files"])
        if not self.load_spec(manifest):
            return
        claims = self.res.claims = manifest["claims"]
        bad = [i for i, c in enumerate(claims) if not isinstance(c.get("id"), str)]
        for i in bad:
            self.fail(B.MANIFEST, f"claim {i} has no id")
        claims = [c for i, c in enumerate(claims) if i not in bad]
        self.guard(B.MANIFEST, self.claim_table, claims)
        for c in claims:
            file = f"plans/{c['id'].removeprefix('problem ')}.json"
            if c.get("kind") == "plan":
                self.guard(file, self.plan, c)
            elif c.get("kind") == "no-plan":
                self.guard(file, self.unsat_record, c)
        mission = next((c for c in claims if c.get("id") == "mission"), None)
        if mission is not None and mission.get("kind") in ("realizable", "unrealizable"):
            file = "strategy.json" if mission["kind"] == "realizable" else "counter_strategy.json"
            self.guard(file, self.strategy, mission)
        self.guard(B.RESULTS, self.lemmas, manifest, claims)

    def guard(self, file: str, check, *args) -> None:
        """Run one check; malformed content it trips over is a failure of ``file``."""
        try:
            check(*args)
        except Exception as e:
            self.fail(file, f"malformed content: {type(e).__name__}: {e}")

    # ---------------------------------------------------------- 1. manifest, hashes
    def manifest(self) -> dict | None:
        path = self.dir / B.MANIFEST
        try:
            m = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            self.res.malformed(B.MANIFEST, f"unreadable: {e}")
            return None
        if not isinstance(m, dict) or m.get("format") != B.FORMAT:
            self.res.malformed(B.MANIFEST, f"not a {B.FORMAT!r} manifest")
            return None
        files, claims = m.get("files"), m.get("claims")
        if not isinstance(files, dict) or not isinstance(claims, list) \
                or not all(isinstance(c, dict) for c in claims) or "spec" not in m:
            self.res.malformed(B.MANIFEST, "needs 'spec', a 'files' object and a 'claims' list")
            return None
        self.res.manifest_sha256 = sha256(path)
        if m.get("format_version") != B.FORMAT_VERSION:
            self.res.malformed(B.MANIFEST, f"format_version {m.get('format_version')!r}, this "
                                           f"auditor reads {B.FORMAT_VERSION}")
            return None
        return m

    def hashes(self, files: dict) -> None:
        good = 0
        for name, digest in files.items():
            if not _safe_name(name):
                self.fail(B.MANIFEST, f"file name {name!r} leaves the bundle")
                continue
            path = self.dir / name
            if path.is_symlink():
                self.fail(name, "a symbolic link: bundle files must be plain files")
                self.bad_files.add(name)
            elif not path.is_file():
                self.fail(name, "missing (listed in the manifest)")
                self.bad_files.add(name)
            elif sha256(path) != digest:
                self.fail(name, "sha256 differs from the manifest: modified after signing")
                self.bad_files.add(name)
            else:
                good += 1
        for name in B.bundle_files(self.dir):
            if name not in files:
                self.fail(name, "not listed in the manifest (unsigned content)")
        if good == len(files):
            self.ok(f"sha256 of all {good} files matches the manifest")

    # ---------------------------------------------------------- 2. spec and claims
    def load_spec(self, manifest) -> bool:
        from ..errors import RimmpError
        from ..lang.load import load_spec
        name = manifest.get("spec_file", B.SPEC_FILE)
        if not _safe_name(name) or not (self.dir / name).is_file():
            self.fail(str(name), "the spec copy is missing")
            return False
        try:
            self.spec = load_spec(self.dir / name)
        except RimmpError as e:
            self.fail(str(name), f"the spec copy does not load: {e}")
            return False
        if self.spec.name != manifest["spec"]:
            self.fail(str(name), f"spec '{self.spec.name}', but the manifest says "
                                 f"'{manifest['spec']}'")
        self.ok(f"spec '{self.spec.name}' re-loaded from the bundle's {name}")
        return True

    def claim_table(self, claims) -> None:
        ids = {c.get("id"): c for c in claims}
        for p in self.spec.problems:
            c = ids.get(f"problem {p.name}")
            if c is None or c.get("kind") not in ("plan", "no-plan", "unknown"):
                self.fail(B.MANIFEST, f"no claim for problem {p.name}")
        if self.spec.mission is not None and "mission" not in ids:
            self.fail(B.MANIFEST, "no claim for the mission")
        for c in claims:
            if c.get("certified") is True and c.get("kind") not in CHECKABLE:
                self.fail(B.MANIFEST, f"claim '{c.get('id')}' ({c.get('kind')}) is marked "
                                      "certified, but no checker can certify it")
            if c.get("kind") == "unrealizable" and c.get("certified") is True \
                    and self.spec.mission is not None and self.spec.mission.system is None:
                self.fail(B.MANIFEST, "an unrealizable computed mission rests on unsat "
                                      "answers: it cannot be marked certified")

    # ---------------------------------------------------------- 3. plans
    def read(self, name: str):
        try:
            return read_json(self.dir / name)
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            if name not in self.bad_files:
                self.fail(name, f"unreadable: {e}")
            return None

    def plan(self, claim) -> None:
        from ..tmp.check import check_plan
        name = claim["id"].removeprefix("problem ")
        file = f"plans/{name}.json"
        if name not in {p.name for p in self.spec.problems}:
            self.fail(B.MANIFEST, f"claim for an unknown problem {name!r}")
            return
        d = self.read(file)
        if d is None:
            return
        problem = self.spec.problem(name)
        k = len(d.get("actions") or [])
        if d.get("status") != "sat" or d.get("k") != k or claim.get("k") != k \
                or claim.get("claim") != f"plan K={k}":
            self.fail(file, f"the claim '{claim.get('claim')}' does not match the plan "
                            f"(status {d.get('status')!r}, k {d.get('k')!r}, {k} actions)")
        types = bundle_plan_types(self.spec, problem.task)
        check = check_plan(self.spec, plan_from_json(d, types), problem=problem)
        for f in check.failures:
            self.fail(file, f"check_plan: {f}")
        if check.ok:
            self.ok(f"{file}: plan K={k} re-checked by check_plan (exact)")
        shorter = next((c for c in self.res.claims if c.get("id") == f"problem {name} (shortest)"),
                       None)
        if shorter is not None and shorter.get("claim") != f"no plan with K < {k}":
            self.fail(B.MANIFEST, f"claim '{shorter.get('claim')}' does not match the plan "
                                  f"K={k} of problem {name}")

    def unsat_record(self, claim) -> None:
        name = claim["id"].removeprefix("problem ")
        if name not in {p.name for p in self.spec.problems}:
            self.fail(B.MANIFEST, f"claim for an unknown problem {name!r}")
            return
        d = self.read(f"plans/{name}.json")
        if d is not None and d.get("status") != "unsat":
            self.fail(f"plans/{name}.json", f"the claim is '{claim.get('claim')}' but the "
                                            f"record's status is {d.get('status')!r}")

    # ---------------------------------------------------------- 4. strategy
    def strategy(self, claim) -> None:
        from ..mission.games import mission_formula
        from ..mission.verify import Evidence, check_outcome
        from ..tmp.check import check_plan
        mission = self.spec.mission
        owner = "sys" if claim["kind"] == "realizable" else "env"
        file = "strategy.json" if owner == "sys" else "counter_strategy.json"
        doc = self.read(file)
        if doc is None:
            if file not in self.bad_files:
                self.fail(file, f"missing: the mission claim is '{claim['kind']}'")
            return
        if doc.get("owner") != owner:
            self.fail(file, f"owner {doc.get('owner')!r}, but the claim needs {owner!r}")
            return
        computed = mission.system is None
        plans, task = {}, None
        if computed:
            task = self.spec.task(mission.task)
            types = bundle_plan_types(self.spec, task.name)
            for i, mv in enumerate(doc.get("moves") or []):
                src, dst, rec = mv.get("source"), mv.get("target"), mv.get("plan") or {}
                plans[(_key(src), _key(dst))] = rec
                check = check_plan(self.spec, plan_from_json(rec, types), source=src,
                                   target=dst, task=task.name)
                for f in check.failures:
                    self.fail(file, f"move {i} ({_show(src)} -> {_show(dst)}): check_plan: {f}")
        graph = {k: doc.get(k) for k in ("owner", "nodes", "initial", "edges")}
        check = check_outcome(mission, graph, mission_formula(mission), Evidence(plans, task))
        for f in check.failures:
            self.fail(file, f"verify: {f}")
        if check.ok:
            what = "strategy" if owner == "sys" else "counter-strategy"
            self.ok(f"{file}: {what} re-checked ({len(graph['nodes'])} nodes, Spot emptiness"
                    + (f"; {len(plans)} computed moves re-checked by check_plan)" if computed
                       else ")"))

    # ---------------------------------------------------------- 5. lemmas
    def lemmas(self, manifest, claims) -> None:
        from .audit_lemmas import check_lemmas
        check_lemmas(self, manifest, claims)


def _key(s) -> tuple:
    return tuple(sorted(dict(s or {}).items()))


def _show(s) -> str:
    return ", ".join(f"{k}={v}" for k, v in sorted(dict(s or {}).items()))


__all__ = ["audit", "AuditResult", "AuditFailure"]
