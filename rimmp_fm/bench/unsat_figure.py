"""Limit figure (h): what unsat certificates cost (issue "every no certified").

For a spec with a single problem: *production* is ITMP on z3 (the plan and
every unsat K); *with certificates* adds the certifying producer (the registry's
``proves_unsat`` choice, :mod:`rimmp_fm.tmp.unsatcert`, one session for the
claim) on the trusted core's own query of every unsat K; *checking* is the core deriving its query and checking the certificate
(:mod:`rimmp_fm.check.unsat`), against *solving* (production's solver seconds
on those K); the certificate's size per unsat query; and the producer's time
against z3 alone on the same core query.  Targets: with/without <= 3x on
zigzag with 16 walls, checking/solving <= 1x.  Ratios are within one run.
The same with/without ratio is also taken over whole processes (start-up,
loading, production, the certificates, their re-check by the core and writing
them: :func:`commands`).

``python -m rimmp_fm.bench.unsat_figure [SPEC…]`` measures spec files (default:
``specs/zigzag.rimmp``; ``zigzag:N`` is the family's N-wall instance; ``--per-k``
adds the producer on each K alone; ``--no-commands`` leaves out the whole
commands ``rimmp-check plan`` against ``rimmp-check plan --certify-unsat``,
:func:`commands`); the suites measure their smallest zigzag instance (:func:`limits`).
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any, Sequence

FAMILIES = ("zigzag",)


def _z3_on(q: Any) -> float:
    """Seconds z3 takes on the core's query ``q`` (its clauses and atoms as given)."""
    import z3
    reals: dict[str, Any] = {}
    lits: dict[int, Any] = {}
    for v in range(1, q.nvars + 1):
        a = q.atoms.get(v)
        if a is None:
            lits[v] = z3.Bool(f"b{v}")
            continue
        terms = [z3.RealVal(str(c)) * reals.setdefault(n, z3.Real(n)) for n, c in a.coefs]
        lits[v] = (z3.Sum(terms) < z3.RealVal(str(a.const))) if a.strict else \
            (z3.Sum(terms) <= z3.RealVal(str(a.const)))
    s = z3.Solver()
    for cl in q.clauses:
        s.add(z3.Or([lits[x] if x > 0 else z3.Not(lits[-x]) for x in cl]) if cl else
              z3.BoolVal(False))
    t0 = time.perf_counter()
    s.check()
    return time.perf_counter() - t0


def measure(text: str, timeout: float = 120.0, per_k: bool = False
            ) -> dict[str, float | int | str]:
    """Figure (h) of one spec text (its only problem); ``per_k``: also the producer on
    each K alone, without the lemmas of the K before (the gain of reusing them)."""
    from ..check.unsat import check_unsat
    from ..check.unsat_encode import Unrolling, encode
    from ..lang.load import load_spec
    from ..tmp import plan
    from ..solvers.registry import open_prover
    from ..tmp.unsatcert import prove_unsat
    spec = load_spec(text)
    problem = spec.problems[0].name
    # untimed: z3's and the producer's first import and set-up
    plan(spec, problem=problem, backend="z3")
    prove_unsat(encode(spec, 0, problem), timeout=timeout)
    t0 = time.perf_counter()
    res = plan(spec, problem=problem, backend="z3")
    production = time.perf_counter() - t0
    unsat = [h for h in res.horizons if str(h.status) == "unsat"]
    produce = check = z3_alone = alone = 0.0
    sizes: list[int] = []
    lemmas = steps = 0
    failed = 0
    prover = open_prover()        # the registry's proves_unsat producer, one claim's session
    produced, checked = Unrolling(spec, problem), None     # K after K, as the bundle's are
    for h in unsat:
        t1 = time.perf_counter()
        q = produced.query(h.k)
        encoding = time.perf_counter() - t1
        got = prover.prove(q, timeout)
        produce += time.perf_counter() - t1
        if per_k:                 # the same producer on each K alone (no lemma reuse)
            t3 = time.perf_counter()
            prove_unsat(q, timeout=timeout)
            alone += encoding + time.perf_counter() - t3
        z3_alone += _z3_on(q)
        if got.certificate is None:
            failed += 1
            continue
        t2 = time.perf_counter()
        if checked is None:
            checked = Unrolling(spec, problem)
        ok = check_unsat(got.certificate, checked.query(h.k)).ok
        check += time.perf_counter() - t2
        failed += not ok
        sizes.append(len(json.dumps(got.certificate)))
        lemmas += len(got.certificate["lemmas"])
        steps += len(got.certificate["steps"])
    solving = sum(h.seconds for h in unsat)
    f: dict[str, float | int | str] = {
        "unsat queries": len(unsat), "not certified": failed,
        "production s": production, "with certificates s": production + produce,
        "certificates/production": (production + produce) / production if production else 0.0,
        "checking s": check, "solving s": solving,
        "checking/solving": check / solving if solving else 0.0,
        "certificate bytes max": max(sizes, default=0),
        "certificate bytes mean": sum(sizes) / len(sizes) if sizes else 0.0,
        "lemmas": lemmas, "steps": steps,
        "producer s": produce, "z3 on the core query s": z3_alone,
        "producer/z3": produce / z3_alone if z3_alone else 0.0}
    if per_k:
        f["producer per K alone s"] = alone
    return f


