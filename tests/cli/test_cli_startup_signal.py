"""A Ctrl-C (or SIGTERM) while ``rimmp-check`` is still importing: one line, 130/143, no traceback."""
import signal
import subprocess
import sys
from pathlib import Path

import pytest

SPEC = Path(__file__).resolve().parents[2] / "specs" / "relay.rimmp"

# the signal arrives exactly while the console script imports the command line
# (a meta-path hook sends it when `rimmp_fm.cli.main` starts to load)
SCRIPT = """
import os, signal, sys
class Hook:
    def find_spec(self, name, path=None, target=None):
        if name == "rimmp_fm.cli.main":
            sys.meta_path.remove(self)
            os.kill(os.getpid(), {sig})
        return None
sys.meta_path.insert(0, Hook())
from rimmp_fm.cli.entry import run
sys.argv = ["rimmp-check", "parse", {spec!r}]
sys.exit(run())
"""


@pytest.mark.parametrize("sig,code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_during_start_up_is_one_line_and_its_exit_code(sig, code):
    r = subprocess.run([sys.executable, "-c", SCRIPT.format(sig=int(sig), spec=str(SPEC))],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == code, r.stderr
    assert "Traceback" not in r.stderr and "KeyboardInterrupt" not in r.stderr
    assert f"interrupted by {signal.Signals(sig).name}" in r.stderr
    assert r.stdout == ""   # no answer was given


def test_the_console_script_is_the_signal_recording_entry_point():
    import tomllib
    meta = tomllib.loads((SPEC.parents[1] / "pyproject.toml").read_text())
    assert meta["project"]["scripts"]["rimmp-check"] == "rimmp_fm.cli.entry:run"


def test_without_a_signal_the_entry_point_runs_the_command(capsys, monkeypatch):
    from rimmp_fm.cli import entry
    old = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    monkeypatch.setattr(sys, "argv", ["rimmp-check", "parse", str(SPEC)])
    try:
        assert entry.run() == 0
        # the command is over: the interpreter's teardown must not die of a late Ctrl-C
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    assert "relay" in capsys.readouterr().out
