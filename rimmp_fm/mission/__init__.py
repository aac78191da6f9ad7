"""The mission game (seed Sec. V): states, moves, mission graph, games, strategies.

Entry point: :func:`synthesize`.  Modules: :mod:`.states` (valuations and
guarded-command moves), :mod:`.relax` (the discrete relaxation that prunes
ITMP calls), :mod:`.computed` / :mod:`.parallel` (computed system moves, in
parallel), :mod:`.arena` (the mission graph), :mod:`.games` (Spot and TuLiP
backends), :mod:`.strategy` / :mod:`.export` (outcome graphs, JSON/HOA/DOT)
and :mod:`.verify` (the independent check).
"""
from .._lazy import lazy_names

# loaded on first use (PEP 562), so that the game registry (``mission.games``, whose
# names the command line's --help lists) does not import the arena, the spec loader
# and Lark
_LAZY = {"Arena": ".arena", "build_arena": ".arena", "StrategyCheckError": ".synth",
         "SynthesisResult": ".synth", "mission_arena": ".synth", "synthesize": ".synth"}
__getattr__ = lazy_names(__name__, _LAZY, globals())

__all__ = ["Arena", "build_arena", "StrategyCheckError", "SynthesisResult", "mission_arena",
           "synthesize"]
