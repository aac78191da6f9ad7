"""Fault injection: the real CLI in subprocesses, given bad options, signals, read-only
and full file systems, unreachable schedulers, closed pipes.

Every case asserts the exit code, a message without a traceback, that a
bundle that was there before is byte-identical afterwards, and that no
process is left behind.  Signals are sent at seeded random points.
"""
from __future__ import annotations

import os
import random
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

import rimmp_fm

import faults
from faults import SPECS, digest, leftovers, message_lines

RELAY = SPECS / "relay.rimmp"          # the quickest spec with a full bundle (a few s)
ZIGZAG = SPECS / "zigzag.rimmp"
WAREHOUSE = SPECS / "warehouse.rimmp"  # the whole pipeline runs for seconds (lemmas included)


@pytest.fixture(scope="module")
def relay_bundle(tmp_path_factory):
    out = tmp_path_factory.mktemp("made") / "B"
    r = faults.run(RELAY, "--out", out, "--quiet", "--jobs", "1")
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture
def bundle(relay_bundle, tmp_path):
    """A fresh copy of a valid bundle, and its digest."""
    b = tmp_path / "B"
    shutil.copytree(relay_bundle, b)
    return b, digest(b)


def _no_traceback(r_or_err):
    err = r_or_err if isinstance(r_or_err, str) else r_or_err.stderr
    assert "Traceback" not in err and "internal error" not in err, err
    return err


# ---------------------------------------------------------------- lost data

@pytest.mark.parametrize("bad", [("--timeout", "0"), ("--kmax", "-1"), ("--jobs", "0"),
                                 ("--backend", "nosuch")])
def test_a_usage_error_leaves_the_bundle_byte_identical(bundle, bad):
    b, before = bundle
    r = faults.run(RELAY, "--out", b, *bad)
    assert r.returncode == 2
    err = _no_traceback(r)
    assert f"argument {bad[0]}" in message_lines(err)[-1]
    assert digest(b) == before and leftovers(b.parent) == []


def test_a_spec_error_leaves_the_bundle_byte_identical(bundle, tmp_path):
    b, before = bundle
    bad = tmp_path / "bad.rimmp"
    bad.write_text("spec broken\nworkspace box(0, 0, 1)\n")
    r = faults.run(bad, "--out", b)
    assert r.returncode == 2 and "bad.rimmp:2:" in _no_traceback(r)
    assert digest(b) == before


def test_a_directory_that_is_no_bundle_is_refused_before_any_work(tmp_path):
    d = tmp_path / "mine"
    d.mkdir()
    (d / "notes.txt").write_text("keep me")
    r = faults.run(RELAY, "--out", d)
    assert r.returncode == 2 and "refusing to overwrite" in _no_traceback(r)
    assert digest(d) == {"notes.txt": faults.digest(d)["notes.txt"]} and leftovers(tmp_path) == []


def test_a_rerun_replaces_the_bundle_whole(bundle):
    b, before = bundle
    r = faults.run(RELAY, "--out", b, "--quiet", "--jobs", "1")
    assert r.returncode == 0, r.stderr
    after = digest(b)
    signed = {k for k in before if k != "timings.json"}  # timings are wall-clock, unsigned
    assert {k: after[k] for k in signed} == {k: before[k] for k in signed}
    assert leftovers(b.parent) == []


def test_a_second_run_into_the_same_out_is_refused(bundle):
    b, before = bundle
    first = faults.start(WAREHOUSE, "--out", b, "--quiet", "--jobs", "1")
    try:
        assert faults.wait_for(lambda: (b.parent / ".B.lock").exists() or
                               first.poll() is not None)
        r = faults.run(WAREHOUSE, "--out", b)
        assert r.returncode == 2 and "another rimmp-check run" in _no_traceback(r)
    finally:
        rc, _, err, orphans = faults.interrupt(first, signal.SIGTERM)
    assert rc == 143 and orphans == []
    assert digest(b) == before and leftovers(b.parent) == []


# ---------------------------------------------------------------- interrupts

