"""Lemma scripts run in one process per solver: the same answers as one process per
script, each script's answers its own, a script's timeout its own, and a deadline
that stops everything is reported as such (never as an answer)."""
from __future__ import annotations

import subprocess
import sys
import textwrap
import time

import pytest

from rimmp_fm.certify.braking import discharge as D

from bundle_cases import CERTS

EXPECT = ["sat", "unsat"]
LEMMAS = sorted((CERTS / "warehouse" / "lemmas").glob("*.smt2"))


@pytest.fixture
def count_processes(monkeypatch):
    started = []
    real = subprocess.Popen

    def popen(cmd, *a, **k):
        started.append(cmd)
        return real(cmd, *a, **k)
    monkeypatch.setattr(D.subprocess, "Popen", popen)
    return started


@pytest.mark.parametrize("solver", ["z3", "cvc5"])
def test_one_process_per_solver_gives_every_script_the_answers_of_its_own_process(
        solver, count_processes, monkeypatch):
    """The batch against the reference (each script alone in its own process), on
    the 19 lemmas of the warehouse bundle."""
    # cvc5's first configuration gets FIRST_TRY seconds a lemma; on a busy machine one
    # may need more, and its retry would start a second process: give it all the time
    monkeypatch.setattr(D, "FIRST_TRY", 300.0)
    batch = D.run_batch(solver, LEMMAS, [2] * len(LEMMAS), timeout=300.0)
    in_batch = len(count_processes)
    alone = [D.run_batch(solver, [p], [2], timeout=300.0)[0] for p in LEMMAS]
    assert [r.answers for r in batch] == [r.answers for r in alone] == [EXPECT] * len(LEMMAS)
    assert in_batch == 1                       # every script answered by the first config
    assert all(r.version and r.version.startswith(solver) for r in batch)
    assert all(r.seconds > 0 and not r.error and not r.budget for r in batch)


def test_discharge_starts_one_process_per_solver(count_processes, monkeypatch):
    monkeypatch.setattr(D, "FIRST_TRY", 300.0)   # no retry process under load
    runs = D.discharge(LEMMAS, [EXPECT] * len(LEMMAS), timeout=300.0, jobs=2)
    assert all(D.verdict(EXPECT, by)[0] == "discharged" for by in runs)
    assert sorted(cmd[2] for cmd in count_processes) == ["cvc5", "z3"]


# ------------------------------------------------------------ timeouts, one script at a time
FAKE = textwrap.dedent("""
    import sys, time
    args = [a for a in sys.argv[2:] if "=" not in a]
    print("version: fake 1", flush=True)
    for i, name in enumerate(args):
        print(f"file: {i}", flush=True)
        text = open(name).read()
        if "HANG" in text:
            print("answer: sat", flush=True)
            time.sleep(600)
        print("answer: sat", flush=True)
        print("answer: unsat", flush=True)
        print(f"done: {i}", flush=True)
""")


@pytest.fixture
def fake_solver(tmp_path, monkeypatch):
    script = tmp_path / "fake_solve.py"
    script.write_text(FAKE)
    monkeypatch.setattr(D, "SOLVE", script)
    monkeypatch.setitem(D.CONFIGS, "fake", [{}])
    files = []
    for i, body in enumerate(["ok", "HANG", "ok", "ok"]):
        files.append(tmp_path / f"s{i}.smt2")
        files[-1].write_text(body)
    return files


# 10 s, not less: the fake solver is a Python process, which a busy CI machine starts slowly
def test_a_script_that_hangs_times_out_alone_and_the_rest_still_run(fake_solver,
                                                                     count_processes):
    runs = D.run_batch("fake", fake_solver, [2] * 4, timeout=10.0)
    assert [r.answers for r in runs] == [EXPECT, ["sat", "unknown"], EXPECT, EXPECT]
    assert runs[1].error.startswith("timeout after 10.0 s") and not runs[1].budget
    assert not any(r.error for r in (runs[0], runs[2], runs[3]))
    assert D.verdict(EXPECT, {"fake": runs[1]})[0] == "unknown"
    assert len(count_processes) == 2           # killed with its process, then the rest


def test_a_deadline_cuts_the_batch_and_says_so(fake_solver):
    runs = D.run_batch("fake", fake_solver, [2] * 4, timeout=600.0,
                       deadline=time.monotonic() + 10.0)
    assert runs[0].answers == EXPECT and not runs[0].budget
    for r in runs[1:]:
        assert r.budget and r.error == D.BUDGET_SPENT and "unsat" not in r.answers
    assert D.verdict(EXPECT, {"fake": runs[2]})[0] == "unknown"


def test_a_solver_that_cannot_start_is_an_error_for_every_script(tmp_path, monkeypatch):
    script = tmp_path / "broken.py"
    script.write_text("import sys; print('error: solver fake is not installed'); sys.exit(2)\n")
    monkeypatch.setattr(D, "SOLVE", script)
    runs = D.run_batch("z3", LEMMAS[:3], [2] * 3, timeout=60.0)
    assert all("not installed" in r.error and "unsat" not in r.answers for r in runs)


def test_the_solve_script_marks_each_file_and_keeps_going_after_a_broken_one(tmp_path):
    bad = tmp_path / "missing.smt2"
    out = subprocess.run([sys.executable, str(D.SOLVE), "z3", str(LEMMAS[0]), str(bad),
                          str(LEMMAS[1])], capture_output=True, text=True, timeout=300).stdout
    lines = [ln for ln in out.splitlines() if not ln.startswith("version")]
    assert lines[:4] == ["file: 0", "answer: sat", "answer: unsat", "done: 0"]
    assert lines[4] == "file: 1" and lines[5].startswith("error: FileNotFoundError")
    assert lines[6:] == ["done: 1", "file: 2", "answer: sat", "answer: unsat", "done: 2"]


def test_a_stop_kills_the_solver_and_marks_what_it_had_not_answered(fake_solver):
    import threading
    stop = threading.Event()
    threading.Timer(3.0, stop.set).start()      # while the fake solver hangs on s1
    runs = D.run_batch("fake", fake_solver, [2] * 4, timeout=600.0, stop=stop)
    assert runs[0].answers == EXPECT and not runs[0].error
    for r in runs[1:]:
        assert r.error == D.STOPPED and "unsat" not in r.answers
    assert D.verdict(EXPECT, {"fake": runs[1]})[0] == "unknown"


def test_a_stop_set_before_the_start_runs_nothing(fake_solver, count_processes):
    import threading
    stop = threading.Event()
    stop.set()
    runs = D.discharge(fake_solver, [EXPECT] * 4, ["fake"], timeout=600.0, stop=stop)
    assert count_processes == []
    assert all(by["fake"].error == D.STOPPED for by in runs)
