"""Progress on stderr: deepening (the current K), the mission graph (pairs done out
of pairs) and audits (claims) are shown with the elapsed time when stderr is a
terminal (here a pseudo-terminal), and nothing is shown when it is not one or
with --quiet."""
import os
import pty
import select
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
CERTS = ROOT / "certificates"
sys.path.insert(0, str(ROOT / "tests" / "certify"))
from bundle_cases import WAREHOUSE_H2  # noqa: E402  (one definition, tests/certify)
RUN = [sys.executable, "-m", "rimmp_fm.cli.entry"]


def _run(args, tty: bool) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``rimmp-check ARGS``, stderr on a pseudo-terminal
    if ``tty`` (stdout is a pipe either way)."""
    env = dict(os.environ, TERM="xterm", COLUMNS="120")
    env.pop("NO_COLOR", None)
    if not tty:
        r = subprocess.run(RUN + args, capture_output=True, text=True, env=env, cwd=ROOT)
        return r.returncode, r.stdout, r.stderr
    master, slave = pty.openpty()
    p = subprocess.Popen(RUN + args, stdout=subprocess.PIPE, stderr=slave, env=env, cwd=ROOT)
    os.close(slave)
    err = b""
    while True:
        ready, _, _ = select.select([master], [], [], 0.1)
        if ready:
            try:
                chunk = os.read(master, 65536)
            except OSError:       # the child closed the terminal
                break
            if not chunk:
                break
            err += chunk
        elif p.poll() is not None:
            break
    out = p.stdout.read().decode()
    p.wait()
    os.close(master)
    return p.returncode, out, err.decode(errors="replace")


# the warehouse mission over computed moves, short horizon: unrealizable (exit 1)
CASES = [
    (["plan", str(SPECS / "zigzag.rimmp")], 0, "deepening  K = "),
    (["audit", str(CERTS / "zigzag"), "--no-solvers"], 0, "audit"),
    (["synth", "{warehouse}", "--jobs", "1"], 1, "mission graph"),
]


def _args(args, tmp_path):
    spec = tmp_path / "warehouse_h2.rimmp"
    spec.write_text(WAREHOUSE_H2)
    return [a.format(warehouse=spec) for a in args]


@pytest.mark.parametrize("args, code, shown", CASES, ids=["plan", "audit", "synth"])
def test_a_terminal_shows_progress_with_the_elapsed_time(args, code, shown, tmp_path):
    got, out, err = _run(_args(args, tmp_path), tty=True)
    assert got == code, (out, err)
    assert shown in err and "0:00:" in err, err


@pytest.mark.parametrize("args, code, shown", CASES, ids=["plan", "audit", "synth"])
def test_no_terminal_or_quiet_shows_nothing(args, code, shown, tmp_path):
    got, out, err = _run(_args(args, tmp_path), tty=False)
    assert got == code and shown not in err and "0:00:" not in err, err
    got, out, err = _run(_args(args, tmp_path) + ["--quiet"], tty=True)
    assert got == code and shown not in err and "0:00:" not in err, err
