"""The result of ITMP (seed Alg. 2): the plan ξ^K = ⟨T, Y, P⟩ and how it was found."""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..errors import SourcePos
from ..geometry import HPolytope
from ..status import SolverStatus

Point = tuple[Fraction, Fraction]


@dataclass(frozen=True)
class HorizonResult:
    """The solver's answer for one horizon K."""

    k: int
    status: SolverStatus        # sat / unsat / unknown
    seconds: float              # wall time of this K: encoding and solving
    reason: str | None = None   # why "unknown"
    solver_seconds: float = 0.0  # of which the solver's check

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", SolverStatus(self.status))


@dataclass
class PlanResult:
    """What :func:`rimmp_fm.plan` returns.

    ``status``: "sat" (a plan of ``k`` steps), "unsat" (no plan within
    ``k_max``: every K answered unsat) or "unknown" (some K answered unknown
    and none sat).  ``shortest`` is True iff every K < k was unsat.  For a plan:
    ``actions`` (one grounded action per step), ``waypoints`` (K+1 exact
    points), ``states`` (K+1 valuations of px, py and the task variables),
    ``tunnels`` (P^[k] for k = 0..K-1: the shrunk workspace cut by one outer
    half-plane per C-obstacle, Eq. (2)).  For "unsat": ``blame``, the groups of
    the union of the unsat cores of every K <= ``k_max`` with their spec
    positions (those groups alone admit no plan at any K <= ``k_max``).

    ``status`` is a :class:`~rimmp_fm.status.SolverStatus` (a ``str``: it
    compares equal to "sat" and serialises as one).  Unlike the other results
    this one is not frozen: ITMP fills it in as it deepens.
    """

    status: SolverStatus
    k: int | None
    k_max: int
    backend: str
    task: str
    problem: str | None = None
    file: str | None = None
    shortest: bool = False
    actions: list[str] = field(default_factory=list)
    waypoints: list[Point] = field(default_factory=list)
    states: list[dict[str, Any]] = field(default_factory=list)
    tunnels: list[HPolytope] = field(default_factory=list)
    horizons: list[HorizonResult] = field(default_factory=list)
    blame: list[tuple[str, SourcePos | None]] | None = None
    reason: str | None = None
    seconds: float = 0.0
    build_seconds: float = 0.0
    check: Any = None           # the independent checker's CheckResult

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "status":   # every assignment, the constructor's included
            value = SolverStatus(value)
        object.__setattr__(self, name, value)

    @property
    def ok(self) -> bool:
        return self.status == "sat"

    def blame_lines(self) -> list[str]:
        """``FILE:LINE:COL: note: …`` for every blamed group."""
        out = []
        for name, pos in self.blame or ():
            where = self.file or "<string>"
            if pos is not None:
                where += f":{pos.line}:{pos.column}"
            out.append(f"{where}: note: '{name}' is part of why no plan exists within "
                       f"K <= {self.k_max}")
        return out

    def to_json(self) -> dict:
        """The JSON form of ``rimmp-check plan --json`` (rationals as strings)."""
        d: dict[str, Any] = {
            "status": self.status, "k": self.k, "backend": self.backend,
            "actions": list(self.actions),
            "waypoints": [[str(x), str(y)] for x, y in self.waypoints],
            "tunnels": [[[str(hp.h[0]), str(hp.h[1]), str(hp.c), "<" if hp.strict else "<="]
                         for hp in t.halfplanes] for t in self.tunnels],
            "horizons": [dict({"k": h.k, "status": h.status, "seconds": round(h.seconds, 6)},
                              **({"reason": h.reason} if h.reason else {}))
                         for h in self.horizons],
        }
        if self.status == "unsat":
            d["blame"] = [{"group": n, "file": self.file, "line": p.line if p else None,
                           "column": p.column if p else None} for n, p in self.blame or ()]
        if self.reason:
            d["reason"] = self.reason
        return d


def strip_timings(data):
    """``data`` (a JSON value) without wall-clock fields (keys containing "seconds").

    What makes a plan record reproducible: the mission graph and the
    certificate bundles store plans through it.
    """
    if isinstance(data, dict):
        return {k: strip_timings(x) for k, x in data.items() if "seconds" not in k}
    if isinstance(data, list):
        return [strip_timings(x) for x in data]
    return data


__all__ = ["PlanResult", "HorizonResult", "strip_timings"]
