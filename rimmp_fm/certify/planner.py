"""An ITMP planner for computed system moves that keeps each plan's states.

The mission layer stores ``PlanResult.to_json()`` for every computed move, and
that JSON has no states; the audit re-checks every move's plan with
:func:`rimmp_fm.check.plan.check_plan`, which needs them.  This planner (a
``planner(spec, source, target)`` of :func:`rimmp_fm.synthesize`) returns
PlanResult-like objects whose ``to_json()`` is the bundle's plan record
(:func:`.serialize.plan_json`).  It pickles, so it runs in worker processes.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class _Planned:
    status: str
    actions: tuple[str, ...]
    k: int | None
    record: dict

    def to_json(self) -> dict:
        return self.record


@dataclass(frozen=True)
class WitnessPlanner:
    """ITMP (seed Alg. 2) through :func:`rimmp_fm.tmp.plan`, states kept."""

    backend: str = "z3"
    k_max: int | None = None
    timeout: float | None = None

    def __call__(self, spec, source: dict, target: dict) -> _Planned:
        from ..tmp import plan
        from .serialize import plan_json
        res = plan(spec, source=source, target=target, backend=self.backend, k_max=self.k_max,
                   timeout=self.timeout)
        return _Planned(res.status, tuple(res.actions), res.k, plan_json(res))


__all__ = ["WitnessPlanner"]
