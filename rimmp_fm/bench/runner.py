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
    solver_seconds: float = 0.0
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
                for _ in range(repeat):
                    t0 = time.perf_counter()
                    res = plan(spec, problem=problem, source=source, target=target,
                               backend=backend, k_max=k_max, incremental=VARIANTS[variant],
                               timeout=timeout)
                    row.seconds.append(time.perf_counter() - t0)
                row.status, row.k = res.status, res.k
                row.solver_seconds = sum(h.solver_seconds for h in res.horizons)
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
    rows = list(rows)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(BenchRow("", None, "", "", "", None).as_dict()))
        w.writeheader()
        for r in rows:
            w.writerow(r.as_dict())
