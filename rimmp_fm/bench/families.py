"""Generated, seeded benchmark families: spec text from a size (and a seed).

Every generator is a pure function of its arguments, so a suite is
reproducible bit for bit.  Each instance is an :class:`Instance`: a name,
the family, its size, the spec text and what to run on it (``"plan"`` for
an ITMP problem, ``"mission"`` for a mission over a task, ``"game"`` for an
abstract game).
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path

ROBOT = """robot R1 controllable {
  radius 0.25
  accel -1.0 .. 0.5
  speed 0 .. 1
  delay 0.1
  start (1, 1, 0)
}
"""


@dataclass(frozen=True)
class Instance:
    family: str
    size: int
    name: str
    text: str
    kind: str            # "plan" | "mission" | "game"
    file: str | None = None


def zigzag(n: int) -> Instance:
    """A corridor of ``n`` walls, alternately from the floor and the ceiling."""
    w = 4 * n + 4
    lines = [f"spec zigzag{n}", f"workspace box(0, 0, {w}, 10)"]
    for i in range(n):
        x = 3 + 4 * i
        lines.append(f"obstacle w{i + 1} box({x}, 0, {x + 1}, 7)" if i % 2 == 0 else
                     f"obstacle w{i + 1} box({x}, 3, {x + 1}, 10)")
    lines += [f"region exit box({w - 2}, 8, {w - 0.5}, 9.5)", ROBOT,
              "task go for R1 {\n  action move { }\n}",
              f"problem reach for R1 using go {{\n  goal inside(exit)\n  horizon {3 * n + 10}\n"
              "  require G (px' - px <= 4 & px - px' <= 4 & py' - py <= 6 & py - py' <= 6)\n}"]
    return Instance("zigzag", n, f"zigzag{n}", "\n".join(lines) + "\n", "plan")


def random_world(m: int, seed: int = 1) -> Instance:
    """``m`` random triangles and boxes in a 30 x 30 workspace (seeded), start to goal."""
    rng = random.Random(seed * 1000 + m)
    lines = [f"spec random{m}s{seed}", "workspace box(0, 0, 30, 30)"]
    k = 0
    while k < m:
        x, y = rng.randint(3, 25), rng.randint(3, 25)
        if x < 6 and y < 6 or x > 24 and y > 24:   # keep start and goal free
            continue
        k += 1
        if rng.random() < 0.5:
            lines.append(f"obstacle o{k} box({x}, {y}, {x + rng.randint(1, 3)}, "
                         f"{y + rng.randint(1, 3)})")
        else:
            a, b = rng.randint(1, 3), rng.randint(1, 3)
            lines.append(f"obstacle o{k} polygon[({x}, {y}), ({x + a}, {y}), ({x}, {y + b})]")
    lines += ["region target box(27, 27, 29, 29)", ROBOT,
              "task go for R1 {\n  action move { }\n}",
              "problem reach for R1 using go {\n  goal inside(target)\n  horizon 12\n"
              "  require G (px' - px <= 6 & px - px' <= 6 & py' - py <= 6 & py - py' <= 6)\n}"]
    return Instance("random", m, f"random{m}s{seed}", "\n".join(lines) + "\n", "plan")


def lane_world(m: int, seed: int = 1) -> Instance:
    """``m`` random boxes and triangles (seeded) around a staircase lane that keeps a
    plan with K = 4 possible: start → right → up → right → up into the target.

    An obstacle is kept only if, for every leg of the lane, one of its sides has
    both ends of the leg well outside (the robot's radius plus 0.35 m): the
    tunnel of that leg can then use that side, so a plan exists whatever the
    density (a plain :func:`random_world` of this size has none within K <= 12).
    The spec declares one environment robot, which ``simulate`` turns into a
    moving obstacle on a random path (in a dense world it finds little room).
    """
    rng = random.Random(seed * 7919 + m)
    S = max(30, round((5 * m) ** 0.5))
    x1, y1 = rng.randint(S // 4, S // 2), rng.randint(S // 4, 3 * S // 4)
    x2 = rng.randint(S // 2 + 2, S - 8)
    lane = [(1, 1), (x1, 1), (x1, y1), (x2, y1), (x2, S - 2)]
    lines = [f"spec lane{m}s{seed}", f"workspace box(0, 0, {S}, {S})"]

    def separated(poly) -> bool:
        n = len(poly)
        sides = [(poly[i], poly[(i + 1) % n]) for i in range(n)]
        for p, q in zip(lane, lane[1:]):
            if not any(all(((b[0] - a[0]) * (e[1] - a[1]) - (b[1] - a[1]) * (e[0] - a[0]))
                           <= -0.6 * ((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5
                           for e in (p, q)) for a, b in sides):   # right of a ccw side
                return False
        return True
    k = 0
    while k < m:
        x, y = rng.randint(1, S - 4), rng.randint(1, S - 4)
        a, b = rng.randint(1, 3), rng.randint(1, 3)
        box = rng.random() < 0.5
        poly = ([(x, y), (x + a, y), (x + a, y + b), (x, y + b)] if box
                else [(x, y), (x + a, y), (x, y + b)])
        if not separated(poly):
            continue
        k += 1
        lines.append(f"obstacle o{k} box({x}, {y}, {x + a}, {y + b})" if box else
                     f"obstacle o{k} polygon[({x}, {y}), ({x + a}, {y}), ({x}, {y + b})]")
    lines += [f"region target box({x2 - 1}, {S - 3}, {x2 + 1}, {S - 1})",
              ROBOT.replace("controllable {", "controllable {\n  turn 1.5"),
              "robot B1 environment { radius 0.3  speed 0 .. 0.5 }",
              "moving_obstacles speed 0.5",
              "task go for R1 {\n  action move { }\n}",
              "problem reach for R1 using go {\n  goal inside(target)\n  horizon 12\n}"]
    return Instance("lane", m, f"lane{m}s{seed}", "\n".join(lines) + "\n", "plan")


_WAREHOUSE = """spec {name}
workspace box(0, 0, 24, 12)
obstacle rack_a  box(6, 2, 7.5, 10)
obstacle rack_b  box(12, 2, 13.5, 10)
region W1  box(3.5, 4, 5, 5.5)
region W2  box(3.5, 6.5, 5, 8)
region W3  box(21.5, 0.5, 23.5, 2.5)
region W4  box(21.5, 9.5, 23.5, 11.5)
robot R1 controllable {{
  radius 0.3
  accel -1.0 .. 0.5
  speed 0 .. 0.75
  delay 0.1
  start (1.5, 10.75, 0)
}}
set objects = {{{objects}}}
set places  = {{away, W1, W2, W3, W4, held}}
task carry for R1 {{
  var loc[o in objects] : places
  var busy : bool
  action move {{ }}
  action pick(o in objects, w in {{W1, W2}}) {{
    pre  inside(w) & loc[o] = w & !busy
    eff  loc[o]' = held & busy' & stay
  }}
  action drop(o in objects, w in {{W3, W4}}) {{
    pre  inside(w) & loc[o] = held
    eff  loc[o]' = w & !busy' & stay
  }}
}}
"""


def carry(j: int) -> Instance:
    """An ITMP problem: carry ``j`` objects from W1 to W3 (one at a time)."""
    objs = [f"o{i + 1}" for i in range(j)]
    text = _WAREHOUSE.format(name=f"carry{j}", objects=", ".join(objs))
    init = " & ".join(f"loc[{o}] = W1" for o in objs) + " & !busy"
    goal = " & ".join(f"loc[{o}] = W3" for o in objs)
    text += (f"problem move_all for R1 using carry {{\n  init {init}\n  goal {goal}\n"
             f"  horizon {8 * j + 8}\n}}\n")
    return Instance("carry", j, f"carry{j}", text, "plan")


def warehouse(j: int) -> Instance:
    """The warehouse mission of the seed paper with ``j`` objects."""
    objs = [f"o{i + 1}" for i in range(j)]
    text = _WAREHOUSE.format(name=f"warehouse{j}", objects=", ".join(objs))
    init = " & ".join(f"loc[{o}] = away" for o in objs) + " & !busy"
    guarantee = "\n        & ".join(f"G (loc[{o}] in {{W1, W2}} -> F loc[{o}] in {{W3, W4}})"
                                     for o in objs)
    text += f"""mission for R1 using carry {{
  init {init}
  horizon 12
  environment {{
    place(o in objects, w in {{W1, W2}}):
      loc[o] = away & (all p in objects: loc[p] != w) -> loc[o]' = w
    ship(o in objects, w in {{W3, W4}}):
      loc[o] = w -> loc[o]' = away
    idle: true -> true
  }}
  guarantee {guarantee}
}}
"""
    return Instance("warehouse", j, f"warehouse{j}", text, "mission")


def game(n: int) -> Instance:
    """An abstract game with ``n + 1`` states: a token climbs to n, knocked back from the top."""
    text = f"""spec relay{n}
mission {{
  var s : 0..{n}
  init s = 0
  system {{
    climb: s < {n} -> s' = s + 1
    rest:  true -> true
  }}
  environment {{
    reset: s = {n} -> s' = 0 | s' = 1
    idle:  true -> true
  }}
  guarantee G F s = {n}
}}
"""
    return Instance("game", n + 1, f"relay{n}", text, "game")


def directory(path) -> list[Instance]:
    """Every ``*.rimmp`` file of a directory (sorted), as it is."""
    from ..lang.load import load_spec
    out = []
    for f in sorted(Path(path).glob("*.rimmp")):
        spec = load_spec(f)
        kind = ("plan" if spec.problems else "game" if spec.mission and spec.mission.system
                else "mission" if spec.mission else "none")
        if kind != "none":
            out.append(Instance("file", len(f.read_text().splitlines()), f.stem,
                                f.read_text(), kind, str(f)))
    return out


FAMILIES = {"zigzag": zigzag, "random": random_world, "carry": carry,
            "warehouse": warehouse, "game": game, "lane": lane_world}

#: (family, sizes) of each suite; ``quick`` runs in about two minutes on two busy cores
SUITES = {
    "quick": [("zigzag", (4, 16, 24)), ("random", (5, 20)), ("carry", (1, 2)),
              ("warehouse", (1, 2)), ("game", (10, 100))],
    "full": [("zigzag", (4, 8, 12, 16, 24, 32)), ("random", (5, 20, 50, 100)),
             ("carry", (1, 2)), ("warehouse", (1, 2, 3)), ("game", (10, 100, 300, 1000))],
}


def suite(name: str) -> list[Instance]:
    """The instances of a named suite, or of a directory of ``.rimmp`` files."""
    if name in SUITES:
        return [FAMILIES[f](n) for f, sizes in SUITES[name] for n in sizes]
    if name == "games":   # the SYNTCOMP-derived game set (rimmp_fm/bench/tlsf.py)
        return directory(Path(__file__).parent / "games")
    if Path(name).is_dir():
        return directory(name)
    from ..errors import RimmpError
    raise RimmpError(f"unknown suite '{name}' (expected {', '.join(SUITES)}, games or a directory "
                     "of .rimmp files)")