#: seconds one whole command may take (a command over it is reported, never waited for)
COMMAND_TIMEOUT = 600.0


def commands(text: str, repeat: int = 1) -> dict[str, float]:
    """Figure (h) as whole processes: ``rimmp-check plan SPEC`` against ``rimmp-check
    plan SPEC --certify-unsat DIR`` (which also re-checks every certificate with the
    core and writes them), each a child process (wall and CPU seconds of the child,
    medians over ``repeat`` rounds, the two commands interleaved in each round so that
    a change of load slows them alike)."""
    import os
    import statistics
    import tempfile
    from .common import timed
    from .process_figure import COMMAND
    runs: dict[str, list[tuple[float, float]]] = {"plan": [], "certify": []}
    with tempfile.TemporaryDirectory() as d:
        spec = os.path.join(d, "spec.rimmp")
        with open(spec, "w", encoding="utf-8") as fh:
            fh.write(text)
        for r in range(max(1, repeat)):
            argvs = {"plan": [*COMMAND, "plan", spec],
                     "certify": [*COMMAND, "plan", spec, "--certify-unsat",
                                 os.path.join(d, f"certificates{r}")]}
            for label, argv in argvs.items():
                wall, cpu, run = timed(argv, COMMAND_TIMEOUT)
                if run.returncode != 0:
                    last = (run.stderr.strip().splitlines() or [""])[-1][:160]
                    raise RuntimeError(f"rimmp-check {' '.join(argv[len(COMMAND):])}: exit "
                                       f"{run.returncode}: {last}")
                runs[label].append((wall, cpu))

    def med(label: str, i: int) -> float:
        return statistics.median(x[i] for x in runs[label])

    f = {"plan process s": med("plan", 0), "plan process cpu s": med("plan", 1),
         "plan --certify-unsat process s": med("certify", 0),
         "plan --certify-unsat process cpu s": med("certify", 1)}
    f["processes certificates/production"] = (f["plan --certify-unsat process s"]
                                              / f["plan process s"])
    f["processes certificates/production cpu"] = (f["plan --certify-unsat process cpu s"]
                                                  / f["plan process cpu s"])
    return f


def limits(instances: Sequence[Any]) -> list[Any]:
    """Figure (h) as :class:`~.suite.Limits` rows: the smallest zigzag instance of the
    suite (zigzag24 would take the producer many minutes; measure zigzag:16 alone),
    in-process (:func:`measure`) and as whole commands (:func:`commands`)."""
    from .common import Limits
    rows = []
    mine = [i for i in instances if i.family in FAMILIES]
    for inst in sorted(mine, key=lambda i: i.size)[:1]:
        lim = Limits(inst.name, "unsat certificates")
        for part in (measure, commands):
            try:
                lim.figures.update({f"(h) {k}": v for k, v in part(inst.text).items()})
            except Exception as e:      # reported in the table, never lost
                lim.figures[f"(h) {part.__name__} error"] = f"{type(e).__name__}: {e}"[:200]
        rows.append(lim)
    return rows


def main(argv: list[str]) -> int:
    root = Path(__file__).resolve().parents[2]
    per_k = "--per-k" in argv
    whole = "--no-commands" not in argv
    argv = [a for a in argv if a not in ("--per-k", "--no-commands")]
    texts = [(Path(a).stem, Path(a).read_text(encoding="utf-8")) for a in argv
             if not a.startswith("zigzag:")]
    for a in argv:        # zigzag:N is the bench family with N walls
        if a.startswith("zigzag:"):
            from .families import zigzag
            inst = zigzag(int(a.split(":", 1)[1]))
            texts.append((inst.name, inst.text))
    if not argv:
        texts = [("zigzag", (root / "specs" / "zigzag.rimmp").read_text(encoding="utf-8"))]
    for name, text in texts:
        f: dict[str, Any] = dict(measure(text, per_k=per_k))
        if whole:
            f.update(commands(text))
        print(name + ": " + ", ".join(f"{k} {v:.3f}" if isinstance(v, float) else f"{k} {v}"
                                      for k, v in f.items()), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
