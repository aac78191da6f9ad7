"""Bundle file formats: plan JSON with states, reproducible JSON text, sha256.

A plan file is :meth:`rimmp_fm.tmp.PlanResult.to_json` without wall-clock
fields, plus the ``states`` (K+1 valuations of px, py and the task variables)
that :func:`rimmp_fm.tmp.check.check_plan` re-checks.  Rationals are strings
(``"3/10"``), booleans and integers are JSON ones, enumeration values strings;
:func:`decode_states` turns them back using the types the re-loaded spec
declares (never what the file claims).
"""
from __future__ import annotations

import hashlib
import json
from fractions import Fraction
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Mapping

from ..lang.model import PX, PY
from ..logic.types import BoolType, EnumType, IntType
from ..tmp.result import strip_timings


def _value(v) -> Any:
    if isinstance(v, bool) or isinstance(v, str) or v is None:
        return v
    if isinstance(v, int):
        return v
    return str(Fraction(v))


def encode_states(states) -> list[dict]:
    return [{k: _value(x) for k, x in s.items()} for s in states]


def plan_json(res, spec_file: str | None = "spec.rimmp") -> dict:
    """The signed plan record of a PlanResult: its JSON, the states, no timings."""
    d = strip_timings(res.to_json())
    d["task"] = res.task
    if res.problem is not None:
        d["problem"] = res.problem
    d["shortest"] = bool(res.shortest)
    d["k_max"] = res.k_max
    d["states"] = encode_states(res.states)
    for b in d.get("blame") or ():
        b["file"] = spec_file
    return d


def _decode(ty, x):
    if isinstance(ty, (BoolType, EnumType)) or isinstance(x, bool):
        return x
    if isinstance(x, (int, str)):
        try:
            q = Fraction(x)
        except (ValueError, ZeroDivisionError):
            return x
        return int(q) if isinstance(ty, IntType) and q.denominator == 1 else q
    return x


def decode_states(states, types: Mapping[str, Any]) -> list[dict]:
    """States from JSON with the spec's ``types`` (px, py are rationals)."""
    real = object()
    out = []
    for s in states:
        out.append({k: _decode(real if k in (PX, PY) else types.get(k, real), x)
                    for k, x in dict(s).items()})
    return out


def bundle_plan_types(spec, task_name: str) -> dict:
    """The variable types of a task of the (re-loaded) spec, for :func:`decode_states`."""
    return spec.task(task_name).var_types()


def plan_from_json(d: Mapping, types: Mapping[str, Any]) -> SimpleNamespace:
    """A plan object for check_plan: actions, waypoints, tunnels (JSON), states."""
    points = [tuple(Fraction(c) for c in w) for w in d.get("waypoints") or []]
    return SimpleNamespace(actions=list(d.get("actions") or []), waypoints=points,
                           tunnels=list(d.get("tunnels") or []),
                           states=decode_states(d.get("states") or [], types),
                           task=d.get("task"))


# ------------------------------------------------------------ JSON text
def dumps(obj, indent: int = 0) -> str:
    """Reproducible, compact-but-readable JSON: a value whose one-line form fits
    in :data:`WIDTH` characters stays on one line, larger containers get one
    item per line."""
    flat = json.dumps(obj, ensure_ascii=False)
    if len(flat) + indent <= WIDTH or not isinstance(obj, (dict, list, tuple)) or not obj:
        return flat
    pad, inner = " " * indent, " " * (indent + 1)
    if isinstance(obj, dict):
        items = [f"{inner}{json.dumps(str(k), ensure_ascii=False)}: {dumps(x, indent + 1)}"
                 for k, x in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    return "[\n" + ",\n".join(inner + dumps(x, indent + 1) for x in obj) + "\n" + pad + "]"


WIDTH = 96


def write_json(path: Path, obj) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(dumps(obj) + "\n", encoding="utf-8")


def read_json(path: Path):
    return json.loads(path.read_text(encoding="utf-8"))


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


__all__ = ["plan_json", "plan_from_json", "bundle_plan_types", "encode_states", "decode_states",
           "strip_timings",
           "dumps", "write_json", "read_json", "sha256"]
