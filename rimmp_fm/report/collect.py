"""What a report shows, gathered without trusting the bundle's own words.

The verdicts come from running the audit in-process (its ``to_json()``); the
spec is re-loaded from the bundle's spec copy; plans and strategies are read
through the trusted core's strict reader (:mod:`rimmp_fm.check.reader`) and
decoded with the re-loaded spec's types.  The bundle's README and claim
sentences are never shown as authority: what the page says about a claim is
the audit's verdict, and what it says about the spec is derived from the spec.
"""
from __future__ import annotations

import datetime as _dt
import platform
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .._version import __version__
from ..check import reader as R


@dataclass(frozen=True)
class AuditOptions:
    """The options the audit was run with (shown in the provenance header)."""

    use_solvers: bool = True
    lemmas: bool = True
    solver_budget: float | None = None
    timeout: float | None = 60.0
    jobs: int = 1
    spec_file: str | None = None

    def words(self) -> list[str]:
        out = ["--no-solvers" if not self.use_solvers else "solvers run"]
        if self.use_solvers and not self.lemmas:
            out.append("--no-lemmas")
        if self.solver_budget is not None:
            out.append(f"solver budget {self.solver_budget:g} s")
        if self.timeout is not None:
            out.append(f"{self.timeout:g} s per lemma and solver")
        if self.spec_file:
            out.append(f"--spec {self.spec_file}")
        return out


@dataclass
class Evidence:
    """Everything one report page is made from."""

    bundle: Path
    audit: dict[str, Any]                  # AuditResult.to_json()
    exit_code: int
    seconds: float                         # the audit's wall time
    options: AuditOptions
    argv: list[str]
    date: str
    manifest: dict[str, Any] | None = None
    spec: Any = None                       # the spec re-loaded from the bundle's copy
    spec_text: str | None = None
    plans: dict[str, Any] = field(default_factory=dict)      # problem name -> decoded plan
    strategy: dict[str, Any] | None = None                   # strategy or counter_strategy
    strategy_file: str | None = None
    move_plans: list[tuple[dict, dict, Any]] = field(default_factory=list)  # (src, dst, plan)
    results: dict[str, Any] | None = None                    # lemmas/results.json
    certificates: dict[str, Any] = field(default_factory=dict)   # rel path -> cert doc
    versions: dict[str, str] = field(default_factory=dict)        # of this run
    unreadable: list[str] = field(default_factory=list)      # what could not be shown


def tool_versions() -> dict[str, str]:
    """The versions of this run: rimmp-fm, Python and the solvers the audit uses."""
    out = {"rimmp-fm": __version__,
           "Python": f"{platform.python_implementation()} {platform.python_version()}"}
    try:
        import z3
        out["z3"] = z3.get_version_string()
    except Exception:  # a missing solver is shown as missing, never guessed
        out["z3"] = "not importable"
    try:
        import cvc5
        v = cvc5.Solver().getVersion()
        out["cvc5"] = v.decode() if isinstance(v, bytes) else str(v)
    except Exception:
        out["cvc5"] = "not importable"
    try:
        import spot
        out["Spot"] = spot.version()
    except Exception:
        out["Spot"] = "not importable"
    commit = _commit()
    if commit:
        out["commit"] = commit
    return out


def _commit() -> str | None:
    """The git commit of the installed source tree, when it is a checkout."""
    import subprocess
    here = Path(__file__).resolve().parents[2]
    if not (here / ".git").exists():
        return None
    try:
        r = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True,
                           text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    if r.returncode != 0:
        return None
    dirty = subprocess.run(["git", "-C", str(here), "status", "--porcelain",
                            "--untracked-files=no"], capture_output=True, text=True, timeout=5)
    return r.stdout.strip() + (" (with uncommitted changes)" if dirty.stdout.strip() else "")


