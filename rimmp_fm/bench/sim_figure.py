"""The simulation figure of ``bench --suite``: ``rimmp-check simulate`` as a user runs it.

Each instance is simulated by the real command in a fresh process (import,
load, planning or synthesis, the closed loop, the report), so the figure is
what the issue's targets are about: the command's wall and CPU seconds (CPU
of the child, which a busy machine inflates less), the simulated seconds, and
the real-time factor — simulated seconds per wall second, of the whole
command and of the closed loop alone — with the command's own stage
breakdown (``simulate --json``'s ``timings``).

Instances: :func:`~.families.lane_world` (a seeded random world whose lane
keeps a plan, 200 and 2,000 obstacles) and the warehouse mission (the
repository's ``specs/warehouse.rimmp`` when it is there, with its moving
robot R3; otherwise :func:`~.families.warehouse` with two objects).
"""
from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .families import Instance, lane_world, warehouse

_SPECS = Path(__file__).resolve().parents[2] / "specs"


def _warehouse() -> Instance:
    f = _SPECS / "warehouse.rimmp"
    if f.is_file():
        return Instance("warehouse", 2, "warehouse.rimmp", f.read_text(), "mission", str(f))
    return warehouse(2)


#: what each suite simulates (``quick`` must stay cheap: about 20 s here)
SIM_SUITES = {
    "quick": lambda: [lane_world(200), _warehouse()],
    "full": lambda: [lane_world(200), lane_world(2000), _warehouse()],
}


def sim_suite(name: str) -> list[Instance]:
    """The instances simulated for a named suite (none for a directory)."""
    make = SIM_SUITES.get(name)
    return make() if make else []


def simulate_command(inst: Instance, timeout: float = 600.0) -> dict:
    """Run ``rimmp-check simulate`` on ``inst`` in a fresh process: its figures."""
    with tempfile.TemporaryDirectory() as d:
        path = inst.file or os.path.join(d, f"{inst.name}.rimmp")
        if inst.file is None:
            Path(path).write_text(inst.text)
        code = "import sys; from rimmp_fm.cli.main import main; sys.exit(main())"
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        run = subprocess.run([sys.executable, "-c", code, "simulate", path, "--json"],
                             capture_output=True, text=True, timeout=timeout)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    try:
        out = json.loads(run.stdout)
    except ValueError:
        return {"error": f"exit {run.returncode}: {run.stderr.strip()[-200:]}"}
    sim = float(out.get("time") or 0.0)
    fig = {"simulate command wall s": wall, "simulate command CPU s": cpu,
           "simulated s": sim, "ok": bool(out.get("ok")),
           "real-time factor (command wall)": sim / wall if wall > 0 else None,
           "real-time factor (closed loop)": out.get("loop_real_time_factor")}
    # the command loads the spec before simulate() starts: its "load" stage is ~0
    fig.update({f"stage {k} s": v for k, v in (out.get("timings") or {}).items() if k != "load"})
    fig.update({f"stage {k} CPU s": v for k, v in (out.get("cpu_timings") or {}).items()
                if k != "load"})
    if sim and cpu > 0:
        fig["real-time factor (command CPU)"] = sim / cpu
    return fig


def figures(instances) -> list:
    """One :class:`~.common.Limits` (kind ``simulate``) per instance."""
    from .common import Limits
    out = []
    for inst in instances:
        lim = Limits(inst.name, "simulate")
        try:
            lim.figures.update(simulate_command(inst))
        except subprocess.TimeoutExpired:
            lim.figures["error"] = "timed out"
        out.append(lim)
    return out
