"""Limit figure (i): the commands a user runs, as whole processes side by side.

Figures (a)–(h) time the parts; this one times what a user waits for, each
command a child process of its own (wall seconds and CPU seconds of the child
and its children, :func:`.common.timed`), the commands of one figure
interleaved round by round so that a change of load slows them alike:

* *start-up*: ``rimmp-check --help`` and ``rimmp-check parse`` on the zigzag
  spec, each minus ``python -c pass`` (targets: ≤ 0.15 s and ≤ 0.3 s above it);
* *main job / synth*: ``rimmp-check SPEC --out DIR`` (plans, mission, lemmas,
  the bundle) against ``rimmp-check synth SPEC`` on the same mission, on the
  repository's ``specs/warehouse.rimmp`` and on the family's warehouse(2)
  (target ≤ 1.5×, medians);
* *mission scaling*: ``rimmp-check synth --jobs 1`` on warehouse(4) and
  warehouse(5) (targets ≤ 20 s and ≤ 60 s) and the growth per object.

``python -m rimmp_fm.bench.command_figure`` prints the figures alone.
"""
from __future__ import annotations

import os
import statistics
import sys
import tempfile
from pathlib import Path
from typing import Sequence

from .common import Limits, compile_bytecode, timed
from .families import warehouse, zigzag
from .process_figure import COMMAND

_SPECS = Path(__file__).resolve().parents[2] / "specs"
#: per-figure timeout of one command (seconds); a command over it is reported, never waited for
TIMEOUT = 600.0


def _spec_file(directory: str, name: str, text: str) -> str:
    path = os.path.join(directory, f"{name}.rimmp")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)
    return path


def _rounds(commands: dict[str, list[str]], repeat: int) -> dict[str, list[tuple[float, float]]]:
    """Each command run ``repeat`` times, interleaved: {label: [(wall, cpu), …]}; a
    command that fails raises RuntimeError with its exit code and last stderr line."""
    out: dict[str, list[tuple[float, float]]] = {k: [] for k in commands}
    for _ in range(max(1, repeat)):
        for label, argv in commands.items():
            wall, cpu, run = timed(argv, TIMEOUT)
            if run.returncode != 0:
                last = (run.stderr.strip().splitlines() or [""])[-1][:160]
                raise RuntimeError(f"{label}: exit {run.returncode}: {last}")
            out[label].append((wall, cpu))
    return out


def _med(runs: list[tuple[float, float]], i: int) -> float:
    return statistics.median(r[i] for r in runs)


def startup(repeat: int = 5) -> Limits:
    """``--help`` and ``parse`` on zigzag, above ``python -c pass`` (minimum over rounds:
    start-up has no useful median under load, only a floor)."""
    lim = Limits("start-up", "commands")
    compile_bytecode()      # what an installed user runs: no module compiled in the rounds
    with tempfile.TemporaryDirectory() as d:
        spec = _spec_file(d, "zigzag", zigzag(4).text) if not (_SPECS / "zigzag.rimmp").is_file() \
            else str(_SPECS / "zigzag.rimmp")
        runs = _rounds({"python -c pass": [sys.executable, "-c", "pass"],
                        "--help": [*COMMAND, "--help"],
                        "parse": [*COMMAND, "parse", spec]}, repeat)
    base = min(w for w, _ in runs["python -c pass"])
    for label in ("--help", "parse"):
        lim.figures[f"{label} s"] = min(w for w, _ in runs[label])
        lim.figures[f"{label} over python -c pass s"] = min(w for w, _ in runs[label]) - base
        lim.figures[f"{label} cpu s"] = min(c for _, c in runs[label])
    lim.figures["python -c pass s"] = base
    return lim


def main_job(name: str, text: str, repeat: int = 3) -> Limits:
    """The main job against ``synth`` on one mission spec (medians, wall and CPU)."""
    lim = Limits(f"{name} main job", "commands")
    with tempfile.TemporaryDirectory() as d:
        spec = _spec_file(d, name, text)
        out = os.path.join(d, "bundle")
        # as the README runs them; --out is written again each round
        runs = _rounds({"main job": [*COMMAND, spec, "--out", out],
                        "synth": [*COMMAND, "synth", spec]}, repeat)
    for label in ("main job", "synth"):
        lim.figures[f"{label} s"] = _med(runs[label], 0)
        lim.figures[f"{label} cpu s"] = _med(runs[label], 1)
    lim.figures["main job/synth"] = lim.figures["main job s"] / lim.figures["synth s"]
    lim.figures["main job/synth cpu"] = lim.figures["main job cpu s"] / lim.figures["synth cpu s"]
    return lim


def scaling(sizes: Sequence[int] = (4, 5)) -> list[Limits]:
    """``synth --jobs 1`` on warehouse(j), once per size, with the growth per object
    against the next smaller size measured here."""
    rows: list[Limits] = []
    last: tuple[int, float] | None = None
    with tempfile.TemporaryDirectory() as d:
        for j in sizes:
            inst = warehouse(j)
            lim = Limits(f"{inst.name} synth --jobs 1", "commands")
            spec = _spec_file(d, inst.name, inst.text)
            runs = _rounds({"synth": [*COMMAND, "synth", spec, "--jobs", "1", "--quiet"]}, 1)
            wall, cpu = runs["synth"][0]
            lim.figures.update({"synth s": wall, "synth cpu s": cpu})
            if last is not None:
                lim.figures[f"growth per object (cpu, from {last[0]})"] = \
                    (cpu / last[1]) ** (1.0 / (j - last[0])) if last[1] else None
            last = (j, cpu)
            rows.append(lim)
    return rows


def _error_row(name: str, e: Exception) -> Limits:
    return Limits(name, "commands", {"error": f"{type(e).__name__}: {e}"[:200]})


def figures() -> list[Limits]:
    """Figure (i), the same in the quick and the full suite: start-up, the main job
    against ``synth`` on the warehouse spec and on warehouse(2), and the scaling of
    warehouse(4) and (5).  A command that fails (an exit code, a timeout) is reported
    in its row, never lost."""
    jobs = [("start-up", startup)]
    f = _SPECS / "warehouse.rimmp"
    if f.is_file():
        jobs.append(("warehouse.rimmp main job",
                     lambda: main_job("warehouse.rimmp", f.read_text(encoding="utf-8"))))
    jobs.append(("warehouse2 main job", lambda: main_job("warehouse2", warehouse(2).text)))
    rows: list[Limits] = []
    for name, job in jobs:
        try:
            rows.append(job())
        except Exception as e:      # RuntimeError, OSError, subprocess.TimeoutExpired
            rows.append(_error_row(name, e))
    try:
        rows.extend(scaling())
    except Exception as e:
        rows.append(_error_row("warehouse scaling", e))
    return rows


def main(argv: list[str] | None = None) -> int:  # pragma: no cover - a printing front end
    for lim in figures():
        print(lim.instance + ": " + ", ".join(
            f"{k} {v:.3f}" if isinstance(v, float) else f"{k} {v}"
            for k, v in lim.figures.items()), flush=True)
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main(sys.argv[1:]))


__all__ = ["figures", "startup", "main_job", "scaling"]
