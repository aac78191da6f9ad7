"""Figure (e) over the game set: ``synthesize`` against a direct Spot game, spec by spec.

``python -m rimmp_fm.bench.game_figure [DIR] [--repeat N] [--timeout S] [--csv FILE] [--processes]``
runs every ``.rimmp`` mission game of ``DIR`` (default: the shipped set
``rimmp_fm/bench/games/``, SYNTCOMP TLSF specs translated by
:mod:`.tlsf`).  Each spec runs in its own forked process (a spec that
exceeds ``--timeout`` CPU-bound seconds is reported, not waited for); in
that process, after one warm-up round, ``repeat`` interleaved rounds of

* ``synth``: :func:`rimmp_fm.mission.synthesize` — the arena from the
  guarded commands, the game (parity automaton, product, Zielonka, the
  strategy's outcome graph) and the independent strategy check;
* ``direct``: :func:`.direct.direct_spot` on the same arena (built before the
  clock starts) — the parity automaton, ``spot.product``,
  ``solve_parity_game``, no strategy read back, no check;
* Spot's own synthesis of the untranslated formula (:mod:`.ltlsynt`: the
  ltlsynt pipeline with its ``--verify`` check), the yardstick, once;

and with ``--processes`` the whole processes, ``rimmp-check synth`` against
Spot's own synthesis as a script, wall seconds;

are timed in CPU seconds (``time.process_time``) and the medians compared.
The phases of ``synth`` (arena, automaton, product, solve, strategy, check)
come from its ``info["seconds"]``.  The two answers must agree (a
disagreement is listed and fails the run, exit 1), and so must Spot's own
synthesis (``ltl_to_game``, ``solve_game``) on the untranslated TLSF formula of
the file's header; SYNTCOMP's status comment is compared and a difference is
printed as a note (three known ones, see :func:`status_notes`).
"""
from __future__ import annotations

import re
import statistics
import sys
import time
from pathlib import Path

from .common import timed

GAMES_DIR = Path(__file__).parent / "games"
PHASES = ("arena", "automaton", "product", "solve", "strategy", "check")


def family(name: str) -> str:
    """``ltl2dba07`` -> ``ltl2dba``, ``simple_arbiter3`` -> ``simple_arbiter``."""
    return re.sub(r"(_modified)?\d*$", "", name.removesuffix("_modified"))


def expected_status(text: str) -> str | None:
    m = re.search(r"^# status \(SYNTCOMP\): (realizable|unrealizable)", text, flags=re.M)
    return m.group(1) if m else None


def tlsf_reference(text: str) -> tuple[str, list[str]] | None:
    """(formula, outputs) of the untranslated TLSF spec from the file's header, if any."""
    f = re.search(r"^# tlsf \(Spot syntax\): (.*)$", text, flags=re.M)
    o = re.search(r"^# outputs: (.*)$", text, flags=re.M)
    return (f.group(1), o.group(1).split()) if f and o else None


def spot_synthesis(formula: str, outputs: list[str]) -> bool:
    """Spot's own LTL synthesis on the untranslated TLSF formula (:mod:`.ltlsynt`:
    ltlsynt's pipeline with its ``--verify`` check): the yardstick, and a reference
    for the translation as well."""
    from .ltlsynt import spot_synthesis as own
    return own(formula, outputs)


def processes(path: Path, repeat: int = 1, timeout: float = 120.0) -> dict:
    """Whole processes, wall seconds, medians of ``repeat`` interleaved rounds:
    ``rimmp-check synth FILE --quiet --jobs 1`` against Spot's own synthesis of the
    header formula run as a script (:mod:`.ltlsynt`), each from a cold start."""
    import os
    import subprocess
    ref = tlsf_reference(path.read_text())
    if ref is None:
        return {}
    here = os.path.join(os.path.dirname(sys.executable), "rimmp-check")
    rimmp = [here] if os.access(here, os.X_OK) else \
        [sys.executable, "-m", "rimmp_fm.cli.entry"]
    peer = [sys.executable, str(Path(__file__).with_name("ltlsynt.py")), ref[0], *ref[1]]
    mine, theirs = [], []
    try:
        for _ in range(repeat):
            mine.append(timed(rimmp + ["synth", str(path), "--quiet", "--jobs", "1"],
                              timeout)[0])
            dt, _, run = timed(peer, timeout)
            answer = (run.stdout.split() or ["?"])[0]       # the peer's first word
            theirs.append(dt)
    except subprocess.TimeoutExpired:
        return {"proc_error": f"over {timeout:g} s"}
    s, t = statistics.median(mine), statistics.median(theirs)
    return {"synth_proc_s": s, "ltlsynt_proc_s": t, "proc_ratio": s / t,
            "ltlsynt_proc": answer}


