"""The strategy checker's integer fast paths give the answers of the exact general
path: comparisons of two ints without Fractions, and domain membership of an int
as a range test."""
from __future__ import annotations

import json
import random
from fractions import Fraction
from pathlib import Path

import rimmp_fm
from rimmp_fm.check.moves import Moves, _in_domain, holds

ROOT = Path(__file__).resolve().parents[2]


def _commands(spec):
    m = spec.mission
    return list(m.environment) + list(m.system or ())


def test_int_comparisons_agree_with_the_fraction_path_on_every_strategy_node():
    for name in ("relay", "warehouse", "tug"):
        b = ROOT / "certificates" / name
        spec = rimmp_fm.load_spec(b / "spec.rimmp")
        doc = next(json.loads(p.read_text()) for p in (b / "strategy.json",
                                                        b / "counter_strategy.json")
                   if p.is_file())
        for node in doc["nodes"]:
            s = node["state"]
            as_fraction = {k: Fraction(v) if type(v) is int else v for k, v in s.items()}
            for c in _commands(spec):
                assert holds(c.guard, s) == holds(c.guard, as_fraction), (name, c.name, s)


def test_int_comparisons_agree_on_random_values():
    spec = rimmp_fm.load_spec("spec r\nmission {\n var s : 0..9\n var t : 0..9\n init s = 0\n"
                              " system { go: s < t & s + 1 != t & 2 * s >= t - 3 -> s' = s }\n"
                              " environment { idle: true -> true }\n guarantee G F s = 0\n}\n")
    guard = spec.mission.system[0].guard
    rng = random.Random(7)
    for _ in range(500):
        s = {"s": rng.randint(-20, 20), "t": rng.randint(-20, 20)}
        assert holds(guard, s) == holds(guard, {k: Fraction(v) for k, v in s.items()})


def test_int_domain_membership_is_the_general_test():
    def general(v, dom):
        return any(type(v) is type(d) and v == d for d in dom)
    doms = [list(range(0, 5)), list(range(-3, 4)), [False, True], ["a", "b"], [7]]
    values = [-4, -3, 0, 3, 4, 5, 7, 8, True, False, "a", Fraction(2), 2.0]
    for dom in doms:
        for v in values:
            assert _in_domain(v, dom) == general(v, dom), (v, dom)
    assert Moves([]).names == []


SHARED = """spec shared
mission {
  var x : 0..3
  var y : bool
  var z : bool
  init x = 0
  system { s: y -> (x' = x + 1 | x' = 0) & (z' | !z') }
  environment { free: true -> (y' | !y') & (z' | !z')
                reads_x: x < 3 -> (y' <-> x = 1) | x' = x }
  guarantee G F x = 0
}
"""


def _brute(cmd, s, names, domains):
    """Every s2 the effect allows from s, each primed combination evaluated afresh."""
    import itertools
    primed = sorted({n.key for n in rimmp_fm.logic.ast.walk(cmd.effect)
                     if isinstance(n, (rimmp_fm.logic.ast.Var, rimmp_fm.logic.ast.Prop))
                     and n.primes})
    if holds(cmd.guard, s) is not True:
        return set()
    out = set()
    for vals in itertools.product(*(domains[n] for n in primed)):
        s2 = {**s, **dict(zip(primed, vals))}
        if holds(cmd.effect, s, s2) is True:
            out.add(tuple(sorted(s2.items())))
    return out


def test_successors_shared_between_states_that_agree_on_what_the_effect_reads():
    # the checker and the arena builder both enumerate an effect's primed values once per
    # valuation of the variables it reads unprimed; the successors must be the brute
    # force ones from every state, in any order of the states
    from rimmp_fm.mission.states import StateSpace, compile_commands
    spec = rimmp_fm.load_spec(SHARED)
    cmds = _commands(spec)
    mv = Moves(spec.mission.variables)
    space = StateSpace.of(spec.mission.variables)
    compiled = compile_commands(cmds, space)
    states = mv.all
    random.Random(3).shuffle(states)
    for s in states:
        for c, cc in zip(cmds, compiled):
            want = _brute(c, s, mv.names, mv.domains)
            got = {tuple(sorted(t.items())) for t in mv.command_successors(c, s)}
            assert got == want, (c.name, s)
            arena = {tuple(sorted(zip(space.names, t)))
                     for t in cc.successors(tuple(s[n] for n in space.names))}
            assert arena == want, (c.name, s)
