"""``synthesize`` against an independent reference solver (:mod:`reference_game`).

The reference shares no code with ``rimmp_fm.mission`` (own evaluator, own
move enumeration, own Spot printing, a parity automaton of whatever parity
kind Spot picks, own Zielonka), so agreement on hundreds of random games is
evidence that both read DESIGN.md's mission game the same way: environment
first, the initial state as the first letter, X over the alternating
sequence, deadlocks lost by the player without a move, every initial state
to be won, disjunctive effects chosen by the mover.
"""
import random

import pytest

from rimmp_fm.lang.model import Clause, Mission
from rimmp_fm.logic import ast as A
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.games.spot_game import parity_automaton

from mission_cases import KNOWN, abstract_spec
from reference_game import RandomMission, solve, solve_brute_force

SEEDS = range(420)
#: seeds whose missions once crashed the spot backend ("the parity automaton is not
#: coloured": Spot leaves some edges between SCCs without a colour)
UNCOLOURED = (4613, 4893)


def _load(body):
    from rimmp_fm import load_spec
    return load_spec(abstract_spec(body)).mission


@pytest.mark.parametrize("name,body,realizable", KNOWN, ids=[k[0] for k in KNOWN])
def test_the_reference_solver_knows_the_known_games(name, body, realizable):
    assert solve(_load(body)) is realizable


def test_the_reference_zielonka_agrees_with_brute_force_over_positional_strategies():
    tried = 0
    for seed in range(300):
        m = RandomMission(seed).mission()
        brute = solve_brute_force(m, limit=256)
        if brute is not None:
            tried += 1
            assert solve(m) is brute, seed
    assert tried >= 200


@pytest.mark.parametrize("seed", list(SEEDS) + list(UNCOLOURED))
def test_spot_agrees_with_the_reference_on_random_games(seed):
    mission = RandomMission(seed).mission()
    expected = solve(mission)
    res = synthesize(mission, game="spot")   # raises if its own check rejects the answer
    assert res.realizable is expected


def test_the_random_games_cover_both_answers_and_the_traps():
    answers = [solve(RandomMission(s).mission()) for s in SEEDS[:150]]
    assert 40 <= sum(answers) <= 110
    ms = [RandomMission(s).mission() for s in SEEDS[:150]]
    walk = lambda f: list(A.walk(f))  # noqa: E731
    assert any(isinstance(n, A.Next) for m in ms for n in walk(m.guarantee.formula))
    assert sum(m.assume is not None for m in ms) >= 30
    assert any(c.guard == A.FALSE for m in ms for c in m.system + m.environment)
    assert any(isinstance(c.effect, A.Or) for m in ms for c in m.environment)


def test_every_edge_of_the_parity_automaton_has_one_colour():
    # Spot 2.13 leaves the transient edge 0 -> 2 of this automaton uncoloured
    a, b, c = A.Prop("a"), A.Prop("b"), A.Prop("c")
    f = A.Implies(A.Eventually(A.Always(a)),
                  A.Until(A.Always(A.Eventually(A.Always(a))), A.Next(A.Implies(b, c))))
    aut, _ = parity_automaton(f)
    assert all(len(list(e.acc.sets())) == 1 for e in aut.edges())


# ------------------------------------------------------------ GR(1): TuLiP, Spot, reference
def _gr1_part(g: RandomMission, r: random.Random):
    c, p = r.random(), g.atom()
    if c < 0.15:
        return p
    if c < 0.35:
        return A.Always(p if r.random() < 0.7 else A.And((p, g.atom())))
    if c < 0.6:
        return A.Always(A.Eventually(p))
    if c < 0.8:
        return A.Eventually(p)
    return A.Always(A.Implies(p, A.Eventually(g.atom())))


def gr1_mission(seed: int) -> Mission:
    """A random game with a GR(1) mission: p, G p, G F p, F p, G (p -> F q) on both
    sides (assumptions the environment can break and ones the system can falsify)."""
    g = RandomMission(seed)
    r = g.r
    m = g.mission()
    guar = A.conj(*[_gr1_part(g, r) for _ in range(r.randint(1, 3))])
    assume = None if r.random() < 0.3 else A.conj(*[_gr1_part(g, r)
                                                   for _ in range(r.randint(1, 2))])
    if r.random() < 0.15:   # a guarantee B -> C adds B to the assumptions
        guar = A.Implies(_gr1_part(g, r), guar)
    return Mission(None, None, m.variables, m.init, None, m.system, m.environment, None,
                   None if assume is None else Clause(assume), Clause(guar))