def _started(proc, kids: int = 0):
    """Wait until the command runs (its signal guard is up) and has ``kids`` children."""
    def ready():
        if proc.poll() is not None:
            return True
        return faults.guarded(proc.pid) and len(faults.descendants(proc.pid)) >= kids
    assert faults.wait_for(ready)


@pytest.mark.parametrize("case", range(4))
def test_an_interrupt_at_a_random_point_keeps_the_bundle_and_leaves_no_process(bundle, case):
    rng = random.Random(1000 + case)
    b, before = bundle
    sig = (signal.SIGINT, signal.SIGTERM)[case % 2]
    proc = faults.start(RELAY, "--out", b, "--quiet", "--jobs", "2",
                        start_new_session=True)
    _started(proc)
    faults.wait_for(lambda: proc.poll() is not None, timeout=rng.uniform(0.5, 2.5))
    rc, out, err, orphans = faults.interrupt(proc, sig, group=sig == signal.SIGINT)
    assert orphans == []
    assert leftovers(b.parent) == []
    if rc == 0:  # it won the race: then the new bundle is whole
        assert (b / "manifest.json").is_file()
        return
    assert rc == 128 + sig, err
    lines = message_lines(_no_traceback(err))
    assert len(lines) == 1 and f"interrupted by {signal.Signals(sig).name}" in lines[0]
    assert out == ""   # no answer is printed
    if "written in full" in lines[0]:   # the signal came after the atomic swap
        assert (b / "manifest.json").is_file() and rimmp_fm.audit(b, use_solvers=False).ok
    else:
        assert "left unchanged" in lines[0] and digest(b) == before


@pytest.fixture(scope="module")
def slow_mission(tmp_path_factory):
    """A mission whose synthesis takes tens of seconds (the warehouse with 4 objects:
    801 states, 6,264 pairs sent), so that an interrupt after a few seconds lands
    while it runs: specs/warehouse.rimmp's `synth` is done in about a second now."""
    from rimmp_fm.bench.families import warehouse
    p = tmp_path_factory.mktemp("slow") / "warehouse4.rimmp"
    p.write_text(warehouse(4).text)
    return p


def test_sigint_reaches_synth_through_z3_and_no_answer_is_printed(slow_mission):
    # z3 used to catch SIGINT itself and answer "unknown", so synth went on to "realizable"
    rng = random.Random(7)
    proc = faults.start("synth", slow_mission, "--jobs", "1", "--quiet")
    _started(proc)
    faults.wait_for(lambda: proc.poll() is not None, timeout=rng.uniform(1.0, 3.0))
    rc, out, err, orphans = faults.interrupt(proc, signal.SIGINT)
    assert rc == 130 and "realizable" not in out and orphans == []
    assert len(message_lines(_no_traceback(err))) == 1


@pytest.mark.parametrize("sig,group", [(signal.SIGINT, True), (signal.SIGTERM, False)])
def test_synth_with_workers_stops_them_without_tracebacks_or_orphans(sig, group, slow_mission):
    proc = faults.start("synth", slow_mission, "--jobs", "2", "--quiet",
                        start_new_session=True)
    _started(proc, kids=2)
    assert proc.poll() is None, "synth ended before its workers started"
    rc, out, err, orphans = faults.interrupt(proc, sig, group=group)
    assert rc == 128 + sig and orphans == [] and out == ""
    assert len(message_lines(_no_traceback(err))) == 1


def test_jobs_never_start_more_workers_than_calls_waiting():
    from rimmp_fm.mission.parallel import ProcessRunner
    with ProcessRunner(_Spec(), _echo, 1000) as runner:
        recs = runner.run([({"a": 1}, {"a": 2}), ({"a": 2}, {"a": 3})], lambda rec: None)
        assert runner.size == 2 and [r["status"] for r in recs] == ["sat", "sat"]
        runner.run([({"a": i}, {"a": i + 1}) for i in range(3)], lambda rec: None)
        assert runner.size == 3


class _Spec:
    text = "spec s\n"
    file = None


class _Plan:
    status = "sat"
    actions = ()

    def to_json(self):
        return {"status": "sat", "actions": []}


def _echo(spec, source, target):
    return _Plan()


# ---------------------------------------------------------------- bad values

