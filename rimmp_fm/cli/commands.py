"""The sub-commands of ``rimmp-check``: one module each, with ``register(sub)`` and ``run(args)``."""
from __future__ import annotations

from . import audit, bench, check, parse, plan, report, simulate, synth

MODULES = {"check": check, "parse": parse, "plan": plan, "synth": synth, "bench": bench,
           "simulate": simulate, "audit": audit, "report": report}
NAMES = tuple(MODULES)


def register(sub) -> None:
    for name in ("parse", "check", "audit", "report", "bench", "plan", "synth", "simulate"):
        MODULES[name].register(sub)
