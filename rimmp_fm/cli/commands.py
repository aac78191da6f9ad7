"""The sub-commands of ``rimmp-check``: one module each, with ``register(sub)`` and ``run(args)``."""
from __future__ import annotations

from . import audit, bench, check, parse, plan, report, simulate, synth

MODULES = {"check": check, "parse": parse, "plan": plan, "synth": synth, "bench": bench,
           "simulate": simulate, "audit": audit, "report": report}
NAMES = tuple(MODULES)
#: the commands whose run() loads a SPEC through common.load, which ends the start-up
#: (the others, and bench --suite, end it before they run: cli.main._guarded)
LOADS_SPEC = frozenset({"check", "parse", "plan", "synth", "simulate", "bench"})


def register(sub) -> None:
    for name in ("parse", "check", "audit", "report", "bench", "plan", "synth", "simulate"):
        MODULES[name].register(sub)
