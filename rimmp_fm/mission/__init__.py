"""The mission game (seed Sec. V): states, moves, mission graph, games, strategies.

Entry point: :func:`synthesize`.  Modules: :mod:`.states` (valuations and
guarded-command moves), :mod:`.relax` (the discrete relaxation that prunes
ITMP calls), :mod:`.computed` / :mod:`.parallel` (computed system moves, in
parallel), :mod:`.arena` (the mission graph), :mod:`.games` (Spot and TuLiP
backends), :mod:`.strategy` / :mod:`.export` (outcome graphs, JSON/HOA/DOT)
and :mod:`.verify` (the independent check).
"""
from .arena import Arena, build_arena
from .synth import StrategyCheckError, SynthesisResult, mission_arena, synthesize

__all__ = ["Arena", "build_arena", "StrategyCheckError", "SynthesisResult", "mission_arena",
           "synthesize"]
