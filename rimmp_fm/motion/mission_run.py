"""Playing a mission strategy (seed Sec. V) for the simulation.

Play follows the strategy's outcome graph: at an environment node the
environment picks one of its moves with the seeded generator, at a system
node the strategy's one successor is taken.  One *mission step* is an
environment move followed by the system's answer; a computed system move
comes with its plan (the arena's witness), which the robot then drives.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import RimmpError


@dataclass(frozen=True)
class MissionStep:
    index: int
    env_move: str
    sys_move: str
    state: dict          # the mission state after the system's move
    plan: dict | None    # the plan record of a computed move with actions, else None

    def to_json(self) -> dict:
        return {"step": self.index, "env": self.env_move, "sys": self.sys_move,
                "state": self.state,
                "actions": list(self.plan["actions"]) if self.plan else []}


def play(synthesis, steps: int, rng: np.random.Generator) -> tuple[dict, list[MissionStep]]:
    """The initial state and ``steps`` mission steps of the strategy of ``synthesis``."""
    g = synthesis.strategy
    if g is None:
        raise RimmpError(f"the mission is {synthesis.status}: there is no strategy to simulate")
    arena = synthesis.arena
    out_json = g.to_json(arena)
    plans = g.plans(arena)
    by_id = {n["id"]: n for n in out_json["nodes"]}
    succ = g.successors()
    cur = int(g.initial[int(rng.integers(len(g.initial)))]) if len(g.initial) > 1 else g.initial[0]
    first = by_id[cur]["state"]
    result: list[MissionStep] = []
    for k in range(steps):
        env_move = "-"
        if by_id[cur]["turn"] == "env":
            moves = succ[cur]
            if not moves:
                break                      # the environment is stuck: the system wins
            nxt, env_move = moves[int(rng.integers(len(moves)))]
            cur = nxt
        moves = succ[cur]
        if not moves:
            break                          # cannot happen in a winning strategy
        nxt, sys_move = moves[0]
        plan = plans.get(f"{cur}->{nxt}")
        result.append(MissionStep(k, env_move, sys_move, by_id[nxt]["state"],
                                  plan if plan and plan.get("actions") else None))
        cur = nxt
    return first, result
