"""``rimmp-check``: the command line (the only layer that parses arguments or prints).

Exit codes (:class:`rimmp_fm.status.ExitCode`): 0 success, 1 the property does
not hold, 2 bad input or usage (spec errors, bad options, unwritable output),
3 a solver answered unknown or timed out, 70 an internal error (a bug), 130
interrupted by Ctrl-C, 143 terminated by SIGTERM.  Errors in user input print
``FILE:LINE:COL: error: message`` with a caret excerpt and never a traceback
(``--debug`` shows one).
"""
from __future__ import annotations

import argparse
import sys

from .. import cancel
from ..errors import RimmpError, SpecError
from ..status import ExitCode
from . import commands
from .common import end_start_up
from .common import print_json  # noqa: F401  (re-exported for callers of cli.main)
from .options import Parser
from .output import USER_ERRNOS
from .streams import Streams
from .version import VersionAction

def build_parser() -> argparse.ArgumentParser:
    p = Parser(prog="rimmp-check", description="Reactive integrated mission and motion "
               "planning: parse, plan, synthesize, certify.",
               epilog="Run 'rimmp-check COMMAND --help' for a command's options and exit codes.")
    p.add_argument("--debug", action="store_true", help="show tracebacks of internal errors")
    p.add_argument("--version", action=VersionAction)
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    commands.register(sub)
    return p


def report_error(e: Exception) -> None:
    if isinstance(e, SpecError):
        print(str(e), file=sys.stderr)
        ctx = e.context()
        if ctx:
            print(ctx, file=sys.stderr)
    else:
        print(f"rimmp-check: error: {e}", file=sys.stderr)


def _what(args) -> str:
    """What an interrupt stopped, for its one line."""
    target = getattr(args, "spec", None) or getattr(args, "dir", None) or ""
    what = f"{args.command} {target}".strip()
    bundle = getattr(args, "bundle", None)
    out = bundle.out if bundle is not None else getattr(args, "out", None)
    if bundle is not None and bundle.committed:   # the swap had happened: say so
        what += f" stopped after the new bundle {out} was written in full"
    elif out:
        what += f" stopped; {out} left unchanged"
    return what


def main(argv: list[str] | None = None, *, pending: list[int] | None = None) -> int:
    """Run ``rimmp-check ARGV``; returns the exit code.  ``pending``: the signals the
    console script (:mod:`.entry`) recorded while this module was being imported."""
    from .interrupt import install_early
    restore = install_early(pending)  # a Ctrl-C from here on is handled, not a traceback
    try:
        return _main(list(sys.argv[1:] if argv is None else argv))
    finally:
        restore()


def _main(argv: list[str]) -> int:
    # --debug may stand anywhere; `rimmp-check [options] SPEC` is `check`
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    first = next((a for a in argv if not a.startswith("-")), None)
    if first is not None and first not in commands.NAMES \
            and argv[0] not in ("-h", "--help", "--version"):
        argv.insert(0, "check")
    with Streams() as streams:
        try:  # usage errors and --help raise SystemExit (2 and 0), as argparse does
            args = build_parser().parse_args(argv)
        except KeyboardInterrupt:
            return streams.finish(ExitCode.SIGINT)
        args.debug = debug
        if args.command is None:
            build_parser().print_help(sys.stderr)
            return streams.finish(ExitCode.USAGE)
        return streams.finish(_run(args))


def _run(args) -> int:
    from .interrupt import SignalGuard, end_children, reset, say_interrupted
    cancel.reset()
    reset()
    # the signals are ours: every z3 session made from here on leaves Ctrl-C to us (no
    # z3 import here: a command that never solves, e.g. synth of a game with given
    # moves, parse or audit --no-solvers, does not pay for it)
    cancel.take_signals()
    with SignalGuard(lambda: _what(args)):
        try:
            return _guarded(args, say_interrupted)
        finally:
            if cancel.cancelled():   # no process of the run outlives it
                end_children()


def _guarded(args, say_interrupted) -> int:
    """The command, with every way it can end turned into an exit code."""
    try:
        if args.command not in commands.LOADS_SPEC or getattr(args, "spec", None) is None:
            end_start_up()      # audit, report, bench --suite: no loader to end it
        cancel.check()  # a signal while starting up: the command does not run at all
        code = args.run(args)
        cancel.check()  # whatever it computed after an interrupt is no answer
        return code
    except cancel.Interrupted as e:
        say_interrupted(e.signum, lambda: _what(args))
        return 128 + e.signum
    except KeyboardInterrupt:  # raised before the guard took over the signal
        say_interrupted(2, _what(args))
        return ExitCode.SIGINT
    except RimmpError as e:
        if cancel.cancelled():  # an error caused by the interrupt itself
            say_interrupted(cancel.cancelled(), _what(args))
            return 128 + cancel.cancelled()
        report_error(e)
        if args.debug:
            raise
        return ExitCode.USAGE
    except BrokenPipeError:  # `rimmp-check … | head`: handled by Streams; never a bug
        return ExitCode.OK
    except OSError as e:
        if cancel.cancelled():
            say_interrupted(cancel.cancelled(), _what(args))
            return 128 + cancel.cancelled()
        if args.debug:
            raise
        if e.errno in USER_ERRNOS:
            where = f"{e.filename}: " if e.filename else ""
            print(f"rimmp-check: error: {where}{e.strerror or e}", file=sys.stderr)
            return ExitCode.USAGE
        return _internal(e)
    except Exception as e:  # an internal error, not the user's: say so plainly
        if cancel.cancelled():  # e.g. a pool broken because its workers were stopped
            say_interrupted(cancel.cancelled(), _what(args))
            return 128 + cancel.cancelled()
        if args.debug:
            raise
        return _internal(e)


def _internal(e: Exception) -> int:
    print(f"rimmp-check: internal error: {type(e).__name__}: {e} (run with --debug for a "
          "traceback, and please report it)", file=sys.stderr)
    return ExitCode.INTERNAL


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