@pytest.mark.parametrize("argv,option", [
    (["bench", ZIGZAG, "--repeat", "0"], "--repeat"),
    (["bench", ZIGZAG, "--repeat", "-1"], "--repeat"),
    (["bench", ZIGZAG, "--jobs", "abc"], "--jobs"),
    (["simulate", ZIGZAG, "--dt", "nan"], "--dt"),
    (["simulate", ZIGZAG, "--obstacles", "3", "--seed", "-1"], "--seed"),
    (["synth", WAREHOUSE, "--jobs", "-1"], "--jobs"),
    (["plan", ZIGZAG, "--kmax", "-1"], "--kmax"),
    (["synth", WAREHOUSE, "--scheduler", "not an address"], "--scheduler"),
    (["synth", WAREHOUSE, "--dot", "/"], "--dot"),
    (["synth", WAREHOUSE, "--dot", "/missing/x.dot"], "--dot"),
    (["synth", WAREHOUSE, "--hoa", "/proc/x.hoa"], "--hoa"),
    (["simulate", ZIGZAG, "--plot", "x.xyz"], "--plot"),
    (["simulate", ZIGZAG, "--plot", "/tmp"], "--plot"),
])
def test_bad_option_values_are_usage_errors_found_before_any_work(argv, option):
    r = faults.run(*argv)
    assert r.returncode == 2 and r.stdout == ""
    assert f"argument {option}:" in message_lines(_no_traceback(r))[-1]


def test_an_unreachable_scheduler_is_exit_2():
    import socket
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    r = faults.run("synth", WAREHOUSE, "--scheduler", f"127.0.0.1:{port}", timeout=60)
    assert r.returncode == 2 and "cannot reach the dask scheduler" in _no_traceback(r)


def test_a_number_of_5000_digits_is_a_positioned_error(tmp_path):
    f = tmp_path / "big.rimmp"
    f.write_text(ZIGZAG.read_text().replace("horizon 20", "horizon 2" + "0" * 5000))
    r = faults.run("parse", f)
    assert r.returncode == 2
    first = message_lines(_no_traceback(r))[0]
    assert first.startswith(f"{f}:") and "number literal too long (5001 digits" in first


@pytest.mark.parametrize("old,new,needle", [
    ("0.25", "\uff10.25", "non-ASCII digit"),
    ("spec zigzag", "spec w\u00e4nd", "names are ASCII"),
])
def test_non_ascii_digits_and_letters_are_named(tmp_path, old, new, needle):
    f = tmp_path / "u.rimmp"
    f.write_text(ZIGZAG.read_text().replace(old, new, 1), encoding="utf-8")
    r = faults.run("parse", f)
    assert r.returncode == 2 and needle in _no_traceback(r)


def test_control_characters_are_escaped_in_the_excerpt(tmp_path):
    f = tmp_path / "esc.rimmp"
    f.write_text(ZIGZAG.read_text().replace("spec zigzag", "spec zigzag \x1b[2J", 1))
    r = faults.run("parse", f)
    assert r.returncode == 2 and "\x1b" not in r.stderr and "\\x1b[2J" in r.stderr


def test_cr_only_line_endings_parse(tmp_path):
    f = tmp_path / "cr.rimmp"
    f.write_bytes(ZIGZAG.read_bytes().replace(b"\n", b"\r"))
    r = faults.run("parse", f)
    assert r.returncode == 0 and "spec zigzag" in r.stdout


# ---------------------------------------------------------------- streams

def test_standard_output_on_a_full_device_is_exit_2():
    with open("/dev/full", "w") as full:
        r = subprocess.run([*faults.CLI, "parse", str(ZIGZAG)], stdout=full,
                           stderr=subprocess.PIPE, text=True, cwd=faults.ROOT, timeout=120)
    assert r.returncode == 2
    assert message_lines(_no_traceback(r.stderr)) == [
        "rimmp-check: error: cannot write to standard output: no space left on the device"]


