"""Spot's own LTL synthesis of a TLSF formula: the yardstick of the game benchmarks.

The pipeline of Spot's ``ltlsynt`` from Python, on the *untranslated* formula
(the ``# tlsf (Spot syntax):`` header of a game file, :mod:`.tlsf`):
``ltl_to_game`` (Spot's own translation to a split parity game, with its default
``synthesis_info``), ``solve_game``, and for a realizable formula
``solved_game_to_mealy`` and ``ltlsynt --verify``'s check: the Mealy machine
(unsplit, every run accepting) has no run in the automaton of the negated formula.

The file needs nothing but Spot and the standard library, so that it can also run
as a script, the whole peer process (``python ltlsynt.py FORMULA OUTPUT...``
prints ``realizable`` or ``unrealizable``): whole processes are compared with it.
"""
from __future__ import annotations

import sys


class VerifyError(AssertionError):
    """Spot's Mealy machine violates the formula (``ltlsynt --verify`` fails)."""


def spot_synthesis(formula: str, outputs: list[str]) -> bool:
    """Realizability of ``formula`` with the system owning ``outputs`` (Mealy
    semantics, as ltlsynt), the strategy built and verified when realizable."""
    import spot
    f = spot.formula(formula)
    info = spot.synthesis_info()
    game = spot.ltl_to_game(f, list(outputs), info)
    if not spot.solve_game(game):
        return False
    mealy = spot.solved_game_to_mealy(game, info)
    if spot.is_split_mealy(mealy):
        mealy = spot.unsplit_mealy(mealy)
    bad = spot.translate(spot.formula.Not(f), dict=mealy.get_dict())
    if mealy.intersects(bad):
        raise VerifyError(f"Spot's Mealy machine violates {formula}")
    return True


if __name__ == "__main__":   # python ltlsynt.py FORMULA OUTPUT...
    print("realizable" if spot_synthesis(sys.argv[1], sys.argv[2:]) else "unrealizable")