def measure(text: str, repeat: int = 3) -> dict:
    """One spec, in this process: the medians of ``repeat`` interleaved rounds (CPU s)."""
    from ..lang.load import load_spec
    from ..mission.games import mission_formula
    from ..mission.synth import mission_arena, synthesize
    from .direct import direct_spot
    spec = load_spec(text)
    arena = mission_arena(spec)
    formula = mission_formula(spec.mission)
    synth_s, direct_s, phases = [], [], {p: [] for p in PHASES}
    status = direct = None
    for r in range(repeat + 1):          # round 0 warms up (first calls into Spot)
        t0 = time.process_time()
        res = synthesize(spec)
        dt = time.process_time() - t0
        t0 = time.process_time()
        won = direct_spot(arena, formula)
        dd = time.process_time() - t0
        status = getattr(res.status, "value", res.status)
        direct = "realizable" if won else "unrealizable"
        if r == 0:
            continue
        synth_s.append(dt)
        direct_s.append(dd)
        secs = {**res.info.get("seconds", {}), **res.info.get("game", {}).get("seconds", {})}
        for p in PHASES:
            phases[p].append(secs.get(p, 0.0))
    s, d = statistics.median(synth_s), statistics.median(direct_s)
    ref = tlsf_reference(text)
    extra = {}
    if ref is not None:
        own = []
        for _ in range(repeat):
            t0 = time.process_time()
            extra["ltlsynt"] = "realizable" if spot_synthesis(*ref) else "unrealizable"
            own.append(time.process_time() - t0)
        extra["ltlsynt_s"] = statistics.median(own)
        extra["own_ratio"] = s / extra["ltlsynt_s"] if extra["ltlsynt_s"] > 0 else float("inf")
    return {"synth": status, "direct": direct, "synth_s": s, "direct_s": d, **extra,
            "ratio": s / d if d > 0 else float("inf"),
            "states": len(arena.states),
            **{f"{p}_s": statistics.median(v) for p, v in phases.items()}}


def run_set(paths, repeat: int = 3, timeout: float = 120.0, on_row=None,
            whole: bool = False) -> list[dict]:
    """``measure`` of every path, each in a forked process stopped after ``timeout`` s;
    with ``whole``, also :func:`processes` (whole processes against Spot's own)."""
    from ..mission import synth  # noqa: F401  (imported once, before forking)
    import spot  # noqa: F401
    from .common import compile_bytecode, forked as _forked
    if whole:
        compile_bytecode()   # the whole processes start as an installed user's would
    rows = []
    for p in paths:
        p = Path(p)
        text = p.read_text()
        row = {"spec": p.stem, "family": family(p.stem), "expected": expected_status(text)}
        try:
            row.update(_forked(measure, text, repeat, timeout=timeout)[0])
        except RuntimeError as e:   # the child's error, or over the time limit
            row["error"] = str(e)
        if whole:
            row.update(processes(p, repeat, timeout))
        rows.append(row)
        if on_row:
            on_row(row)
    return rows


def disagreements(rows) -> list[str]:
    """Specs where synth, the direct game and Spot's own synthesis do not all agree."""
    out = []
    for r in rows:
        if "error" in r:
            continue
        answers = {r["synth"], r["direct"]} | ({r["ltlsynt"]} if "ltlsynt" in r else set()) \
            | ({r["ltlsynt_proc"]} if "ltlsynt_proc" in r else set())
        if len(answers) > 1:
            out.append(f"{r['spec']}: synth {r['synth']}, direct {r['direct']}, "
                       f"Spot's synthesis {r.get('ltlsynt')}")
    return out


def status_notes(rows) -> list[str]:
    """Specs whose SYNTCOMP status comment differs from the (agreeing) answers.  Known:
    lilydemo15 and lilydemo16 (realizable for Mealy machines, also by Spot's own
    synthesis) and lilydemo04_modified (made unrealizable, its comment not updated)."""
    return [f"{r['spec']}: answered {r['synth']}, the SYNTCOMP comment says {r['expected']}"
            for r in rows if "error" not in r and r["expected"] and r["synth"] != r["expected"]]


