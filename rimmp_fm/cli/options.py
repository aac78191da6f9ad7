"""The one place where user-facing options are validated (argparse ``type=``).

Every validator raises :class:`argparse.ArgumentTypeError`, so a bad value
is a usage error (exit 2) that names the option, before any work is done.
Output paths are checked for writability here too (:func:`output_file`),
so a synthesis of minutes never ends in "cannot write".  The choices of
``--backend`` and ``--game`` come from the registries
(:mod:`rimmp_fm.solvers.registry`, :mod:`rimmp_fm.mission.games`): a
registered backend is usable from the command line.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys

from ..errors import RimmpError
from ..status import ExitCode

#: every subcommand's --help ends with its exit codes (README "Commands")
EXIT_CODES = {
    "check": "0 every claim holds, 1 some does not hold, 3 some answer is unknown",
    "parse": "0 the spec is well-formed",
    "plan": "0 a plan, 1 no plan within --kmax, 3 unknown (a solver gave no answer, "
            "or --backend smtlib, which writes scripts and does not solve)",
    "synth": "0 realizable, 1 unrealizable, 3 unknown",
    "simulate": "0 safe and every waypoint reached, 1 a violation or not reached, 3 unknown",
    "bench": "0 the tables were printed",
    "audit": "0 every claim certified or confirmed, 1 some check failed, 2 the bundle is "
             "malformed, 3 not fully checked (a claim not re-checked: --no-solvers, or the "
             "solver budget ran out)",
}
EXIT_CODES["report"] = ("those of audit (the page is written in every case): "
                        + EXIT_CODES["audit"])
COMMON_CODES = ("2 bad input (spec error, bad option, unwritable output), "
                "70 an internal error (a bug: please report it), "
                "130 interrupted (Ctrl-C), 143 terminated (SIGTERM)")


def epilog(command: str) -> str:
    return f"exit codes: {EXIT_CODES[command]}; {COMMON_CODES}."


class Parser(argparse.ArgumentParser):
    """Usage errors exit 2 like every bad input, with the usage line first."""

    def error(self, message):
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(ExitCode.USAGE)


def _number(text: str, kind):
    try:
        v = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{text!r} is not {'an integer' if kind is int else 'a number'}") from None
    return v


def positive_float(text: str) -> float:
    """A finite number > 0 (seconds, steps)."""
    v = _number(text, float)
    if not math.isfinite(v) or v <= 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be a finite number > 0")
    return v


def nonneg_int(text: str) -> int:
    """An integer >= 0."""
    v = _number(text.strip(), int) if len(text) <= 20 else None
    if v is None or v < 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be an integer >= 0")
    return v


def positive_int(text: str) -> int:
    """An integer >= 1."""
    v = _number(text.strip(), int) if len(text) <= 20 else None
    if v is None or v < 1:
        raise argparse.ArgumentTypeError(f"{text!r} must be an integer >= 1")
    return v


JOBS_DEFAULT = "auto"
JOBS_HELP = ("worker processes: N >= 1, or auto (one per CPU); never more than the "
             "calls waiting to run (default auto)")


def jobs(text: str) -> int | str:
    """``--jobs``: ``auto`` or an integer >= 1."""
    if text.strip().lower() == "auto":
        return "auto"
    try:
        return positive_int(text)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"{text!r} must be an integer >= 1 or 'auto'") from None


def job_list(text: str) -> list[int]:
    """``bench --jobs``: comma-separated worker counts >= 1."""
    out = []
    for part in text.split(","):
        try:
            out.append(positive_int(part))
        except argparse.ArgumentTypeError:
            raise argparse.ArgumentTypeError(
                f"{text!r} must be comma-separated worker counts >= 1, e.g. 1,2") from None
    return out


def resolve_jobs(value: int | str | None) -> int:
    """The one normalisation of ``--jobs``: ``auto`` (or None) -> the CPU count."""
    if value is None or value == "auto":
        return max(1, os.cpu_count() or 1)
    return int(value)


#: compiled on first use (re's cache), only when --scheduler is given
_ADDR = (r"^(?:(?P<scheme>tcp|tls|ws|wss|ucx)://)?"
         r"(?P<host>\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9][A-Za-z0-9.\-]*)"
         r":(?P<port>\d{1,5})$")


def scheduler_address(text: str) -> str:
    """``[tcp://]HOST:PORT`` (also tls://, ws://, wss://, ucx://)."""
    m = re.match(_ADDR, text.strip())
    if m is None or not 1 <= int(m.group("port")) <= 65535:
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a scheduler address; expected HOST:PORT or tcp://HOST:PORT "
            "(e.g. 127.0.0.1:8786)")
    return text.strip() if m.group("scheme") else f"tcp://{text.strip()}"


