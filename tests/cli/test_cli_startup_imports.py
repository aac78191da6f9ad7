"""Start-up: ``--help``, ``--version`` and ``parse`` import only what they use.

Each case runs in a fresh interpreter and reports ``sys.modules`` after the command;
the set of rimmp_fm modules ``--help`` imports is pinned, so a new eager import of
the arena, the loader, Lark or a solver is a failing test, not a slower start."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import rimmp_fm

ROOT = Path(__file__).resolve().parents[2]

#: what printing the usage needs: the command line, the error and status types, the
#: cancellation flag and the two registries whose names the options list
HELP_MODULES = {
    "rimmp_fm", "rimmp_fm._lazy", "rimmp_fm._version", "rimmp_fm.cancel", "rimmp_fm.errors",
    "rimmp_fm.status", "rimmp_fm.cli", "rimmp_fm.cli.audit", "rimmp_fm.cli.bench",
    "rimmp_fm.cli.check", "rimmp_fm.cli.commands", "rimmp_fm.cli.common",
    "rimmp_fm.cli.interrupt", "rimmp_fm.cli.main", "rimmp_fm.cli.options",
    "rimmp_fm.cli.output", "rimmp_fm.cli.parse", "rimmp_fm.cli.plan", "rimmp_fm.cli.report",
    "rimmp_fm.cli.simulate",
    "rimmp_fm.cli.streams", "rimmp_fm.cli.synth", "rimmp_fm.cli.version",
    "rimmp_fm.mission", "rimmp_fm.mission.games", "rimmp_fm.mission.games.base",
    "rimmp_fm.solvers", "rimmp_fm.solvers.base", "rimmp_fm.solvers.registry",
}
HEAVY = ("lark", "z3", "cvc5", "pysmt", "spot", "tulip", "yices", "numpy", "matplotlib",
         "dask", "rich")

PROBE = """
import contextlib, io, json, sys
from rimmp_fm.cli.main import main
out = io.StringIO()
with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
    try:
        code = main(ARGV)
    except SystemExit as e:
        code = e.code
json.dump({"code": code, "out": out.getvalue(), "modules": sorted(sys.modules)}, sys.stdout)
"""


def _run(argv: list[str]) -> dict:
    r = subprocess.run([sys.executable, "-c", PROBE.replace("ARGV", repr(argv))],
                       capture_output=True, text=True, cwd=ROOT, check=True)
    return json.loads(r.stdout)


def _ours(mods) -> set[str]:
    return {m for m in mods if m == "rimmp_fm" or m.startswith("rimmp_fm.")}


def _heavy(mods) -> set[str]:
    return {m for m in mods if m.split(".")[0] in HEAVY}


def test_help_imports_exactly_the_command_line_and_the_registries():
    got = _run(["--help"])
    assert got["code"] == 0 and "COMMAND" in got["out"]
    assert _ours(got["modules"]) == HELP_MODULES
    assert not _heavy(got["modules"])


def test_version_names_the_tool_and_every_solver_without_importing_them():
    got = _run(["--version"])
    assert got["code"] == 0
    lines = got["out"].splitlines()
    assert lines[0].startswith(f"rimmp-fm {rimmp_fm.__version__} ")
    assert [ln.split()[0] for ln in lines[1:]] == ["z3", "cvc5", "yices", "spot", "tulip"]
    assert all(len(ln.split()) >= 3 for ln in lines[1:])
    assert _ours(got["modules"]) == HELP_MODULES and not _heavy(got["modules"])


def test_parse_loads_the_spec_but_no_solver_planner_or_game():
    got = _run(["parse", str(ROOT / "specs/zigzag.rimmp")])
    assert got["code"] == 0 and "spec zigzag" in got["out"]
    ours = _ours(got["modules"])
    assert "rimmp_fm.lang.load" in ours
    # of the core only the vacuity rule (which parse applies) and what it evaluates with
    vacuity = {"rimmp_fm.check", "rimmp_fm.check.vacuity", "rimmp_fm.check.moves",
               "rimmp_fm.check.spot_text"}
    assert "rimmp_fm.check.vacuity" in ours
    assert not {m for m in ours - vacuity
                if m.split(".")[1:2] in (["tmp"], ["certify"], ["check"], ["motion"])
                or m.startswith(("rimmp_fm.mission.synth", "rimmp_fm.mission.arena",
                                 "rimmp_fm.logic.bmc"))}
    assert _heavy(got["modules"]) == {m for m in got["modules"] if m.split(".")[0] == "lark"}


def test_synth_of_a_game_with_given_moves_imports_no_smt_solver():
    """Only a z3 session imports z3 (and then leaves Ctrl-C to the command line): a
    mission whose moves are given solves no SMT query."""
    got = _run(["synth", str(ROOT / "rimmp_fm/bench/games/lilydemo01.rimmp")])
    assert got["code"] in (0, 1), got["out"]
    assert "mission graph" in got["out"]
    assert not {m for m in got["modules"] if m.split(".")[0] in ("z3", "cvc5", "yices", "pysmt")}


#: a SYNTCOMP game translated to a mission (given moves; no workspace, robot or task)
GAME = ROOT / "rimmp_fm/bench/games/lilydemo01.rimmp"
#: what a game never needs: the geometry, the planner and its encoder, motion, bundles
NOT_FOR_GAMES = ("rimmp_fm.geometry", "rimmp_fm.tmp", "rimmp_fm.motion", "rimmp_fm.certify",
                 "rimmp_fm.logic.bmc", "rimmp_fm.logic.encode", "rimmp_fm.logic.groups",
                 "rimmp_fm.mission.planners", "rimmp_fm.mission.parallel")


@pytest.mark.parametrize("command", ["parse", "synth"])
def test_a_game_without_motion_imports_no_smt_solver_geometry_or_planner(command):
    """``parse`` and ``synth`` of a motion-free mission load Lark (and ``synth`` Spot), and
    none of pySMT, z3, cvc5, yices, numpy, the geometry, ITMP or the motion layer: the
    games benchmark times exactly this start-up against Spot's own synthesis."""
    got = _run([command, str(GAME)])
    assert got["code"] in (0, 1), got["out"]
    assert ("mission graph" if command == "synth" else "spec lilydemo01") in got["out"]
    heavy = {m.split(".")[0] for m in _heavy(got["modules"])}
    assert heavy == ({"lark", "spot"} if command == "synth" else {"lark"})
    assert not {m for m in _ours(got["modules"]) if m.startswith(NOT_FOR_GAMES)}


