"""A loop of 20 signals (SIGTERM to the command, SIGINT to its process group, as
Ctrl-C sends it) during lemma solving: each run exits 143/130 and no process of the
run (lemma solvers ``certify/braking/_solve.py`` included) is alive once it has exited.

No settling time: the CLI ends *and reaps* every descendant before it exits
(:func:`rimmp_fm.cli.interrupt.end_children`), and every process of the run is its
child (the lemma solvers are started by the CLI itself), so the moment ``wait``
returns each of them is gone; a fixed sleep would only measure how busy the machine
is."""
from __future__ import annotations

import random
import signal
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import faults  # noqa: E402

psutil = pytest.importorskip("psutil")

#: a robot and nothing to plan: the pipeline goes straight to the braking lemmas
LEMMAS_ONLY = """spec lemmas
workspace box(0, 0, 10, 10)
robot R1 controllable { radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1 start (1, 1) }
"""


def _solvers(procs) -> list:
    out = []
    for p in procs:
        try:
            if any(a.endswith("_solve.py") for a in p.cmdline()):
                out.append(p)
        except psutil.Error:
            pass
    return out


def test_no_process_of_the_run_outlives_twenty_interrupts_during_lemma_solving(tmp_path):
    spec = tmp_path / "lemmas.rimmp"
    spec.write_text(LEMMAS_ONLY, encoding="utf-8")
    rng = random.Random(16)
    reached = 0
    for i in range(20):
        sig = (signal.SIGTERM, signal.SIGINT)[i % 2]
        # --confirm-lemmas: without it the core certifies the lemmas and no solver runs
        proc = faults.start(spec, "--out", tmp_path / f"b{i}", "--quiet", "--jobs", "1",
                            "--confirm-lemmas", start_new_session=True)
        seen: dict[int, object] = {}

        def solving() -> bool:
            for p in faults.descendants(proc.pid):
                seen.setdefault(p.pid, p)
            return proc.poll() is not None or bool(_solvers(seen.values()))
        assert faults.wait_for(solving, timeout=600, step=0.01)
        if proc.poll() is None:
            reached += 1
            time.sleep(rng.uniform(0, 0.3))          # somewhere inside the solving
            for p in faults.descendants(proc.pid):
                seen.setdefault(p.pid, p)
        rc, out, err, _ = _interrupt(proc, sig, seen)
        left = faults.alive(seen.values())           # at once: the run reaped them all
        for p in left:                               # do not leave them to the suite
            p.kill()
        assert not left, (i, [p.cmdline() for p in left])
        assert rc in (0, 128 + sig), (i, rc, err)
        assert "Traceback" not in err
    assert reached >= 15, reached                    # the signals came during solving


def _interrupt(proc, sig, seen):
    import os
    if proc.poll() is None:
        try:
            if sig == signal.SIGINT:
                os.killpg(os.getpgid(proc.pid), sig)
            else:
                proc.send_signal(sig)
        except ProcessLookupError:
            pass
    while proc.poll() is None:                       # record what it starts meanwhile
        for p in faults.descendants(proc.pid):
            seen.setdefault(p.pid, p)
        time.sleep(0.005)
    out, err = proc.communicate()
    return proc.returncode, out, err, None
