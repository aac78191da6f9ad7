"""Bundle file formats: plan JSON with states, reproducible JSON text, sha256.

A plan file is :meth:`rimmp_fm.tmp.PlanResult.to_json` without wall-clock
fields, plus the ``states`` (K+1 valuations of px, py and the task variables)
that :func:`rimmp_fm.check.plan.check_plan` re-checks.  Rationals are strings
(``"3/10"``), booleans and integers are JSON ones, enumeration values strings;
the trusted core reads them back (:mod:`rimmp_fm.check.decode`) using the types
the re-loaded spec declares (never what the file claims).
"""
from __future__ import annotations

import hashlib
import json
from fractions import Fraction
from pathlib import Path
from typing import Any

from ...tmp.result import strip_timings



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


def move_plan_json(rec: dict, states, task: str, k_max: int | None) -> dict:
    """The signed plan record of a computed move from the mission graph's record (a
    PlanResult's JSON without timings, :func:`rimmp_fm.mission.planners.plan_record`)
    and its states: the same fields as :func:`plan_json` (a move has no problem)."""
    d = strip_timings(dict(rec))
    horizons = d.get("horizons") or []
    d["task"] = task
    d["shortest"] = d.get("status") == "sat" and all(h.get("status") == "unsat"
                                                      for h in horizons[:-1])
    d["k_max"] = k_max
    d["states"] = encode_states(states or [])
    return d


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


__all__ = ["plan_json", "move_plan_json", "encode_states", "strip_timings",
           "dumps", "write_json", "read_json", "sha256"]
