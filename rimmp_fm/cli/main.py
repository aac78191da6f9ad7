"""``rimmp-check``: the command line.

Exit codes (DESIGN.md "Interfaces"): 0 success, 1 the property does not hold,
2 bad input or usage, 3 a solver answered unknown or timed out.  Errors in
user input print ``FILE:LINE:COL: error: message`` with a caret excerpt and
never a traceback (``--debug`` shows one).
"""
from __future__ import annotations

import argparse
import json
import sys

from ..errors import RimmpError, SpecError
from . import commands

EXIT_OK, EXIT_FAILS, EXIT_USAGE, EXIT_UNKNOWN = 0, 1, 2, 3


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # usage errors exit 2 like every bad input
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="rimmp-check", description="Reactive integrated mission and motion planning: "
                "parse, plan, synthesize, certify.")
    p.add_argument("--debug", action="store_true", help="show tracebacks of internal errors")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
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


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    # --debug may stand anywhere; `rimmp-check [options] SPEC` is `check`
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    first = next((a for a in argv if not a.startswith("-")), None)
    if first is not None and first not in commands.NAMES and argv[0] not in ("-h", "--help"):
        argv.insert(0, "check")
    args = parser.parse_args(argv)
    args.debug = debug
    if args.command is None:
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    try:
        return args.run(args)
    except RimmpError as e:
        report_error(e)
        if args.debug:
            raise
        return EXIT_USAGE
    except BrokenPipeError:  # `rimmp-check … | head`: the reader left, not an error
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except KeyboardInterrupt:
        print("rimmp-check: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # an internal error, not the user's: say so plainly
        if args.debug:
            raise
        print(f"rimmp-check: internal error: {type(e).__name__}: {e} (run with --debug for a "
              "traceback, and please report it)", file=sys.stderr)
        return 70


def print_json(data) -> None:
    json.dump(data, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