def collect(bundle_dir, *, options: AuditOptions = AuditOptions(), argv: list[str] | None = None,
            result=None, seconds: float | None = None) -> Evidence:
    """Run the audit on ``bundle_dir`` (or take its ``result``, an
    :class:`~rimmp_fm.certify.auditing.auditor.AuditResult` that took ``seconds``) and read
    what the page draws."""
    from ..check.limits import LIMITS
    budget = options.solver_budget if options.solver_budget is not None else LIMITS.solver_seconds
    if result is None:
        from ..certify.auditing.auditor import audit
        t0 = time.monotonic()
        result = audit(bundle_dir, lemma_timeout=options.timeout, jobs=options.jobs,
                       lemmas=options.lemmas, use_solvers=options.use_solvers,
                       spec_file=options.spec_file, solver_budget=budget)
        seconds = time.monotonic() - t0
    ev = Evidence(Path(bundle_dir), result.to_json(), int(result.exit_code), seconds or 0.0,
                  AuditOptions(options.use_solvers, options.lemmas, budget, options.timeout,
                               options.jobs, options.spec_file),
                  list(argv or []), _dt.datetime.now(_dt.timezone.utc).strftime(
                      "%Y-%m-%d %H:%M:%S UTC"))
    ev.versions = tool_versions()
    _read(ev)
    return ev


def _try(ev: Evidence, what: str, fn, *args):
    try:
        return fn(*args)
    except Exception as e:   # a page is still written; what it cannot show is named
        ev.unreadable.append(f"{what}: {type(e).__name__}: {e}")
        return None


def _read(ev: Evidence) -> None:
    root = ev.bundle
    if not root.is_dir() or root.is_symlink():
        return
    got = _try(ev, "manifest.json", R.read_manifest, root)
    if got is None:
        return
    ev.manifest = got[0]
    text = _try(ev, "spec.rimmp", R.read_text, root, "spec.rimmp")
    if text is None:
        return
    ev.spec_text = text
    from ..lang.load import load_spec
    ev.spec = _try(ev, "spec.rimmp", lambda: load_spec(text, file="spec.rimmp"))
    if ev.spec is None:
        return
    from ..check.decode import plan_from_json
    for p in ev.spec.problems:
        name = f"plans/{p.name}.json"
        if not (root / name).is_file():
            continue
        doc = _try(ev, name, R.read_json, root, name)
        if isinstance(doc, dict) and doc.get("status") == "sat":
            types = ev.spec.task(p.task).var_types()
            plan = _try(ev, name, plan_from_json, doc, types)
            if plan is not None:
                ev.plans[p.name] = plan
    for name in ("strategy.json", "counter_strategy.json"):
        if (root / name).is_file():
            doc = _try(ev, name, R.read_json, root, name)
            if isinstance(doc, dict):
                ev.strategy, ev.strategy_file = doc, name
                break
    mission = ev.spec.mission
    if ev.strategy is not None and mission is not None and mission.task is not None:
        types = ev.spec.task(mission.task).var_types()
        for i, mv in enumerate(ev.strategy.get("moves") or []):
            if not isinstance(mv, dict):
                continue
            plan = _try(ev, f"{ev.strategy_file} move {i}", plan_from_json,
                        mv.get("plan") or {}, types)
            if plan is not None:
                ev.move_plans.append((dict(mv.get("source") or {}),
                                      dict(mv.get("target") or {}), plan))
    if (root / "lemmas/results.json").is_file():
        doc = _try(ev, "lemmas/results.json", R.read_json, root, "lemmas/results.json")
        if isinstance(doc, dict):
            ev.results = doc
    for row in (ev.results or {}).get("lemmas") or []:
        cert = (row.get("certificate") or {}).get("file") if isinstance(row, dict) else None
        if isinstance(cert, str) and R.safe_name(cert) and (root / cert).is_file():
            doc = _try(ev, cert, R.read_json, root, cert)
            if doc is not None:
                ev.certificates[cert] = doc


__all__ = ["AuditOptions", "Evidence", "collect", "tool_versions"]
