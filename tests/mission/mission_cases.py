"""Ground truth for the mission-game tests: small games with known answers, and a
generator of random abstract games built directly as model objects."""
from __future__ import annotations

import random
from fractions import Fraction
from pathlib import Path

from rimmp_fm.lang.model import Clause, Command, Mission, VarDecl
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import BOOL, IntType
from rimmp_fm.mission.states import StateSpace, initial_states

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"


#: a tiny spec with computed moves (two real ITMP calls): light a lamp at B, put it out at A
SHUTTLE = """spec shuttle
workspace box(0, 0, 10, 4)
region A box(0.5, 0.5, 2, 2)
region B box(8, 0.5, 9.5, 2)
robot Bot controllable {
  radius 0.2  accel -1 .. 0.5  speed 0 .. 0.5  turn 1  delay 0.1  start (1, 3, 0)
}
robot Env environment
task lamp for Bot {
  var lit : bool
  action move { }
  action light { pre inside(B) & !lit  eff lit' & stay }
  action dark  { pre inside(A) & lit   eff !lit' & stay }
}
mission for Bot using lamp {
  init !lit
  horizon 6
  environment Env { idle: true -> true }
  guarantee G F lit
}
"""

#: three lamps, interchangeable in the task (light / put out any of them, one at a
#: time), but the mission only asks for the first: the objects are symmetric for
#: ITMP, not for the game
LAMPS = """spec lamps
workspace box(0, 0, 10, 4)
region A box(0.5, 0.5, 2, 2)
region B box(8, 0.5, 9.5, 2)
robot Bot controllable {
  radius 0.2  accel -1 .. 0.5  speed 0 .. 0.5  turn 1  delay 0.1  start (1, 3, 0)
}
robot Env environment
set lamps = {l1, l2, l3}
task lamp for Bot {
  var lit[l in lamps] : bool
  var hot : bool
  action move { }
  action light(l in lamps) { pre inside(B) & !lit[l] & !hot  eff lit[l]' & hot' & stay }
  action dark(l in lamps)  { pre inside(A) & lit[l]  eff !lit[l]' & !hot' & stay }
  action cool { pre inside(A) & hot  eff !hot' & stay }
}
mission for Bot using lamp {
  init !lit[l1] & !lit[l2] & !lit[l3] & !hot
  horizon 6
  environment Env { idle: true -> true }
  guarantee G F lit[l1]
}
"""


def abstract_spec(body: str, name: str = "g") -> str:
    """Spec text of an abstract game (a mission with its own vars and system block)."""
    return f"spec {name}\nmission {{\n{body}\n}}\n"


#: (name, mission body, realizable): small games whose answer is clear by hand
_RELAY = ("var s : 0..3\ninit s = 0\n"
          "system { climb: s < 3 -> s' = s + 1\n rest: true -> true }\n")
KNOWN = [
    ("relay-gf", _RELAY + "environment { reset: s = 3 -> s' = 0 | s' = 1\n idle: true -> true }\n"
     "guarantee G F s = 3", True),
    ("tug-f", _RELAY + "environment { pull: s > 0 -> s' = s - 1\n idle: true -> true }\n"
     "guarantee F s = 3", False),
    # the environment is stuck in every state: it loses at once
    ("env-deadlock", "var b : bool\ninit !b\nsystem { go: true -> true }\n"
     "environment { never: false -> true }\nguarantee G b", True),
    # the system has no move after the environment's first one: it loses
    ("sys-deadlock", "var b : bool\ninit !b\nsystem { never: b -> true }\n"
     "environment { idle: true -> true }\nguarantee true", False),
    # every initial state must be won: from s = 3 the guarantee fails at once
    ("all-initial", "var s : 0..3\ninit s >= 2\n"
     "system { down: s > 0 -> s' = s - 1\n hold: true -> true }\n"
     "environment { idle: true -> true }\nguarantee G (s < 3)", False),
    # the system may violate the assumption itself: assume -> guarantee then holds
    ("assume-excuses", "var s : 0..2\ninit s = 0\n"
     "system { jump: true -> s' = 2\n hold: true -> true }\n"
     "environment { idle: true -> true }\nassume G s != 2\nguarantee F false", True),
    ("response", "var req : bool\nvar ack : bool\ninit !req & !ack\n"
     "system { answer: req -> ack' & !req'\n wait: true -> !ack' }\n"
     "environment { ask: true -> req'\n idle: true -> true }\nguarantee G (req -> F ack)", True),
]


