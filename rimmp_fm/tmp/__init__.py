"""Task language → LTL_K (seed Eq. (2), (3)), ITMP (seed Alg. 2) and the
independent plan checker.

The names load lazily (PEP 562): importing :mod:`.result` alone (as the
certificate writer and the audit do) must not load ITMP and its encoder.
"""
from __future__ import annotations

from .._lazy import lazy_names

_LAZY = {"plan": ".itmp", "PlanCheckError": ".itmp", "PlanResult": ".result",
         "HorizonResult": ".result", "check_plan": "..check.plan",
         "CheckResult": "..check.plan", "Failure": "..check.plan"}

__all__ = ["plan", "PlanResult", "HorizonResult", "PlanCheckError", "check_plan",
           "CheckResult", "Failure"]


__getattr__ = lazy_names(__name__, _LAZY, globals())
