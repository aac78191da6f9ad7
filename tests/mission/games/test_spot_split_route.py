"""The split route of the Spot backend (spot_game.split_objective): a mission
objective translated piece by piece and recombined by products has the same
language as Spot's translation of the whole formula, and is what the backend
falls back to when the whole formula exceeds Spot's 32 acceptance sets."""
import pytest

from rimmp_fm.mission.games import spot_game as sg

spot = pytest.importorskip("spot")

FORMULAS = [
    "X X ((G (p0 | !p1 | !p2) & G (p0 | !p2 | !p3)) -> G (p0 | ((p1 -> X X p4) & !(p4 & p5))))",
    "(G F (!p0 & (p1 -> X X p2))) <-> (G F (!p0 & p3))",
    "((p1 U (p2 & X (p3 & F p4))) <-> G F p5)",
    "X ((F G p1 | G F p2) & !(G F p3 & F G !p3)) & (p4 -> X !p5)",
    "G (p0 | (F p1 & G F p2))",
]


@pytest.mark.parametrize("text", FORMULAS)
def test_the_split_automaton_has_the_language_of_the_formula(text):
    f = spot.formula(text)
    tree = sg.split_objective(spot, f)
    assert sg._leaves(tree) > 1
    split = sg._split_automaton(spot, tree)
    assert spot.is_deterministic(split) and spot.is_complete(split)
    assert spot.are_equivalent(split, spot.translate(f))
    parity = spot.acd_transform(split, True)
    assert spot.is_deterministic(parity) and spot.are_equivalent(parity, spot.translate(f))


def test_a_piece_that_is_not_split_is_one_leaf():
    assert sg.split_objective(spot, spot.formula("p1 U (p2 R p3)"))[0] == "leaf"


def test_the_split_route_is_taken_when_every_whole_translation_exceeds_the_sets(monkeypatch):
    """With the whole-formula routes made to fail as Spot does at its limit, the
    backend still builds the parity automaton, through the pieces."""
    from rimmp_fm.lang.formula import parse_formula
    f = parse_formula("G (a -> F b) & G F c & (F G d -> G F e)",
                      {"a": "bool", "b": "bool", "c": "bool", "d": "bool", "e": "bool"})

    def over_the_limit(spot_, text):
        def boom():
            raise RuntimeError("Too many acceptance sets used.  The limit is 32.")
        yield boom
    monkeypatch.setattr(sg, "_translations", over_the_limit)
    aut, table = sg.parity_automaton(f)
    from rimmp_fm.mission.games.ltl import to_spot
    assert spot.are_equivalent(aut, spot.translate(to_spot(f, table)))
