"""What every command shares: the start-up, loading a spec, its warnings, JSON output."""
from __future__ import annotations

import gc
import sys

#: whether the console script paused the collector (a library caller of ``main`` never does)
_PAUSED: list[bool] = []


def pause_collector() -> None:
    """Pause the cyclic garbage collector for the start-up (the console script does).

    The imports and the spec's parse and grounding make objects by the ten thousand
    and free almost nothing cyclic, yet the collector walked them about 60 times, some
    7 % of ``parse``.  :func:`end_start_up` turns it back on."""
    if gc.isenabled():
        gc.disable()
        _PAUSED.append(True)


def end_start_up() -> None:
    """The start-up is over (the spec is loaded, or the command loads none): freeze what
    it made (``gc.freeze``: no later collection walks the modules and the spec again) and
    turn the collector back on, if :func:`pause_collector` paused it."""
    if _PAUSED:
        _PAUSED.clear()
        gc.freeze()
        gc.enable()


def load(args, *, ends_start_up: bool = True):
    """The command's spec, loaded; the end of the start-up either way, unless the
    command ends it itself (``plan``, once its backend is loaded too)."""
    ok = False
    try:
        from ..lang.load import load_spec
        spec = load_spec(args.spec)
        ok = True
        return spec
    finally:
        if ends_start_up or not ok:
            end_start_up()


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
    import json   # only with --json: not on every command's start
    # one write: json.dump hands the stream thousands of small chunks (a plan of 34
    # steps: 6,000), each through the command's safe standard output
    sys.stdout.write(json.dumps(data, indent=2) + "\n")


__all__ = ["pause_collector", "end_start_up", "load", "warn", "refuse_vacuous", "print_json"]
