"""The ``rimmp-check parse`` summary of a loaded spec (as data, text or JSON)."""
from __future__ import annotations

from fractions import Fraction

from ..lang.model import Spec
from ..logic.printer import fmt_number, to_str


def _num(v: Fraction | None):
    return None if v is None else fmt_number(v)


def summary(spec: Spec) -> dict:
    """Everything ``parse`` reports, as plain JSON-able data."""
    m = spec.mission
    return {
        "spec": spec.name,
        "file": spec.file,
        "robots": [{"name": r.name, "controllable": r.controllable, "radius": _num(r.radius),
                    "start": None if r.start is None else [_num(v) for v in r.start]}
                   for r in spec.robots],
        "obstacles": [o.name for o in spec.obstacles],
        "regions": [r.name for r in spec.regions],
        "moving_obstacle_speed": _num(spec.moving_obstacle_speed),
        "sets": {k: list(v) for k, v in spec.sets.items()},
        "tasks": [{"name": t.name, "robot": t.robot,
                   "variables": {v.name: str(v.type) for v in t.variables},
                   "actions": len(t.actions), "schemas": t.schema_counts()} for t in spec.tasks],
        "problems": [{"name": p.name, "robot": p.robot, "task": p.task, "horizon": p.horizon,
                      "goal": to_str(p.goal.formula) if p.goal else None,
                      "require": len(p.require)} for p in spec.problems],
        "mission": None if m is None else {
            "robot": m.robot, "task": m.task,
            "variables": {v.name: str(v.type) for v in m.variables},
            "states": m.valuation_count(),
            "horizon": m.horizon,
            "system_moves": "computed" if m.system is None else len(m.system),
            "environment_moves": len(m.environment),
            "guarantee": to_str(m.guarantee.formula),
        },
        "warnings": [{"message": w.message,
                      "line": w.pos.line if w.pos else None,
                      "column": w.pos.column if w.pos else None} for w in spec.warnings],
    }


def summary_lines(s: dict) -> list[str]:
    """A short human-readable rendering of :func:`summary`."""
    out = [f"spec {s['spec']}  ({s['file'] or '<string>'})"]
    for r in s["robots"]:
        kind = "controllable" if r["controllable"] else "environment"
        extra = f", radius {r['radius']}" if r["radius"] else ""
        out.append(f"  robot {r['name']}: {kind}{extra}")
    out.append(f"  obstacles: {len(s['obstacles'])} ({', '.join(s['obstacles']) or '-'})")
    out.append(f"  regions: {len(s['regions'])} ({', '.join(s['regions']) or '-'})")
    for t in s["tasks"]:
        per = ", ".join(f"{k} {v}" for k, v in t["schemas"].items())
        out.append(f"  task {t['name']} for {t['robot']}: {len(t['variables'])} variables, "
                   f"{t['actions']} grounded actions ({per})")
    for p in s["problems"]:
        out.append(f"  problem {p['name']} for {p['robot']} using {p['task']}: "
                   f"horizon {p['horizon']}, goal {p['goal']}, {p['require']} require")
    m = s["mission"]
    if m:
        vars_ = ", ".join(f"{k}: {v}" for k, v in m["variables"].items())
        out.append(f"  mission{' for ' + m['robot'] + ' using ' + m['task'] if m['task'] else ''}: "
                   f"variables {vars_}; {m['states']} states; system moves {m['system_moves']}; "
                   f"{m['environment_moves']} environment moves")
        out.append(f"    guarantee {m['guarantee']}")
    return out
