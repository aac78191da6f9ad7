"""What every command shares: loading a spec, its warnings, JSON output."""
from __future__ import annotations

import json
import sys


def load(args):
    from ..lang.load import load_spec
    return load_spec(args.spec)


def warn(spec, quiet: bool = False) -> None:
    if quiet:
        return
    for w in spec.warnings:
        where = f"{spec.file or '<string>'}:{w.pos.line}:{w.pos.column}" if w.pos else spec.file
        print(f"{where}: warning: {w.message}", file=sys.stderr)


def refuse_vacuous(spec, quiet: bool = False) -> None:
    """The core's vacuity rule (:mod:`rimmp_fm.check.vacuity`): a vacuous mission is a
    spec error (``FILE:LINE:COL``, exit 2); a stuck environment is a warning, and a
    mission too large to check is a note that says so."""
    from ..check.vacuity import refuse
    from ..errors import SpecError
    try:
        found = refuse(spec.mission)
    except SpecError as e:
        raise e.located(spec.file, spec.text) from None
    if quiet:
        return
    for f in found:
        where = f"{spec.file or '<string>'}:{f.pos.line}:{f.pos.column}" if f.pos else spec.file
        print(f"{where}: {f.severity}: {f.message}", file=sys.stderr)


def print_json(data) -> None:
    json.dump(data, sys.stdout, indent=2)
    sys.stdout.write("\n")


__all__ = ["load", "warn", "refuse_vacuous", "print_json"]
