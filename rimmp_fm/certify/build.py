"""``certify``: run the pipeline on a spec and write its certificate bundle.

Plans for every ``problem`` (ITMP, seed Alg. 2), the mission strategy or
counter-strategy (seed Sec. V), the braking-invariant lemmas (DESIGN.md
"Braking invariant") discharged by two solvers, then the bundle of
:mod:`.bundle` with a manifest of claims (:mod:`.claims`).  UNSAT claims
("no plan within K_max", "no shorter plan") are re-derived by a second SMT
backend (``confirm``) when one is given, and each K of them carries an
unsat certificate of the core's own query when the certifying producer finds
one (:mod:`.unsatcerts`): the audit certifies those.  Signed files hold no wall-clock time (``timings.json`` is
unsigned), so certifying the same spec twice gives the same bundle.
"""
from __future__ import annotations

import dataclasses
import os
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .._version import __version__
from . import bundle as B
from .claims import REFUTED_FILE, lemma_claims, mission_claim, problem_claim
from .discharge import SOLVERS
from .obligations import lemma_set, results_json, run_lemmas, write_lemmas
from .readme import readme_text
from .serialize import plan_json, write_json
from .unsatcerts import write_unsat_certificates

if TYPE_CHECKING:
    from ..lang.model import Spec

EXIT_OK, EXIT_FAILS, EXIT_UNKNOWN = 0, 1, 3


@dataclass
class CertifyResult:
    """What :func:`certify` returns: the bundle's path and manifest, and the answers."""

    path: Path
    manifest: dict
    plans: dict[str, Any] = field(default_factory=dict)      # problem name -> PlanResult
    synthesis: Any = None                                     # SynthesisResult | None
    lemmas: dict = field(default_factory=dict)                # lemmas/results.json
    timings: dict = field(default_factory=dict)

    @property
    def claims(self) -> list[dict]:
        return self.manifest["claims"]

    @property
    def exit_code(self) -> int:
        """1 if a property fails (no plan, unrealizable, a refuted lemma), else 3 if
        something is undecided (unknown, disputed, a lemma not discharged), else 0."""
        kinds = {c["kind"] for c in self.claims}
        statuses = {c.get("status") for c in self.claims if c["kind"] == "lemmas"
                    and not c.get("certified")}        # certified lemmas need no solver
        refuted = any(c["kind"] == "lemmas" and c.get("status") == "refuted"
                      for c in self.claims)            # a refuted margin stays a failure
        mission = {c["status"] for c in self.claims if c["kind"] == "mission"}
        if "no-plan" in kinds or "unrealizable" in mission or refuted:
            return EXIT_FAILS
        if "unknown" in kinds or "unknown" in mission or statuses - {"discharged"} \
                or any("disputed" in (c.get("evidence"), c.get("shorter_evidence"))
                       for c in self.claims):
            return EXIT_UNKNOWN
        return EXIT_OK

    def lines(self) -> list[str]:
        """What was certified, one line per claim (for the CLI)."""
        from .serialize import sha256
        digest = sha256(self.path / B.MANIFEST)
        out = [f"certificate bundle: {self.path} (manifest sha256 {digest})"]
        for c in self.claims:
            tag = ((c.get("statement_by") if c["kind"] == "lemmas" else None) or "certified"
                   if c.get("certified") else
                   c.get("statement_by") or f"not certified ({c.get('evidence')})")
            out.append(f"  {c['id']}: {c['claim']} -- {tag}")
        return out


def _other_backend(backend: str) -> str:
    return "cvc5" if backend != "cvc5" else "z3"