@pytest.mark.parametrize("spec,code", [(ZIGZAG, 0)])
def test_a_closed_pipe_ends_quietly_with_the_real_status(spec, code):
    rfd, wfd = os.pipe()
    os.close(rfd)  # the reader is gone before the first line (like `| head -0`)
    try:
        r = subprocess.run([*faults.CLI, "plan", str(spec)], stdout=wfd,
                           stderr=subprocess.PIPE, text=True, cwd=faults.ROOT, timeout=240)
    finally:
        os.close(wfd)
    assert r.returncode == code
    assert "Broken" not in _no_traceback(r.stderr)


def test_an_ascii_terminal_gets_ascii_output():
    r = faults.run("plan", ZIGZAG, env={"PYTHONIOENCODING": "ascii"})
    assert r.returncode == 0, r.stderr
    assert r.stdout.isascii() and "K <= 20" in r.stdout


# ---------------------------------------------------------------- file systems

def _fill_with(bundle_dir):
    def fill(root: Path):
        shutil.copytree(bundle_dir, root / "B")
    return fill


def test_a_full_disk_leaves_the_bundle_and_no_half_bundle(relay_bundle):
    # room for the old bundle and a quarter more, not for a second one next to it
    # (tmpfs counts whole pages: a file takes at least 4 KiB)
    pages = sum(-(-p.stat().st_size // 4096) for p in Path(relay_bundle).rglob("*") if p.is_file())
    dirs = sum(1 for p in Path(relay_bundle).rglob("*") if p.is_dir()) + 1
    need = 4 * (pages + dirs)
    with faults.tmpfs(f"{need + need // 4}k") as root:
        if root is None:
            pytest.skip("cannot mount a tmpfs here (not root?)")
        shutil.copytree(relay_bundle, root / "B")
        before = digest(root / "B")
        r = faults.run(RELAY, "--out", root / "B", "--quiet", "--jobs", "1")
        assert r.returncode == 2
        line = message_lines(_no_traceback(r))[-1]
        assert "no space left" in line and str(root / "B") in line
        assert digest(root / "B") == before and leftovers(root) == []


def _readonly(relay_bundle):
    """A context manager: a read-only directory holding a bundle B (a read-only
    tmpfs; where mounting is not allowed, writes are made to fail with EROFS)."""
    import contextlib

    @contextlib.contextmanager
    def cm(tmp_path):
        with faults.tmpfs("2m", readonly_after=_fill_with(relay_bundle)) as root:
            if root is not None:
                yield root, faults.run
                return
        root = tmp_path / "ro"
        shutil.copytree(relay_bundle, root / "B")
        yield root, lambda *a, **k: faults.run_erofs(root, *a, **k)
    return cm


@pytest.mark.parametrize("argv", [
    lambda ro: [RELAY, "--out", ro / "B"],
    lambda ro: [RELAY, "--out", ro / "new"],
    lambda ro: ["plan", ZIGZAG, "--smt2", ro / "q"],
    lambda ro: ["simulate", ZIGZAG, "--csv", ro / "t.csv"],
    lambda ro: ["simulate", ZIGZAG, "--plot", ro / "t.png"],
    lambda ro: ["synth", WAREHOUSE, "--dot", ro / "g.dot"],
    lambda ro: ["bench", ZIGZAG, "--csv", ro / "b.csv"],
])
def test_a_read_only_file_system_is_exit_2_naming_the_path(relay_bundle, tmp_path, argv):
    with _readonly(relay_bundle)(tmp_path) as (ro, run):
        before = digest(ro / "B")
        args = argv(ro)
        r = run(*args)
        assert r.returncode == 2, r.stderr
        line = message_lines(_no_traceback(r))[-1]
        assert "read-only file system" in line and str(ro) in line
        assert digest(ro / "B") == before and sorted(os.listdir(ro)) == ["B"]


# ---------------------------------------------------------------- backends, help

def test_smtlib_writes_the_queries_and_claims_no_answer(tmp_path):
    r = faults.run("plan", ZIGZAG, "--backend", "smtlib", "--kmax", "2", "--smt2", tmp_path / "q")
    assert r.returncode == 3, r.stderr
    assert "does not solve" in _no_traceback(r) and list((tmp_path / "q").glob("*.smt2"))
    r = faults.run("synth", WAREHOUSE, "--backend", "smtlib")
    assert r.returncode == 3 and "no answer (unknown)" in r.stderr and r.stdout == ""
    r = faults.run("plan", ZIGZAG, "--backend", "smtlib")
    assert r.returncode == 2 and "--smt2 DIR" in r.stderr


def test_every_option_has_help_and_every_command_lists_its_exit_codes():
    import argparse
    from rimmp_fm.cli.main import build_parser
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    for name, p in sub.choices.items():
        for a in p._actions:
            assert a.help and a.help != argparse.SUPPRESS, (name, a.dest)
        text = " ".join(p.format_help().split())
        assert "exit codes:" in text and text.endswith("143 terminated (SIGTERM)."), name
    r = faults.run("check", "--help")
    assert r.returncode == 0 and "130 interrupted" in r.stdout


# ---------------------------------------------------------------- dask

def test_a_call_lost_with_two_dask_workers_is_unknown_not_an_answer():
    from distributed.scheduler import KilledWorker

    from rimmp_fm.errors import restore_pickling
    from rimmp_fm.mission.parallel import DaskRunner
    restore_pickling()  # importing distributed made our exceptions unpicklable (tblib)

    class Lost:
        def result(self):
            raise KilledWorker("run_pair-1", None, 1)
    rec = DaskRunner._result(Lost())
    assert rec["status"] == "unknown" and "died" in rec["plan"]["reason"]


def _free_port() -> int:
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _one_object_warehouse(tmp_path) -> Path:
    """The warehouse with one object: 8 ITMP calls instead of 108 (seconds, not a minute)."""
    import re
    s = WAREHOUSE.read_text().replace("set objects = {o1, o2}", "set objects = {o1}")
    s = s.replace("init loc[o1] = away & loc[o2] = away & !busy", "init loc[o1] = away & !busy")
    s = re.sub(r"\n\s*& G \(loc\[o2\] in \{W1, W2\} -> F loc\[o2\] in \{W3, W4\}\)", "", s)
    assert "o2" not in s
    f = tmp_path / "small.rimmp"
    f.write_text(s)
    return f


def test_a_killed_dask_worker_is_retried_and_the_answer_stands(tmp_path):
    import psutil
    spec = _one_object_warehouse(tmp_path)
    # scheduler and workers run this interpreter, so they import this rimmp_fm
    scheduler_cmd = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    worker_cmd = [sys.executable, "-m", "distributed.cli.dask_worker"]
    port = _free_port()
    addr = f"127.0.0.1:{port}"
    env = dict(os.environ, DASK_DISTRIBUTED__WORKER__DAEMON="False")
    sched = subprocess.Popen([*scheduler_cmd, "--host", "127.0.0.1", "--port", str(port),
                              "--no-dashboard"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=env, start_new_session=True)
    workers = subprocess.Popen([*worker_cmd, f"tcp://{addr}", "--nworkers", "2",
                                "--nthreads", "1", "--no-dashboard"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
                               start_new_session=True)
    try:
        def worker_processes():  # the nannies' worker processes (spawned)
            out = []
            for p in faults.descendants(workers.pid):
                try:
                    if "spawn_main" in " ".join(p.cmdline()):
                        out.append(p)
                except psutil.Error:
                    pass
            return out
        assert faults.wait_for(lambda: len(worker_processes()) >= 2, timeout=120)
        from dask.distributed import Client

        from rimmp_fm.errors import restore_pickling
        restore_pickling()  # importing distributed made our exceptions unpicklable (tblib)
        with Client(addr, timeout="30s") as c:  # both workers registered, not just started
            c.wait_for_workers(2, timeout=60)
        proc = faults.start("synth", spec, "--scheduler", addr, "--quiet")
        _started(proc)
        faults.wait_for(lambda: proc.poll() is not None, timeout=1.5)
        worker_processes()[0].send_signal(signal.SIGKILL)  # its nanny starts a new one
        out, err = proc.communicate(timeout=600)
        assert "Traceback" not in err
        assert proc.returncode in (0, 3), err
        if proc.returncode == 0:
            assert "realizable" in out
    finally:
        for p in (workers, sched):
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        for p in (workers, sched):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
