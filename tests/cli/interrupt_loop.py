"""A seeded loop of interrupts into ``rimmp-check specs/warehouse.rimmp --out B``.

    python tests/cli/interrupt_loop.py [--runs 30] [--seed 10] [--max-delay 18]

Builds a valid bundle B once, then, ``--runs`` times, starts the pipeline into
B, waits a seeded random time and sends SIGINT to its process group (as Ctrl-C
does) or SIGTERM to the main process, alternately.  Each run must exit 130/143
(or 0 if it finished first) with one line and no traceback, leave B
byte-identical (its signed files, if the run finished), leave no temporary
sibling and no process alive 0.1 s after it exited (psutil).  Prints one line per run and a summary; exit 1 on any
failure.  (Not collected by pytest: it takes several minutes.)
"""
from __future__ import annotations

import argparse
import random
import signal
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import faults  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--seed", type=int, default=10)
    ap.add_argument("--max-delay", type=float, default=18.0)
    a = ap.parse_args()
    spec = faults.SPECS / "warehouse.rimmp"
    work = Path(tempfile.mkdtemp(prefix="rimmp-loop-"))
    b = work / "B"
    r = faults.run(spec, "--out", b, "--quiet", "--jobs", "2", timeout=900)
    assert r.returncode == 0, r.stderr
    before = faults.digest(b)
    signed = {k: v for k, v in before.items() if k != "timings.json"}
    rng = random.Random(a.seed)
    bad = 0
    for i in range(a.runs):
        sig = (signal.SIGINT, signal.SIGTERM)[i % 2]
        delay = rng.uniform(0.2, a.max_delay)
        proc = faults.start(spec, "--out", b, "--quiet", "--jobs", "2", start_new_session=True)
        faults.wait_for(lambda: proc.poll() is not None or faults.guarded(proc.pid))
        faults.wait_for(lambda: proc.poll() is not None, timeout=delay)
        t0 = time.monotonic()
        # no process of the run may be alive 0.1 s after it exited
        rc, out, err, orphans = faults.interrupt(proc, sig, group=sig == signal.SIGINT,
                                                 settle=0.1)
        took = time.monotonic() - t0
        now = faults.digest(b)
        lines = faults.message_lines(err)
        problems = []
        if rc == 0:
            if {k: v for k, v in now.items() if k != "timings.json"} != signed:
                problems.append("finished, but the new bundle differs")
        else:
            if rc != 128 + sig:
                problems.append(f"exit {rc}")
            if now != before:
                problems.append("bundle changed")
            if len(lines) != 1 or "Traceback" in err:
                problems.append(f"stderr: {err!r}")
            if out:
                problems.append(f"stdout: {out!r}")
        if orphans:
            problems.append(f"{len(orphans)} process(es) left")
        if faults.leftovers(work):
            problems.append(f"left {faults.leftovers(work)}")
        bad += bool(problems)
        print(f"run {i + 1:2d}: {signal.Signals(sig).name} after {delay:5.2f} s -> exit {rc} "
              f"in {took:.2f} s; {'; '.join(problems) or 'ok'}", flush=True)
        before = now if rc == 0 else before
    print(f"{a.runs - bad} passed, {bad} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