def test_a_library_caller_keeps_z3s_own_ctrl_c_handling():
    """Only the command line takes the signals; a z3 session made through the Python API
    leaves z3's default (its Ctrl-C handler) alone."""
    probe = ("import z3\n"
             "from rimmp_fm import plan\n"
             "plan(open('specs/zigzag.rimmp').read(), k_max=0)\n"
             "print(z3.get_param('ctrl_c'))\n")
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split()[-1] == "true"


def test_audit_without_solvers_imports_no_solver():
    """z3 is imported only by a command that makes a z3 session."""
    got = _run(["audit", str(ROOT / "certificates/zigzag"), "--no-solvers", "--quiet"])
    assert got["code"] == 0, got["out"]
    assert not {m for m in got["modules"] if m.split(".")[0] in ("z3", "cvc5", "yices")}


def test_a_command_that_solves_keeps_z3_from_catching_ctrl_c():
    probe = PROBE.replace("json.dump(", "import z3\nassert z3.get_param('ctrl_c') == 'false'\njson.dump(")
    argv = ["plan", str(ROOT / "specs/zigzag.rimmp"), "--kmax", "0", "--json"]
    r = subprocess.run([sys.executable, "-c", probe.replace("ARGV", repr(argv))],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["code"] == 1   # no plan with K <= 0: it did solve


def test_plan_moves_its_start_up_out_of_the_collectors_sight_before_deepening():
    """The modules and the spec are frozen (gc.freeze) before the deepening; the plan is
    the same as without (the collector never decides an answer)."""
    probe = PROBE.replace("json.dump(", "import gc\nfrozen = gc.get_freeze_count()\njson.dump(")
    probe = probe.replace('"code": code,', '"code": code, "frozen": frozen,')
    argv = ["plan", str(ROOT / "specs/zigzag.rimmp"), "--json"]
    r = subprocess.run([sys.executable, "-c", probe.replace("ARGV", repr(argv))],
                       capture_output=True, text=True, cwd=ROOT, check=True)
    got = json.loads(r.stdout)
    assert got["code"] == 0 and got["frozen"] > 10_000
    from rimmp_fm.tmp.itmp import plan
    want = plan(str(ROOT / "specs/zigzag.rimmp"))
    assert json.loads(got["out"])["waypoints"] == [[str(x), str(y)] for x, y in want.waypoints]


ENTRY_PROBE = """
import gc, json, sys
import rimmp_fm.cli.audit as audit, rimmp_fm.cli.parse as parse, rimmp_fm.tmp.itmp as itmp
seen = []
deepening = []
_plan = itmp.plan
itmp.plan = lambda *a, **k: deepening.append(gc.isenabled()) or _plan(*a, **k)
for mod in (audit, parse):
    def wrapped(args, _run=mod.run):
        seen.append(gc.isenabled())      # the command's own work, before and after loading
        try:
            return _run(args)
        finally:
            seen.append(gc.isenabled())
    mod.run = wrapped
sys.argv = ["rimmp-check"] + ARGV
from rimmp_fm.cli import entry
code = entry.run()
print(json.dumps({"code": code, "seen": seen + deepening, "enabled": gc.isenabled(),
                  "frozen": gc.get_freeze_count()}))
"""


@pytest.mark.parametrize("argv, code, seen", [
    (["parse", "specs/zigzag.rimmp"], 0, [False, True]),
    (["parse", "tests/no-such-spec.rimmp"], 2, [False, True]),
    (["audit", "certificates/zigzag", "--no-solvers", "--quiet"], 0, [True, True]),
    (["audit", "certificates/zigzag", "--spec", "specs/zigzag.rimmp", "--no-solvers",
      "--quiet"], 0, [True, True]),
    (["plan", "specs/zigzag.rimmp", "--kmax", "0", "--json"], 1, [True]),  # after the backend
])
def test_the_console_script_pauses_the_collector_only_until_the_spec_is_loaded(argv, code, seen):
    """The start-up runs without the cyclic collector; it is on again (and the start-up
    frozen) once the spec is loaded, also when loading fails, from the start of a
    command that loads no spec, and in ``plan`` once its backend is loaded, before the
    deepening."""
    r = subprocess.run([sys.executable, "-c", ENTRY_PROBE.replace("ARGV", repr(argv))],
                       capture_output=True, text=True, cwd=ROOT, check=True)
    got = json.loads(r.stdout.splitlines()[-1])
    assert got["code"] == code
    assert got["seen"] == seen and got["enabled"] and got["frozen"] > 10_000