@pytest.mark.parametrize("seed", range(110))
def test_tulip_and_spot_agree_with_the_reference_on_gr1_missions(seed):
    mission = gr1_mission(seed)
    expected = solve(mission)
    assert synthesize(mission, game="spot").realizable is expected
    assert synthesize(mission, game="tulip").realizable is expected


# ------------------------------------------------------------ computed moves (discrete planner)
_COMPUTED_HEAD = """spec c
workspace box(0, 0, 10, 4)
robot Bot controllable {
  radius 0.2  accel -1 .. 0.5  speed 0 .. 0.5  turn 1  delay 0.1  start (1, 3, 0)
}
robot Env environment
"""


def computed_spec(seed: int) -> str:
    """A random mission over a random position-free task (so the discrete planner
    is exact), with random environment commands and a random LTL guarantee."""
    r = random.Random(seed)
    vs = [(f"b{k}", None) if r.random() < 0.5 else (f"n{k}", r.choice((1, 2, 3)))
          for k in range(r.choice((1, 2)))]

    def lit(primed=False):
        n, hi = r.choice(vs)
        p = "'" if primed else ""
        if hi is None:
            return f"{n}{p}" if r.random() < 0.5 else f"!{n}{p}"
        if primed and r.random() < 0.4:
            return f"{n}' = {n} {r.choice('+-')} 1"
        return f"{n}{p} {r.choice(['=', '!=', '<', '>='])} {r.randint(0, hi)}"

    def guard():
        return r.choice(["true", "true", "false", lit(), f"{lit()} & {lit()}"])

    def eff():
        return r.choice(["true", lit(True), f"({lit(True)} | {lit(True)})",
                         f"{lit(True)} & {lit(True)}"])

    def ltl(d):
        if d == 0 or r.random() < 0.25:
            return lit()
        op = r.choice(["X", "F", "G", "GF", "FG", "U", "!", "&", "|", "->"])
        if op in ("U", "&", "|", "->"):
            return f"({ltl(d - 1)} {op} {ltl(d - 1)})"
        return f"{' '.join(op) if op in ('GF', 'FG') else op} ({ltl(d - 1)})"
    acts = [f"  action a{k} {{ pre {guard()}  eff {eff()} }}" for k in range(r.randint(1, 3))]
    decls = [f"  var {n} : {'bool' if hi is None else f'0..{hi}'}" for n, hi in vs]
    env = "\n".join(f"    e{k}: {guard()} -> {eff()}" for k in range(r.randint(1, 3)))
    assume = f"  assume G F {lit()}\n" if r.random() < 0.3 else ""
    init = f"  init {lit()}\n" if r.random() < 0.7 else ""
    return (_COMPUTED_HEAD + "task T for Bot {\n" + "\n".join(decls + acts) + "\n}\n"
            f"mission for Bot using T {{\n{init}  horizon {r.choice((1, 2, 3))}\n"
            f"  environment Env {{\n{env}\n  }}\n{assume}  guarantee {ltl(r.choice((1, 2)))}\n}}\n")


@pytest.mark.parametrize("seed", range(60))
def test_computed_moves_agree_with_the_reference(seed):
    from rimmp_fm import RimmpError, load_spec
    from rimmp_fm.mission.planners import DiscretePlanner
    spec = load_spec(computed_spec(seed))
    expected = solve(spec.mission, task=spec.task(spec.mission.task))
    if expected is None:   # init allows no state: refused
        with pytest.raises(RimmpError, match="no mission state satisfies init"):
            synthesize(spec, planner=DiscretePlanner(spec.mission.horizon))
        return
    res = synthesize(spec, planner=DiscretePlanner(spec.mission.horizon))
    assert res.realizable is expected


@pytest.mark.parametrize("seed", range(20))
def test_computed_itmp_moves_agree_with_the_reference(seed):
    """Without position literals and obstacles ITMP plans exactly what the discrete
    semantics allows, so real ITMP calls must give the reference's answer too."""
    from rimmp_fm import load_spec
    pytest.importorskip("rimmp_fm.tmp")
    spec = load_spec(computed_spec(seed))
    if spec.mission.valuation_count() > 8:   # keep the suite fast (16 states: ~10 s)
        pytest.skip("too many ITMP calls for the quick suite")
    expected = solve(spec.mission, task=spec.task(spec.mission.task))
    if expected is not None:
        assert synthesize(spec).realizable is expected
