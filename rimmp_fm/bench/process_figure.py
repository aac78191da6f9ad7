"""Limit figure (b'): the whole ``rimmp-check plan`` process against the two deciding queries.

Figure (b) divides the deepening *inside* one process by the two deciding
queries (a).  What a user waits for is the whole command: interpreter
start-up, imports, parsing, the relaxed pre-pass, the deepening, the plan
check and the printing.  Here the command ``rimmp-check plan SPEC --json``
runs as a child process, and so do the two deciding queries, the final K
(sat) and K − 1 (unsat), each solved alone by the solver binary on the
SMT-LIB2 script the project dumps itself with ``rimmp-check plan
--no-incremental --smt2 DIR``.  Wall and CPU seconds (``RUSAGE_CHILDREN``, so
a solver's own processes count) are the minimum over ``repeat`` runs; the
ratio is within one run.  Target (issue "one planner"): <= 1.5 on z3 at 16
and 24 walls.

Where the process's time goes, in the same run: ``start-up`` is a process
that imports what ``plan`` imports before it plans (the command line, the
spec language, ITMP, pySMT and the backend) and exits, the floor no planning
can go below; ``deepening in process`` is the sum of the horizons' seconds the
command reports itself (every K, incremental, solving and encoding); the rest
(``other``) is reading and parsing the spec, the relaxed pre-pass's set-up,
decoding and checking the plan, the output and the exit.

``python -m rimmp_fm.bench.process_figure [N …]`` prints the figure for
``zigzag(N)`` (default 16 and 24).
"""
from __future__ import annotations

import json
import os
import sys
import tempfile

from .common import timed

#: the command line as the console script runs it (:mod:`rimmp_fm.cli.entry`)
COMMAND = (sys.executable, "-m", "rimmp_fm.cli.entry")

#: a process that imports what ``plan`` imports before it plans, then exits (with the
#: cyclic collector paused, as the console script pauses it while it starts)
STARTUP = ("import gc; gc.disable()\n"
           "import rimmp_fm.cli.main, rimmp_fm.lang.load, rimmp_fm.tmp.itmp\n"
           "from rimmp_fm.solvers import registry\n"
           "registry.load({backend!r})\n")


def _script(directory: str, k: int) -> str | None:
    names = sorted(n for n in os.listdir(directory) if n.endswith(f"_k{k:03d}.smt2"))
    return os.path.join(directory, names[-1]) if names else None


def whole_plan(text: str, backend: str = "z3", binary: str | None = None,
               timeout: float | None = 600.0, repeat: int = 1) -> dict | None:
    """The figures of one spec (its only problem) on ``backend``: ``plan process s``,
    ``plan process cpu s``, ``deciding binary s`` / ``cpu s`` and the two ratios
    ``process/deciding`` (wall) and ``process/deciding cpu``.  None when the solver
    binary is missing, the plan is not sat, or a deciding query answers otherwise."""
    if binary is None:
        from .common import binary as find_binary
        binary = find_binary(backend)
    if binary is None:
        return None
    from .common import compile_bytecode
    compile_bytecode()      # no module compiled inside the timed start-up
    limit = None if timeout is None else 4 * timeout
    with tempfile.TemporaryDirectory() as d:
        spec = os.path.join(d, "spec.rimmp")
        with open(spec, "w", encoding="utf-8") as fh:
            fh.write(text)
        proc: list[tuple[float, float]] = []
        start: list[tuple[float, float]] = []
        inside: list[float] = []
        k = None
        for _ in range(max(1, repeat)):
            wall, cpu, run = timed([*COMMAND, "plan", spec, "--backend", backend, "--json"],
                                    limit)
            if run.returncode != 0:
                return None
            out = json.loads(run.stdout)
            k = out["k"]
            proc.append((wall, cpu))
            inside.append(sum(h["seconds"] for h in out["horizons"]))
            wall, cpu, run = timed([sys.executable, "-c", STARTUP.format(backend=backend)],
                                    limit)
            if run.returncode != 0:
                return None
            start.append((wall, cpu))
        if not k:
            return None
        dump = os.path.join(d, "smt2")
        timed([*COMMAND, "plan", spec, "--backend", backend, "--no-incremental",
                "--kmax", str(k), "--smt2", dump], limit)
        alone: list[tuple[float, float]] = []
        for _ in range(max(1, repeat)):
            wall = cpu = 0.0
            for kk, want in ((k, "sat"), (k - 1, "unsat")):
                script = _script(dump, kk)
                if script is None:
                    return None
                w, c, run = timed([binary, script], limit)
                if (run.stdout.split() or ["?"])[0] != want:
                    return None
                wall, cpu = wall + w, cpu + c
            alone.append((wall, cpu))
    pw, pc = min(w for w, _ in proc), min(c for _, c in proc)
    dw, dc = min(w for w, _ in alone), min(c for _, c in alone)
    sw, sc = min(w for w, _ in start), min(c for _, c in start)
    deep = min(inside)
    return {"plan process s": pw, "plan process cpu s": pc, "deciding binary s": dw,
            "deciding binary cpu s": dc, "process/deciding": pw / dw if dw else None,
            "process/deciding cpu": pc / dc if dc else None,
            "start-up s": sw, "start-up cpu s": sc,
            "start-up/deciding cpu": sc / dc if dc else None,
            "deepening in process s": deep,
            "deepening in process/deciding": deep / dw if dw else None,
            "other s": max(0.0, pw - sw - deep)}


def main(argv: list[str] | None = None) -> int:
    from .families import zigzag
    sizes = [int(a) for a in (argv if argv is not None else sys.argv[1:])] or [16, 24]
    for n in sizes:
        fig = whole_plan(zigzag(n).text, "z3", repeat=3)
        if fig is None:
            print(f"zigzag({n}): no figure (no z3 binary, or no plan)")
            continue
        print(f"zigzag({n}) z3: plan process {fig['plan process s']:.3f} s wall "
              f"{fig['plan process cpu s']:.3f} s CPU; deciding queries alone "
              f"{fig['deciding binary s']:.3f} s wall {fig['deciding binary cpu s']:.3f} s CPU; "
              f"process/deciding {fig['process/deciding']:.2f} wall, "
              f"{fig['process/deciding cpu']:.2f} CPU")
        print(f"  where it goes (wall): start-up {fig['start-up s']:.3f} s "
              f"({fig['start-up cpu s']:.3f} s CPU, {fig['start-up/deciding cpu']:.2f} x the "
              f"deciding CPU), deepening in process {fig['deepening in process s']:.3f} s "
              f"({fig['deepening in process/deciding']:.2f} x), other "
              f"{fig['other s']:.3f} s; load {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())


__all__ = ["whole_plan", "COMMAND"]
