"""``rimmp-check bench --suite``: generated families, every backend and variant interleaved.

Each *cell* (instance × backend × variant) runs in a forked child process,
so that its peak memory (the child's maximum resident set) is its own and no
solver state leaks from one cell to the next.  Repeats are interleaved
(round r of every cell before round r + 1), so a machine whose load changes
during the run slows every cell alike: compare ratios within one run.

After the cells, the *limit figures* of every instance (issue "Performance"):

(a) the two deciding queries alone, each in a fresh solver process on the
    dumped SMT-LIB2 script: the final K (sat) and K − 1 (unsat);
(b) the deepening total (incremental ``plan``) divided by (a); (b') the whole
    ``rimmp-check plan`` process divided by the two deciding queries solved
    alone on the project's own dumped scripts (:mod:`.process_figure`);
(c) incremental against fresh (re-encoding per K);
(d) rimmp-fm's own call for the final-K query (encoding, pySMT, solving, in
    process) against the solver binary on its dumped script;
(e) ``synthesize`` against a direct Spot game on the same arena (the arena as
    a Spot automaton, its product with the mission's parity automaton built
    and solved by Spot) and, on a game translated from TLSF, against Spot's own
    synthesis of the untranslated formula (:mod:`.ltlsynt`, the yardstick);
(f) the mission graph: pairs, pruned, ITMP calls, the speed-up of two
    workers, and the growth of the time per object over the family's sizes;
(g) the audit against the production run that wrote the bundle
    (:mod:`.audit_figure`).

A disagreement between backends (or variants) on the status or the shortest
K of an instance is collected in :attr:`SuiteResult.disagreements`; the
command fails loudly on it.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

from .common import Limits
from .common import binary as _binary
from .common import forked as _forked
from .direct import direct_spot
from .families import Instance

PLAN_VARIANTS = ("incremental", "fresh")
GAME_BACKENDS = ("spot", "tulip")


@dataclass
class Cell:
    """One instance × backend × variant: the answer and its cost over the runs."""

    instance: str
    family: str
    size: int
    kind: str
    backend: str
    variant: str
    status: str = "-"
    k: int | None = None
    seconds: list[float] = field(default_factory=list)
    peak_mb: float | None = None
    extra: dict = field(default_factory=dict)
    note: str = ""

    @property
    def median(self) -> float | None:
        return statistics.median(self.seconds) if self.seconds else None

    def as_dict(self, best: float | None = None) -> dict:
        m = self.median
        return {"instance": self.instance, "family": self.family, "size": self.size,
                "kind": self.kind, "backend": self.backend, "variant": self.variant,
                "status": self.status, "k": "" if self.k is None else self.k,
                "median_s": "" if m is None else f"{m:.4f}",
                "ratio_to_best": "" if m is None or not best else f"{m / best:.2f}",
                "peak_mb": "" if self.peak_mb is None else f"{self.peak_mb:.0f}",
                "runs": len(self.seconds), "note": self.note}


@dataclass
class SuiteResult:
    cells: list[Cell]
    limits: list[Limits]
    disagreements: list[str]
    seconds: float = 0.0

    def best(self, cell: Cell) -> float | None:
        """The fastest median among the cells of the same instance."""
        ms = [c.median for c in self.cells if c.instance == cell.instance and c.median]
        return min(ms) if ms else None


# ------------------------------------------------------------ running one cell
# Each cell function loads the spec first and times only the work itself (the
# parser's start-up is the same for every cell and is not what is compared).
def _plan_cell(text: str, backend: str, variant: str, timeout: float | None):
    from ..lang.load import load_spec
    from ..tmp import plan
    spec = load_spec(text)
    t0 = time.perf_counter()
    res = plan(spec, backend=backend, incremental=variant == "incremental", timeout=timeout)
    return {"seconds": time.perf_counter() - t0, "status": res.status, "k": res.k,
            "solver_s": sum(h.solver_seconds for h in res.horizons),
            "loop_s": sum(h.seconds for h in res.horizons)}   # the deepening alone


def _mission_cell(text: str, backend: str, jobs: int):
    from ..lang.load import load_spec
    from ..mission.synth import mission_arena
    spec = load_spec(text)
    t0 = time.perf_counter()
    a = mission_arena(spec, backend=backend, jobs=jobs)
    dt = time.perf_counter() - t0
    graph = repr(sorted((i, sorted(v)) for i, v in a.sys.items()))
    return {"seconds": dt, "status": "unknown" if a.unknown else "built",
            "summary": dict(a.summary(), **a.work), "graph": graph}


def _game_cell(text: str, game: str):
    from ..lang.load import load_spec
    from ..mission import synthesize
    spec = load_spec(text)
    if game == "direct":   # the same arena, then Spot alone
        from ..mission.games import mission_formula
        from ..mission.synth import mission_arena
        arena = mission_arena(spec)
        t0 = time.perf_counter()
        won = direct_spot(arena, mission_formula(spec.mission))
        return {"seconds": time.perf_counter() - t0,
                "status": "realizable" if won else "unrealizable"}
    t0 = time.perf_counter()
    res = synthesize(spec, game=game)
    return {"seconds": time.perf_counter() - t0, "status": res.status}


def _own_cell(text: str):
    """Spot's own synthesis of the untranslated TLSF formula of a game file's header
    (:mod:`.ltlsynt`, with its verify step): the yardstick of the games."""
    from .game_figure import spot_synthesis, tlsf_reference
    formula, outputs = tlsf_reference(text)
    t0 = time.perf_counter()
    won = spot_synthesis(formula, outputs)
    return {"seconds": time.perf_counter() - t0,
            "status": "realizable" if won else "unrealizable"}


def warm_up(backends: Sequence[str]) -> None:
    """Import what the cells use once, before forking, so no cell pays an import."""
    import contextlib
    import io
    from .. import tmp  # noqa: F401
    from ..mission import synth  # noqa: F401
    from ..solvers import registry
    for b in backends:
        with contextlib.suppress(Exception):
            registry.load(b)
    for mod in ("z3", "cvc5", "spot", "pysmt.solvers.z3", "pysmt.solvers.cvc5"):
        with contextlib.suppress(Exception):
            __import__(mod)
    with contextlib.suppress(Exception), contextlib.redirect_stdout(io.StringIO()), \
            contextlib.redirect_stderr(io.StringIO()):
        from ..mission.games.tulip_game import _tulip
        _tulip()


def _cells_of(inst: Instance, backends: Sequence[str], only=None) -> list[Cell]:
    """The cells of ``inst``; ``only`` = (backends or None, fresh backends or None)
    restricts them (None: every backend)."""
    mk = lambda b, v: Cell(inst.name, inst.family, inst.size, inst.kind, b, v)  # noqa: E731
    allowed, fresh_backends = only or (None, None)
    if allowed is not None:
        backends = [b for b in backends if b in allowed]
    if inst.kind == "plan":
        return [mk(b, v) for b in backends for v in PLAN_VARIANTS
                if v == "incremental" or fresh_backends is None or b in fresh_backends]
    if inst.kind == "mission":
        return [mk(b, f"jobs={j}") for b in backends[:1] for j in (1, 2)]
    own = [mk("spot", "own")] if "# tlsf (Spot syntax): " in inst.text else []
    return [mk(g, "synth") for g in GAME_BACKENDS] + [mk("spot", "direct")] + own


def _run(cell: Cell, inst: Instance, timeout: float | None) -> dict:
    if cell.kind == "plan":
        return _forked(_plan_cell, inst.text, cell.backend, cell.variant, timeout)
    if cell.kind == "mission":
        return _forked(_mission_cell, inst.text, cell.backend, int(cell.variant[5:]))
    if cell.variant == "own":
        return _forked(_own_cell, inst.text, timeout=timeout)
    return _forked(_game_cell, inst.text, "direct" if cell.variant == "direct" else cell.backend,
                   timeout=timeout)


# ------------------------------------------------------------ the suite
def run_suite(instances: Sequence[Instance], backends: Sequence[str], repeat: int = 1,
              timeout: float | None = 60.0, fresh_backends: dict | None = None,
              limits: bool = True, on_cell: Callable[[Cell], None] | None = None,
              simulations: Sequence[Instance] = ()) -> SuiteResult:
    """Every cell of every instance, ``repeat`` interleaved rounds, then the limit figures.

    ``fresh_backends``: instance name -> (the backends that run there, the backends
    that also run the fresh variant there), either None for all (default: all).  ``on_cell`` is called after each cell run.
    """
    t0 = time.perf_counter()
    warm_up(backends)
    fresh_backends = fresh_backends or {}
    plan = [(inst, c) for inst in instances
            for c in _cells_of(inst, backends, fresh_backends.get(inst.name))]
    for _ in range(repeat):
        for inst, cell in plan:
            if cell.status in ("n/a", "error"):
                continue
            try:
                out, dt, peak = _run(cell, inst, timeout)
            except RuntimeError as e:
                cell.status, cell.note = ("n/a" if "SolverNotAvailable" in str(e) or
                                          "needs" in str(e) else "error"), str(e)[:200]
                if on_cell:
                    on_cell(cell)
                continue
            cell.seconds.append(dt)
            cell.peak_mb = max(cell.peak_mb or 0.0, peak or 0.0)
            answer = (out["status"], out.get("k"))
            if cell.status != "-" and (cell.status, cell.k) != answer:
                cell.status, cell.k = "mixed", None
            elif cell.status != "mixed":
                cell.status, cell.k = answer
            cell.extra.update({k: v for k, v in out.items() if k not in ("status", "k")})
            if on_cell:
                on_cell(cell)
    cells = [c for _, c in plan]
    res = SuiteResult(cells, [], _disagreements(cells))
    if limits:
        for inst in instances:
            res.limits.append(_limits(inst, [c for c in cells if c.instance == inst.name],
                                      backends, timeout))
        _growth(res.limits, cells)
        from .audit_figure import limits as audit_limits     # figure (g)
        res.limits.extend(audit_limits(instances))
        from .unsat_figure import limits as unsat_limits     # figure (h)
        res.limits.extend(unsat_limits(instances))
    if simulations:   # the simulation figure (:mod:`.sim_figure`), after everything else
        from .sim_figure import figures
        res.limits += figures(simulations)
    res.seconds = time.perf_counter() - t0
    return res


def _disagreements(cells: Sequence[Cell]) -> list[str]:
    out = []
    by: dict[str, list[Cell]] = {}
    for c in cells:
        by.setdefault(c.instance, []).append(c)
    for name, cs in by.items():
        decided = [c for c in cs if c.status in ("sat", "unsat", "realizable", "unrealizable",
                                                  "built", "mixed")]
        answers = {(c.status, c.k) for c in decided}
        graphs = {c.extra.get("graph") for c in decided if "graph" in c.extra}
        if len(answers) > 1 or len(graphs) > 1 or any(c.status == "mixed" for c in decided):
            out.append(f"{name}: " + ", ".join(f"{c.backend}/{c.variant} = {c.status}"
                                               + (f" K={c.k}" if c.k is not None else "")
                                               for c in decided)
                       + (" (different mission graphs)" if len(graphs) > 1 else ""))
    return out


# ------------------------------------------------------------ limit figures
def _median(cells, backend, variant):
    for c in cells:
        if c.backend == backend and c.variant == variant and c.median:
            return c.median
    return None


def _limits(inst: Instance, cells: list[Cell], backends, timeout) -> Limits:
    lim = Limits(inst.name, inst.kind)
    f = lim.figures
    if inst.kind == "plan":
        for b in backends:
            inc, fresh = _median(cells, b, "incremental"), _median(cells, b, "fresh")
            if inc and fresh:
                f[f"fresh/incremental {b}"] = fresh / inc
        k = next((c.k for c in cells if c.status == "sat" and c.k is not None), None)
        if k is None:
            return lim
        for b in backends:
            q = deciding_queries(inst.text, k, b, timeout)
            if q is None:
                continue
            f.update({f"{key} {b}": v for key, v in q.items()})
            loop = next((c.extra.get("loop_s") for c in cells
                         if c.backend == b and c.variant == "incremental"), None)
            alone = q.get("deciding_s")
            if loop and alone:
                f[f"deepening s {b}"] = loop
                f[f"deepening/deciding {b}"] = loop / alone
            if q.get("rimmp_call_s") and q.get("binary_final_s"):
                f[f"rimmp call/binary {b}"] = q["rimmp_call_s"] / q["binary_final_s"]
            from .process_figure import whole_plan   # (b'): the whole process, end to end
            f.update({f"{key} {b}": v for key, v in (whole_plan(inst.text, b, timeout=timeout)
                                                     or {}).items()})
    elif inst.kind == "mission":
        one = next((c for c in cells if c.variant == "jobs=1" and c.median), None)
        two = next((c for c in cells if c.variant == "jobs=2" and c.median), None)
        if one is not None:
            s = one.extra.get("summary", {})
            f.update({k: s.get(k) for k in ("states", "pairs", "pruned", "sent")})
            # how the sent pairs were answered (mission.computed.ComputedMoves.work):
            # ITMP sessions, pairs asked, pairs carried from another pair of the same
            # problem class (through symmetric objects), classes
            f.update({"ITMP sessions": s.get("calls"), "pairs asked": s.get("asked"),
                      "plans reused": s.get("reused"), "reused by symmetry": s.get("by_symmetry"),
                      "problem classes": s.get("classes")})
        if one is not None and two is not None:
            f["speed-up jobs=2"] = one.median / two.median
    else:
        synth, direct = _median(cells, "spot", "synth"), _median(cells, "spot", "direct")
        if synth and direct:
            f["synth/direct spot game"] = synth / direct
        own = _median(cells, "spot", "own")   # Spot's own synthesis of the TLSF formula
        if synth and own:
            f["synth/Spot's own synthesis"] = synth / own
    return lim


def _growth(limits: list[Limits], cells: Sequence[Cell]) -> None:
    """(f): per mission instance, the factor its ``jobs=1`` time grew by per object
    against the next smaller size of its family (the k-th root over k objects)."""
    one = {(c.family, c.size): c.median for c in cells
           if c.kind == "mission" and c.variant == "jobs=1" and c.median}
    for lim in limits:
        cell = next((c for c in cells if c.instance == lim.instance and (c.family, c.size)
                     in one), None)
        if cell is None:
            continue
        smaller = [n for fam, n in one if fam == cell.family and n < cell.size]
        if smaller:
            n = max(smaller)
            lim.figures["growth per object"] = \
                (one[(cell.family, cell.size)] / one[(cell.family, n)]) ** (1 / (cell.size - n))


def deciding_queries(text: str, k: int, backend: str, timeout) -> dict | None:
    """(a) and (d): the final-K and K−1 queries, dumped and run by the solver binary in
    a fresh process each, and rimmp-fm's own in-process call for the final K."""
    binary = _binary(backend)
    if binary is None:
        return None
    from ..lang.load import load_spec
    from ..logic.bmc import BMCSession
    from ..tmp.formulas import condition_groups, task_encoding
    from ..tmp.itmp import resolve
    spec = load_spec(text)
    prob, task = resolve(spec, None, None, None)
    enc = task_encoding(spec, task)
    groups = list(enc.groups) + condition_groups(enc, prob, None, None)
    out: dict = {}
    with tempfile.TemporaryDirectory() as d:
        for kk in (k, k - 1):
            if kk < 0:
                continue
            with BMCSession(groups, types=enc.types, backend="smtlib", incremental=False,
                            smt2_dir=d) as s:
                s.check(kk)
            files = sorted(os.path.join(d, n) for n in os.listdir(d) if f"k{kk:03d}" in n)
            if not files:
                return None
            t0 = time.perf_counter()
            try:
                run = subprocess.run([binary, files[-1]], capture_output=True, text=True,
                                     timeout=(timeout or 600) * 2)
            except subprocess.TimeoutExpired:
                return None
            dt = time.perf_counter() - t0
            answer = run.stdout.split()[0] if run.stdout.split() else "?"
            want = "sat" if kk == k else "unsat"
            if answer != want:
                out[f"binary answer K={kk}"] = answer
            out["binary_final_s" if kk == k else "binary_previous_s"] = dt
    out["deciding_s"] = out.get("binary_final_s", 0.0) + out.get("binary_previous_s", 0.0)
    t0 = time.perf_counter()
    with BMCSession(groups, types=enc.types, backend=backend, incremental=False,
                    timeout=timeout) as s:
        s.check(k)
    out["rimmp_call_s"] = time.perf_counter() - t0
    return out


def limit_rows(res: SuiteResult) -> list[tuple[str, str, str]]:
    """(instance, figure, value) for printing and CSV."""
    out = []
    for lim in res.limits:
        for k, v in lim.figures.items():
            if v is None:
                continue
            out.append((lim.instance, k, f"{v:.3f}" if isinstance(v, float) else str(v)))
    return out