# ------------------------------------------------------------ random games
def _num(v: int) -> A.Num:
    return A.Num(Fraction(v))


class RandomGame:
    """A random abstract game over 1-2 small int/bool variables."""

    def __init__(self, seed: int):
        self.rng = random.Random(seed)
        r = self.rng
        self.vars = []
        for k in range(r.choice((1, 2))):
            if r.random() < 0.6:
                self.vars.append(VarDecl(f"x{k}", IntType(0, r.choice((1, 2, 3)))))
            else:
                self.vars.append(VarDecl(f"b{k}", BOOL))

    def atom(self, primed: bool = False) -> A.Formula:
        r = self.rng
        v = r.choice(self.vars)
        p = 1 if primed else 0
        if v.type == BOOL:
            a = A.Prop(v.name, p)
            return a if r.random() < 0.5 else A.Not(a)
        hi = v.type.hi
        x = A.Var(v.name, p)
        if primed:
            choice = r.random()
            if choice < 0.5:
                return A.Cmp("=", x, _num(r.randint(0, hi)))
            return A.Cmp("=", x, (A.Add if choice < 0.75 else A.Sub)(A.Var(v.name), _num(1)))
        return A.Cmp(r.choice(("=", "!=", "<", ">=")), x, _num(r.randint(0, hi)))

    def guard(self) -> A.Formula:
        r = self.rng.random()
        if r < 0.3:
            return A.TRUE
        if r < 0.8:
            return self.atom()
        return A.And((self.atom(), self.atom()))

    def effect(self) -> A.Formula:
        r = self.rng.random()
        if r < 0.15:
            return A.TRUE
        if r < 0.65:
            return self.atom(primed=True)
        if r < 0.85:
            return A.Or((self.atom(primed=True), self.atom(primed=True)))
        return A.And((self.atom(primed=True), self.atom(primed=True)))

    def commands(self, prefix: str) -> tuple[Command, ...]:
        return tuple(Command(f"{prefix}{k}", self.guard(), self.effect())
                     for k in range(self.rng.randint(1, 3)))

    def objective(self) -> tuple[A.Formula | None, A.Formula]:
        """(assume, guarantee): GR(1) shapes and others (F G, U, X, W, negations)."""
        p, q = self.atom(), self.atom()
        shapes = [
            lambda: (None, A.Always(A.Eventually(p))),
            lambda: (None, A.Eventually(p)),
            lambda: (None, A.Always(p)),
            lambda: (None, A.Always(A.Implies(p, A.Eventually(q)))),
            lambda: (A.Always(A.Eventually(p)), A.Always(A.Eventually(q))),
            lambda: (None, A.Implies(A.Always(A.Eventually(p)), A.Always(A.Eventually(q)))),
            lambda: (A.Always(p), A.And((A.Always(A.Eventually(q)), A.Eventually(p)))),
            lambda: (None, A.And((p, A.Always(q)))),
            lambda: (None, A.Eventually(A.Always(p))),
            lambda: (None, A.Until(p, q)),
            lambda: (None, A.Implies(A.Always(A.Eventually(p)), A.Eventually(A.Always(q)))),
            lambda: (None, A.Next(p)),
            lambda: (None, A.WeakUntil(p, q)),
            lambda: (None, A.Not(A.Always(A.Eventually(p)))),
            lambda: (None, A.Always(A.Implies(p, A.Next(q)))),
            lambda: (A.Eventually(A.Always(p)), A.Always(A.Eventually(q))),
        ]
        return self.rng.choice(shapes)()

    def mission(self) -> Mission:
        assume, guarantee = self.objective()
        init = A.TRUE if self.rng.random() < 0.3 else self.atom()
        space = StateSpace.of(self.vars)
        if not initial_states(space, init):   # x < 0 and the like: no initial state
            init = A.TRUE
        return Mission(None, None, tuple(self.vars), Clause(init), None, self.commands("s"),
                       self.commands("e"), None, None if assume is None else Clause(assume),
                       Clause(guarantee))
