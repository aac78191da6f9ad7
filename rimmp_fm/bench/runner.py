"""``rimmp-check bench``: ITMP on one spec, every backend × variant in one run.

Each cell is planned ``repeat`` times; the table reports the median wall time
and the per-horizon solver time, so incremental deepening can be compared
with re-encoding (the baseline) on every backend.
"""
from __future__ import annotations

import csv
import statistics
import time
from dataclasses import dataclass, field
from typing import Iterable, Sequence

VARIANTS = {"incremental": True, "fresh": False}


@dataclass
class BenchRow:
    """One (backend, variant) cell of the benchmark."""

    spec: str
    problem: str | None
    backend: str
    variant: str
    status: str
    k: int | None
    seconds: list[float] = field(default_factory=list)
    solver_seconds: float = 0.0  # median over the runs of the solvers' own check time
    note: str = ""

    @property
    def median(self) -> float | None:
        return statistics.median(self.seconds) if self.seconds else None

    def as_dict(self) -> dict:
        return {"spec": self.spec, "problem": self.problem or "", "backend": self.backend,
                "variant": self.variant, "status": self.status,
                "k": "" if self.k is None else self.k,
                "median_s": "" if self.median is None else f"{self.median:.4f}",
                "min_s": f"{min(self.seconds):.4f}" if self.seconds else "",
                "solver_s": f"{self.solver_seconds:.4f}", "runs": len(self.seconds),
                "note": self.note}


def bench_plan(spec, problem: str | None, backends: Sequence[str], variants: Sequence[str],
               repeat: int = 3, k_max: int | None = None, timeout: float | None = None,
               source=None, target=None) -> list[BenchRow]:
    """Plan ``problem`` of ``spec`` with every backend and variant, ``repeat`` times."""
    from ..errors import SolverNotAvailable
    from ..tmp import plan
    rows = []
    for backend in backends:
        for variant in variants:
            row = BenchRow(spec.name, problem, backend, variant, "-", None)
            try:
                answers, solver = set(), []
                for _ in range(repeat):
                    t0 = time.perf_counter()
                    res = plan(spec, problem=problem, source=source, target=target,
                               backend=backend, k_max=k_max, incremental=VARIANTS[variant],
                               timeout=timeout)
                    row.seconds.append(time.perf_counter() - t0)
                    answers.add((res.status, res.k))
                    solver.append(sum(h.solver_seconds for h in res.horizons))
                # a timeout may answer differently from run to run: say so, don't pick one
                (row.status, row.k), = answers if len(answers) == 1 else {("mixed", None)}
                row.solver_seconds = statistics.median(solver)
            except SolverNotAvailable as e:
                row.status, row.note = "n/a", str(e)
            rows.append(row)
    return rows


def render_table(rows: Iterable[BenchRow], title: str):
    """A rich Table of the rows."""
    from rich.table import Table
    t = Table(title=title)
    for col in ("backend", "variant", "status", "K", "median s", "min s", "solver s", "runs"):
        t.add_column(col, justify="right" if col not in ("backend", "variant", "status") else "left")
    for r in rows:
        d = r.as_dict()
        t.add_row(r.backend, r.variant, r.status, str(d["k"]), d["median_s"], d["min_s"],
                  d["solver_s"], str(d["runs"]))
    return t


def write_csv(rows: Iterable[BenchRow], path: str) -> None:
    write_rows_csv(list(rows), path)


@dataclass
class MissionRow:
    """One (backend, jobs) cell of the mission-graph benchmark (seed Alg. 1)."""

    spec: str
    backend: str
    jobs: int
    seconds: list[float] = field(default_factory=list)
    summary: dict = field(default_factory=dict)
    edges: int = 0
    note: str = ""

    @property
    def median(self) -> float | None:
        return statistics.median(self.seconds) if self.seconds else None

    def as_dict(self) -> dict:
        s = self.summary
        return {"spec": self.spec, "backend": self.backend, "jobs": self.jobs,
                "states": s.get("states", ""), "pairs": s.get("pairs", ""),
                "pruned": s.get("pruned", ""), "sent": s.get("sent", ""),
                "sat": s.get("sat", ""), "unsat": s.get("unsat", ""),
                "unknown": s.get("unknown", ""), "sys_moves": s.get("sys_moves", ""),
                "median_s": "" if self.median is None else f"{self.median:.3f}",
                "runs": len(self.seconds), "note": self.note}


def bench_mission(spec, backends: Sequence[str], jobs: Sequence[int],
                  repeat: int = 1) -> list[MissionRow]:
    """Build the mission graph with every backend and worker count.

    Reports the relaxation's effect (pairs pruned vs. sent to ITMP) and checks
    that every cell yields the same graph (the same system moves).
    """
    from ..errors import RimmpError, SolverNotAvailable
    from ..mission.synth import mission_arena
    rows, graphs = [], {}
    for backend in backends:
        for n in jobs:
            row = MissionRow(spec.name, backend, n)
            try:
                for _ in range(repeat):
                    t0 = time.perf_counter()
                    arena = mission_arena(spec, backend=backend, jobs=n)
                    row.seconds.append(time.perf_counter() - t0)
                row.summary = arena.summary()
                graphs[(backend, n)] = {s: sorted(v) for s, v in arena.sys.items()}
            except SolverNotAvailable as e:
                row.note = str(e)
            rows.append(row)
    if len({repr(sorted(g.items())) for g in graphs.values()}) > 1:
        raise RimmpError("internal error: the mission graph differs between backends or "
                         "worker counts: " + ", ".join(f"{b}/{n}" for b, n in graphs))
    return rows


def render_mission_table(rows: Iterable[MissionRow], title: str):
    from rich.table import Table
    t = Table(title=title)
    cols = ("backend", "jobs", "states", "pairs", "pruned", "sent", "sat", "unsat", "unknown",
            "sys moves", "median s", "runs")
    for col in cols:
        t.add_column(col, justify="left" if col == "backend" else "right")
    for r in rows:
        d = r.as_dict()
        t.add_row(r.backend, str(r.jobs), *(str(d[k]) for k in (
            "states", "pairs", "pruned", "sent", "sat", "unsat", "unknown", "sys_moves",
            "median_s", "runs")))
    return t


def write_rows_csv(rows: Sequence, path: str) -> None:
    """Any bench rows (with ``as_dict``) as CSV."""
    rows = list(rows)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].as_dict()) if rows else ["note"])
        w.writeheader()
        for r in rows:
            w.writerow(r.as_dict())
