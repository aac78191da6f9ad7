"""Plan records of a bundle, decoded for the plan checker with exact rationals.

Numbers go through :func:`.reader.rational` (capped, no floats); variable
values are typed by the *re-loaded spec's* declarations, never by what the
file claims.  A value that does not fit its type is passed on unchanged, so
the checker reports it as out of its domain.
"""
from __future__ import annotations

from types import SimpleNamespace
from typing import Any, Mapping

from ..lang.model import PX, PY
from ..logic.types import BoolType, EnumType, IntType
from .reader import rational

_REAL = object()


def _decode(ty: object, x: Any) -> Any:
    if isinstance(ty, (BoolType, EnumType)) or isinstance(x, bool):
        return x
    if isinstance(x, (int, str)):
        try:
            q = rational(x)
        except ValueError:
            if isinstance(x, str) and ty is _REAL:
                raise
            return x
        return int(q) if isinstance(ty, IntType) and q.denominator == 1 else q
    return x


def decode_states(states: list[Any], types: Mapping[str, Any]) -> list[dict[str, Any]]:
    """States from JSON with the spec's ``types`` (px, py are rationals)."""
    return [{k: _decode(_REAL if k in (PX, PY) else types.get(k, _REAL), x)
             for k, x in dict(s).items()} for s in states]


def _halfplane(hp: Any) -> list[Any]:
    if not isinstance(hp, list) or len(hp) != 4:
        raise ValueError(f"a tunnel half-plane is [hx, hy, c, op], not {hp!r:.60}")
    return [rational(hp[0], "hx"), rational(hp[1], "hy"), rational(hp[2], "c"), hp[3]]


def _as_list(d: Mapping[str, Any], key: str) -> list[Any]:
    v = d.get(key)
    if v is None:
        return []
    if not isinstance(v, list):
        raise ValueError(f"'{key}' must be a list")
    return v


def plan_from_json(d: Mapping[str, Any], types: Mapping[str, Any]) -> SimpleNamespace:
    """A plan object for :func:`.plan.check_plan`: actions, waypoints, tunnels, states."""
    if not isinstance(d, Mapping):
        raise ValueError("a plan record must be an object")
    points = []
    for w in _as_list(d, "waypoints"):
        if not isinstance(w, list) or len(w) != 2:
            raise ValueError(f"a waypoint is [x, y], not {w!r:.60}")
        points.append((rational(w[0], "waypoint"), rational(w[1], "waypoint")))
    tunnels = []
    for t in _as_list(d, "tunnels"):
        if not isinstance(t, list):
            raise ValueError("a tunnel is a list of half-planes")
        tunnels.append([_halfplane(hp) for hp in t])
    states = _as_list(d, "states")
    if not all(isinstance(s, dict) for s in states):
        raise ValueError("a state is an object")
    actions = _as_list(d, "actions")
    if not all(isinstance(a, str) for a in actions):
        raise ValueError("an action is a name")
    return SimpleNamespace(actions=list(actions), waypoints=points, tunnels=tunnels,
                           states=decode_states(states, types), task=d.get("task"))


__all__ = ["plan_from_json", "decode_states"]