def output_file(*suffixes: str):
    """A ``type=`` for an output file: its directory exists and is writable; with
    ``suffixes``, its extension must be one of them."""
    def check(text: str) -> str:
        from .output import check_output_file
        try:
            check_output_file(text, tuple(suffixes))
        except RimmpError as e:
            raise argparse.ArgumentTypeError(str(e)) from None
        return text
    check.__name__ = "output file"
    return check


def output_dir(text: str) -> str:
    """A directory that is created if missing (``--smt2``): not an existing file, and
    its nearest existing ancestor is writable."""
    from .output import _probe
    p = os.path.abspath(text)
    if os.path.exists(p) and not os.path.isdir(p):
        raise argparse.ArgumentTypeError(f"{text} exists and is not a directory")
    probe = p
    while not os.path.isdir(probe):
        probe = os.path.dirname(probe)
    try:
        _probe(probe, text)
    except RimmpError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    return text


def backend_names() -> tuple[str, ...]:
    from ..solvers.registry import backend_names as names
    return tuple(names())


def game_names() -> tuple[str, ...]:
    from ..mission.games import game_names as names
    return tuple(names())


def add_backend(p, help: str = "SMT backend (default z3)") -> None:
    p.add_argument("--backend", default="z3", choices=backend_names(), help=help)


def add_game(p) -> None:
    names = game_names()
    p.add_argument("--game", default="spot", choices=names,
                   help="game backend: spot (any LTL) or tulip (GR(1)) (default spot)")


def add_jobs(p) -> None:
    p.add_argument("--jobs", type=jobs, default=JOBS_DEFAULT, metavar="N", help=JOBS_HELP)


def add_audit_options(p: argparse.ArgumentParser) -> None:
    """The options of an audit, shared by ``audit`` and ``report`` (which runs one)."""
    add_jobs(p)
    p.add_argument("--timeout", type=positive_float, default=60.0, metavar="S",
                   help="seconds per lemma and solver (default 60)")
    p.add_argument("--no-lemmas", action="store_true",
                   help="skip re-running the lemmas on the solvers")
    p.add_argument("--no-solvers", action="store_true",
                   help="run no solver: no lemma re-runs, and unsat claims without an unsat "
                        "certificate are reported as "
                        "not re-checked (exit 3: not fully checked)")
    p.add_argument("--solver-budget", type=positive_float, default=None, metavar="S",
                   help="seconds (wall clock) all solver runs of the audit may take together "
                        "(default: the audit's limit, 15); claims not re-run in time are "
                        "reported as not re-checked (exit 3)")
    p.add_argument("--spec", metavar="FILE", default=None,
                   help="your own copy of the spec: the audit fails unless the bundle's "
                        "copy is the same text (line endings and a byte-order mark aside)")


def add_spec(p) -> None:
    p.add_argument("spec", metavar="SPEC", help="the spec file (.rimmp)")


__all__ = ["Parser", "epilog", "positive_float", "nonneg_int", "positive_int", "jobs",
           "job_list", "resolve_jobs", "scheduler_address", "output_file", "output_dir",
           "add_backend", "add_game", "add_jobs", "add_spec", "EXIT_CODES"]


def backend_decides(name: str) -> bool:
    """Whether backend ``name`` answers sat/unsat (``smtlib`` only writes scripts)."""
    from ..solvers.registry import backend_info
    return backend_info(name).capabilities.decides


def refuse_non_deciding(args, what: str) -> int | None:
    """Exit 3 with a message if ``--backend`` cannot answer: never claim an answer."""
    if backend_decides(args.backend):
        return None
    print(f"rimmp-check: backend {args.backend} writes SMT-LIB scripts and does not solve, so "
          f"{what} has no answer (unknown); write the scripts with "
          f"'rimmp-check plan SPEC --backend {args.backend} --smt2 DIR'", file=sys.stderr)
    return int(ExitCode.UNKNOWN)
