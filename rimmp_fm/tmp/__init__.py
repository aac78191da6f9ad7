"""Task language → LTL_K (seed Eq. (2), (3)), ITMP (seed Alg. 2) and the
independent plan checker.

The names load lazily (PEP 562): importing :mod:`.result` alone (as the
certificate writer and the audit do) must not load ITMP and its encoder.
"""
from __future__ import annotations

from importlib import import_module
from typing import Any

_LAZY = {"plan": ".itmp", "PlanCheckError": ".itmp", "PlanResult": ".result",
         "HorizonResult": ".result", "check_plan": "..check.plan",
         "CheckResult": "..check.plan", "Failure": "..check.plan"}

__all__ = ["plan", "PlanResult", "HorizonResult", "PlanCheckError", "check_plan",
           "CheckResult", "Failure"]


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(module, __name__), name)
    globals()[name] = value
    return value