def families_table(rows, limit: float = 2.0) -> list[dict]:
    """Per family (and "all"): specs, solved, median and max synth/direct, how many <= limit."""
    out = []
    groups: dict[str, list] = {}
    for r in rows:
        groups.setdefault(r["family"], []).append(r)
    groups["all"] = list(rows)
    for name, rs in groups.items():
        ok = [r for r in rs if "ratio" in r]
        ratios = [r["ratio"] for r in ok]
        out.append({"family": name, "specs": len(rs), "solved": len(ok),
                    "median": statistics.median(ratios) if ratios else None,
                    "max": max(ratios) if ratios else None,
                    "within": sum(1 for x in ratios if x <= limit)})
    return out


def against_spot(rows) -> dict[str, dict]:
    """Median and max of synth / Spot's own synthesis, in process (CPU s) and as whole
    processes (wall s), over the specs both answered; ``unknown``: specs with a header
    formula where synth gave no answer (over the time limit or an error)."""
    out = {}
    for key in ("own_ratio", "proc_ratio"):
        xs = [r[key] for r in rows if key in r]
        out[key] = {"specs": len(xs), "median": statistics.median(xs) if xs else None,
                    "max": max(xs) if xs else None}
    out["unknown"] = [r["spec"] for r in rows if "error" in r]
    return out


def shares(rows) -> dict[str, float]:
    """Each phase's share of the summed synth time over the solved specs."""
    ok = [r for r in rows if "ratio" in r]
    total = sum(r["synth_s"] for r in ok) or 1.0
    return {p: sum(r[f"{p}_s"] for r in ok) / total for p in PHASES}


def main(argv=None) -> int:
    import argparse
    import csv
    ap = argparse.ArgumentParser(prog="python -m rimmp_fm.bench.game_figure")
    ap.add_argument("dir", nargs="?", default=str(GAMES_DIR))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--csv")
    ap.add_argument("--processes", action="store_true",
                    help="also time whole processes: rimmp-check synth against Spot's own")
    a = ap.parse_args(argv)
    paths = sorted(Path(a.dir).glob("*.rimmp"))

    def show(r):
        if "error" in r:
            print(f"{r['spec']:22} {r['error']}", flush=True)
        else:
            ph = " ".join(f"{p} {r[f'{p}_s']:.3f}" for p in PHASES)
            own = f" own {r['ltlsynt_s']:.4f} x{r['own_ratio']:.1f}" if "own_ratio" in r else ""
            proc = f" proc x{r['proc_ratio']:.2f}" if "proc_ratio" in r else ""
            print(f"{r['spec']:22} {r['synth']:12} synth {r['synth_s']:.3f} direct "
                  f"{r['direct_s']:.3f} ratio {r['ratio']:.2f}{own}{proc}  [{ph}]", flush=True)
    rows = run_set(paths, a.repeat, a.timeout, show, whole=a.processes)
    print()
    for f in families_table(rows):
        med = "-" if f["median"] is None else f"{f['median']:.2f}"
        mx = "-" if f["max"] is None else f"{f['max']:.2f}"
        print(f"{f['family']:16} specs {f['specs']:3} solved {f['solved']:3} median {med:>6} "
              f"max {mx:>6} <= 2x {f['within']}")
    print("synth phases:", ", ".join(f"{p} {v:.0%}" for p, v in shares(rows).items()))
    vs = against_spot(rows)
    for key, label in (("own_ratio", "in process, CPU"), ("proc_ratio", "whole process, wall")):
        v = vs[key]
        if v["specs"]:
            print(f"synth / Spot's own synthesis ({label}): median {v['median']:.2f}, "
                  f"max {v['max']:.2f} over {v['specs']} specs")
    print(f"no answer from synth: {len(vs['unknown'])} {' '.join(vs['unknown'])}")
    if a.csv:
        keys = ["spec", "family", "expected", "synth", "direct", "ltlsynt", "synth_s", "direct_s",
                "ratio", "ltlsynt_s", "own_ratio", "synth_proc_s", "ltlsynt_proc_s",
                "proc_ratio", "ltlsynt_proc",
                "states"] + [f"{p}_s" for p in PHASES] + ["error"]
        with open(a.csv, "w", newline="") as fh:
            wr = csv.DictWriter(fh, keys, extrasaction="ignore")
            wr.writeheader()
            wr.writerows(rows)
    for n in status_notes(rows):
        print("note:", n)
    bad = disagreements(rows)
    for b in bad:
        print("DISAGREEMENT", b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
