"""Limit figure (g): the audit's time against the production run that wrote the bundle.

For an instance, *production* is the main job, the command that writes a
certificate bundle (``rimmp-check SPEC --out DIR --jobs 1``: plans, mission,
independent re-checks, unsat and lemma certificates), and the *audit* is the
command ``rimmp-check audit DIR --jobs 1`` on that bundle: with its solvers
(lemma re-runs, unsat claims without certificates re-run on two solvers, no
budget) and with ``--no-solvers``.  Each is a whole process, as users run it
(start-up included), timed in wall seconds and in CPU seconds of the process
and its solver subprocesses (``RUSAGE_CHILDREN``); the ratios are within one
run, so a loaded machine slows both alike.

The quick and full suites measure the smallest instance of each family that
writes a cheap bundle (zigzag, game: about 8 s each); ``python -m
rimmp_fm.bench.audit_figure [SPEC…]`` measures the committed specs (default:
``specs/*.rimmp``) for the README.  Target (issue "Performance"): audit <= 0.1 x
production, with lemmas.  The audit with ``--no-solvers`` also counts the unsat
answers it certifies among all of the bundle's unsat answers (issue "every no
certified": all of them, since nothing can be confirmed without solvers).
"""
from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path
from typing import Sequence

FAMILIES = ("zigzag", "game")   # the bench's bundles that are cheapest to write


#: seconds one command of the figure may take before it is reported, never waited for
TIMEOUT = 600.0


def _run(argv: list[str], what: str) -> tuple[float, float, str]:
    """(wall s, CPU s, standard output) of the command ``argv``; RuntimeError naming
    ``what`` if it fails (exit 1 or 2; an audit's 3, "not fully checked", is an answer)."""
    from .common import timed
    wall, cpu, run = timed(argv, TIMEOUT)
    if run.returncode not in (0, 3):
        last = (run.stderr.strip().splitlines() or [""])[-1][:160]
        raise RuntimeError(f"{what}: exit {run.returncode}: {last}")
    return wall, cpu, run.stdout


#: how the audit's statements of an unsat answer begin ("no plan within K_max = …",
#: "no plan with K < …", "no other system move: … refuted pair(s) …")
UNSAT_STATEMENTS = ("no plan", "no other system move")


def unsat_certified(verdicts: Sequence) -> tuple[int, int]:
    """(certified, all) among the audit's verdicts on unsat answers: a "no" is
    certified only when every K of it is refuted by a certificate the core accepts."""
    mine = [v for v in verdicts if v.statement.startswith(UNSAT_STATEMENTS)]
    return sum(str(v.verdict) == "certified" for v in mine), len(mine)


def _audit(out: str, use_solvers: bool) -> dict:
    """The audit command on ``out`` (``--json``): its times, status and unsat count."""
    from ..check.verdict import ClaimVerdict, Verdict
    from .process_figure import COMMAND
    argv = [*COMMAND, "audit", out, "--jobs", "1", "--json"]
    wall, cpu, text = _run(argv if use_solvers else [*argv, "--no-solvers"], "audit")
    got = json.loads(text)
    verdicts = [ClaimVerdict(v["claim"], v["statement"], Verdict(v["verdict"]))
                for v in got["verdicts"]]
    done, every = unsat_certified(verdicts)
    return {"seconds": wall, "cpu": cpu, "status": str(got["status"]),
            "unsat": f"{done}/{every}"}


def measure(text: str) -> dict[str, float | str]:
    """Figure (g) of one spec text: the main job, the audit and the audit with
    ``--no-solvers``, each a whole command, CPU and wall seconds, and the
    audit/production ratios."""
    from .process_figure import COMMAND
    with tempfile.TemporaryDirectory(prefix="rimmp-audit-fig-") as tmp:
        spec, out = str(Path(tmp) / "spec.rimmp"), str(Path(tmp) / "bundle")
        Path(spec).write_text(text, encoding="utf-8")
        prod_wall, prod_cpu, _ = _run([*COMMAND, spec, "--out", out, "--jobs", "1", "--quiet"],
                                      "the main job")
        full, bare = _audit(out, True), _audit(out, False)
    f: dict[str, float | str] = {
        "production cpu s": prod_cpu, "production wall s": prod_wall,
        "audit cpu s": full["cpu"], "audit wall s": full["seconds"],
        "audit --no-solvers cpu s": bare["cpu"], "audit status": full["status"],
        # with --no-solvers nothing can be confirmed: every "no" must be certified
        "unsat claims certified / all (--no-solvers)": bare["unsat"]}
    if prod_cpu > 0:
        f["audit/production cpu"] = full["cpu"] / prod_cpu
        f["audit --no-solvers/production cpu"] = bare["cpu"] / prod_cpu
    if prod_wall > 0:
        f["audit/production wall"] = full["seconds"] / prod_wall
    return f


def chosen(instances: Sequence) -> list:
    """The smallest instance of each family in :data:`FAMILIES` (one bundle each)."""
    best: dict[str, object] = {}
    for inst in instances:
        if inst.family in FAMILIES and (inst.family not in best
                                        or inst.size < best[inst.family].size):
            best[inst.family] = inst
    return [best[f] for f in FAMILIES if f in best]


def limits(instances: Sequence) -> list:
    """Figure (g) as :class:`~.common.Limits` rows for the suite's report and CSV."""
    from .common import Limits
    rows = []
    for inst in chosen(instances):
        lim = Limits(inst.name, "audit")
        try:
            lim.figures.update({f"(g) {k}": v for k, v in measure(inst.text).items()})
        except RuntimeError as e:      # reported in the table, never lost
            lim.figures["(g) error"] = str(e)[:200]
        rows.append(lim)
    return rows


def main(argv: list[str]) -> int:
    root = Path(__file__).resolve().parents[2]
    specs = [Path(a) for a in argv] or sorted((root / "specs").glob("*.rimmp"))
    print("spec,production_cpu_s,production_wall_s,audit_cpu_s,audit_wall_s,"
          "audit_no_solvers_cpu_s,audit_over_production_cpu,audit_over_production_wall,"
          "audit_status,unsat_certified_no_solvers")
    for p in specs:
        f = measure(p.read_text(encoding="utf-8"))
        print(",".join([p.stem] + [f"{f[k]:.3f}" if isinstance(f.get(k), float) else str(
            f.get(k, "")) for k in ("production cpu s", "production wall s", "audit cpu s",
                                    "audit wall s", "audit --no-solvers cpu s",
                                    "audit/production cpu", "audit/production wall",
                                    "audit status",
                                    "unsat claims certified / all (--no-solvers)")]),
              flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