def certify(spec: Spec | str | os.PathLike[str], out_dir, *, backend: str = "z3",
            game: str = "spot", jobs: int = 1, confirm: str | None = "auto",
            k_max: int | None = None, timeout: float | None = None,
            lemma_timeout: float | None = 60.0, solvers=SOLVERS, progress: bool = False,
            kmax: int | None = None) -> CertifyResult:
    """Run the pipeline on ``spec`` (a Spec, a path or spec text) and write its
    certificate bundle to ``out_dir`` (replacing a previous bundle there).

    ``backend``: SMT backend of ITMP; ``confirm``: the second backend that
    re-derives unsat claims ("auto": cvc5, or z3 when ``backend`` is cvc5;
    None: no confirmation); ``game``: spot or tulip; ``jobs``: worker
    processes for the mission's ITMP calls and the lemma solvers (1 keeps
    the plans reproducible); ``k_max``/``timeout``: as for :func:`rimmp_fm.plan`
    (``kmax=`` is the old spelling of ``k_max``: deprecated);
    ``lemma_timeout``: seconds per lemma and solver; ``solvers``: the two (or
    more) solvers that discharge the lemmas.
    """
    from ..lang.session import as_spec
    from ..tmp import plan
    t0 = time.perf_counter()
    if kmax is not None:
        warnings.warn("certify(kmax=) is deprecated: use k_max=", DeprecationWarning, stacklevel=2)
        if k_max is not None and k_max != kmax:
            raise TypeError("certify() got both k_max and its deprecated spelling kmax")
        k_max = kmax
    kmax = k_max
    spec = as_spec(spec)
    if not spec.text:
        from ..errors import RimmpError
        raise RimmpError("certify needs the spec text (load it with rimmp_fm.load_spec)")
    confirm = _other_backend(backend) if confirm == "auto" else confirm
    out = B.prepare(Path(out_dir))
    (out / B.SPEC_FILE).write_text(spec.text, encoding="utf-8")
    timings: dict[str, Any] = {"problems": {}, "lemmas": {}}
    claims: list[dict] = []
    result = CertifyResult(out, {}, timings=timings)

    for p in spec.problems:
        t1 = time.perf_counter()
        res = plan(spec, problem=p.name, backend=backend, k_max=kmax, timeout=timeout,
                   minimize=True)
        result.plans[p.name] = res
        write_json(out / "plans" / f"{p.name}.json", plan_json(res))
        second = None
        if confirm and (res.status == "unsat" or (res.status == "sat" and res.k and res.shortest)):
            upto = res.k_max if res.status == "unsat" else res.k - 1
            second = plan(spec, problem=p.name, backend=confirm, k_max=upto, timeout=timeout)
        claim = problem_claim(p.name, res, second, confirm)
        certs = write_unsat_certificates(out, spec, claim.unsat_upto, p.name, problem=p.name)
        claims.append(dataclasses.replace(claim, unsat_certificates=certs).to_json())
        timings["problems"][p.name] = {"seconds": round(time.perf_counter() - t1, 3),
                                       "per_k": [round(h.seconds, 4) for h in res.horizons]}

    if spec.mission is not None:
        t1 = time.perf_counter()
        result.synthesis = syn = _synthesize(spec, game, backend, jobs, timeout, progress)
        _write_strategy(out, syn)
        claim = mission_claim(syn)
        if claim.rests_on_refuted:
            refuted = refuted_json(spec, syn, backend)
            write_json(out / REFUTED_FILE, refuted)
            for i, r in enumerate(refuted["pairs"]):
                write_unsat_certificates(out, spec, r["k_max"] + 1, f"pair-{i}",
                                         source=r["source"], target=r["target"],
                                         task=spec.mission.task)
        claims.append(claim.to_json())
        timings["mission"] = {"seconds": round(time.perf_counter() - t1, 3)}

    t1 = time.perf_counter()
    entries, robots = lemma_set(spec)
    write_lemmas(out, entries)
    rows, versions, seconds = run_lemmas(out, entries, solvers, lemma_timeout,
                                         jobs if jobs and jobs > 0 else (os.cpu_count() or 1))
    result.lemmas = results_json(rows, versions, robots, solvers)
    write_json(out / B.RESULTS, result.lemmas)
    claims += [c.to_json() for c in lemma_claims(result.lemmas)]
    timings["lemmas"] = {"seconds": round(time.perf_counter() - t1, 3), "per_file": seconds}

    head = {"tool": "rimmp-fm", "tool_version": __version__, "spec": spec.name,
            "spec_file": B.SPEC_FILE,
            "options": {"backend": backend, "confirm": confirm, "game": game, "kmax": kmax},
            "versions": _versions(versions), "claims": claims}
    (out / B.README).write_text(readme_text(head, result.lemmas), encoding="utf-8")
    timings["total_seconds"] = round(time.perf_counter() - t0, 3)
    write_json(out / "timings.json", timings)
    result.manifest = B.write_manifest(out, head)
    return result


def _synthesize(spec, game, backend, jobs, timeout, progress):
    from ..mission import synthesize
    from .planner import WitnessPlanner
    planner = None
    if spec.mission.system is None:
        planner = WitnessPlanner(backend, spec.mission.horizon, timeout)
    return synthesize(spec, game=game, backend=backend, jobs=jobs if jobs and jobs > 0 else None,
                      planner=planner, progress=progress)


def _write_strategy(out: Path, syn) -> str | None:
    """strategy.json / counter_strategy.json: the outcome graph and the plan of every
    computed system move on it (once per source/target pair)."""
    g = syn.graph
    if g is None:
        return None
    data = g.to_json(syn.arena)
    name = "strategy.json" if g.owner == "sys" else "counter_strategy.json"
    doc = {"owner": data["owner"], "game": syn.counter_strategy_game or syn.game,
           "computed_moves": bool(syn.arena.computed), **data, "moves": []}
    if syn.arena.computed:
        by_id = {n.id: n for n in g.nodes}
        seen = set()
        for a, b, mv in g.edges:
            na, nb = by_id[a], by_id[b]
            if na.turn != "sys" or (na.state, nb.state) in seen:
                continue
            seen.add((na.state, nb.state))
            rec = syn.arena.plans.get((na.state, nb.state))
            if rec is not None and rec.get("actions"):
                doc["moves"].append({"source": syn.arena.space.as_dict(syn.arena.states[na.state]),
                                     "target": syn.arena.space.as_dict(syn.arena.states[nb.state]),
                                     "plan": rec})
    write_json(out / name, doc)
    return name


def refuted_json(spec, syn, backend: str) -> dict:
    """refuted.json: every (source, target) pair ITMP answered UNSAT while building the
    mission graph, with its K_max and each K's answer (an ITMP unsat is unsat at every
    K <= K_max), so that the audit can re-run them and check that the
    counter-strategy misses no system move."""
    arena, k_max = syn.arena, spec.mission.horizon
    space = arena.space
    pairs = sorted(arena.refuted, key=lambda p: (space.key(p[0]), space.key(p[1])))
    rows = [{"source": space.as_dict(a), "target": space.as_dict(b),
             "k_max": k_max, "answers": {backend: ["unsat"] * (k_max + 1)}}
            for a, b in pairs]
    return {"task": spec.mission.task, "k_max": k_max, "backend": backend, "pairs": rows}


def _versions(lemma_versions: dict) -> dict:
    out = dict(lemma_versions)
    try:
        import spot
        out["spot"] = spot.version()
    except ImportError:  # pragma: no cover - spot is a dependency
        pass
    return out


__all__ = ["certify", "CertifyResult"]
