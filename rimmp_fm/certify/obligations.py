"""The braking-invariant lemmas of one spec: which files, discharged how, with what result.

The universal lemmas (parameters symbolic) are in every bundle; each
controllable robot with ``accel`` and ``delay`` adds its instance (A, B, ε
from the robot, V from ``moving_obstacles speed`` — 0 if the spec declares
none —, D_s its radius).  ``lemmas/results.json`` records every solver's
answers, the verdict per lemma and per scope, and the non-arithmetic proof
steps as "recorded, not machine-checked".  No wall-clock time goes in it.
"""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

from .discharge import CONFIGS, SOLVERS, discharge, verdict
from .lemmas import RECORDED_STEPS, Lemma, braking_lemmas, robot_params, stopping_distances

INVARIANT = "v >= 0 & (v > 0 -> |x - xo| > s(v) | |y - yo| > s(v))"
DEFINITIONS = {"s(v)": "v^2/(2B) + V*v/B + D_s",
               "S(v)": "s(v) + (A/B + 1)*(A*eps^2/2 + eps*(v + V))",
               "safe": "d_inf(p, O) > S(v); otherwise the supervisor brakes with a = -B"}
EXPECT = ["sat", "unsat"]


def lemma_set(spec) -> tuple[list[tuple[str, Lemma]], list[dict]]:
    """(bundle path, lemma) for every lemma, and one row per controllable robot."""
    entries = [(f"lemmas/universal-{lem.id}.smt2", lem) for lem in braking_lemmas()]
    robots = []
    for r in spec.robots:
        if not r.controllable:
            continue
        params, why = robot_params(spec, r)
        row: dict = {"robot": r.name}
        if params is None:
            row.update(status="not instantiated", reason=why)
        else:
            row.update(status="instantiated", params={k: str(x) for k, x in params.items()})
            if spec.moving_obstacle_speed is None:
                row["note"] = "the spec declares no moving_obstacles speed: V = 0"
            if r.speed is not None:
                top = Fraction(r.speed[1])
                dist = stopping_distances(params, top)
                row["at_top_speed"] = {"v": str(top), "s(v)": str(dist["s"]),
                                       "S(v)": str(dist["S"])}
            entries += [(f"lemmas/{r.name}-{lem.id}.smt2", lem)
                        for lem in braking_lemmas(params, f"robot {r.name}")]
        robots.append(row)
    return entries, robots


def write_lemmas(out: Path, entries) -> None:
    for rel, lem in entries:
        path = Path(out) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(lem.smt2(), encoding="utf-8")


def run_lemmas(out: Path, entries, solvers=SOLVERS, timeout: float | None = 60.0,
               jobs: int = 1) -> tuple[list[dict], dict, dict]:
    """(rows, solver versions, seconds per file) for every lemma of the bundle at ``out``."""
    runs = discharge([Path(out) / rel for rel, _ in entries], [EXPECT] * len(entries),
                     solvers, timeout, jobs)
    rows, versions, seconds = [], {}, {}
    for (rel, lem), by_solver in zip(entries, runs):
        status, reason = verdict(EXPECT, by_solver)
        rows.append({"id": lem.id, "scope": lem.scope, "file": rel, "title": lem.title,
                     "uses": list(lem.uses), "expect": EXPECT,
                     "answers": {s: r.answers for s, r in by_solver.items()},
                     "status": status, "reason": reason})
        for s, r in by_solver.items():
            if r.version:
                versions[s] = r.version
        seconds[rel] = {s: round(r.seconds, 3) for s, r in by_solver.items()}
    return rows, versions, seconds


def scope_status(rows: list[dict]) -> dict[str, str]:
    """Per scope: discharged iff every lemma is; refuted if one is; else unknown."""
    out: dict[str, str] = {}
    for row in rows:
        cur, st = out.get(row["scope"], "discharged"), row["status"]
        rank = {"discharged": 0, "unknown": 1, "vacuous": 2, "refuted": 3}
        out[row["scope"]] = st if rank.get(st, 1) > rank.get(cur, 0) else cur
    return out


def results_json(rows, versions, robots, solvers=SOLVERS) -> dict:
    return {"invariant": INVARIANT, "definitions": DEFINITIONS,
            "form": "each lemma is: for all values, hypotheses -> conclusion; the .smt2 asserts "
                    "the hypotheses, checks them at a witness (expect sat), then asserts the "
                    "negated conclusion (expect unsat); inequalities e > s(u) are multiplied by "
                    "2B > 0",
            "solvers": {s: versions.get(s, "not available") for s in solvers},
            "configurations": {s: [" ".join(f"--{k}={v}" for k, v in c.items()) or "default"
                                   for c in CONFIGS.get(s, [{}])] for s in solvers},
            "robots": robots, "scopes": scope_status(rows), "lemmas": rows,
            "recorded_steps": RECORDED_STEPS}


__all__ = ["lemma_set", "write_lemmas", "run_lemmas", "scope_status", "results_json",
           "INVARIANT", "DEFINITIONS", "EXPECT"]
