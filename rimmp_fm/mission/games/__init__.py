"""Game backends for the mission game (see :mod:`.base` for the interface)."""
from .base import (GameBackend, GameSolution, GameUnknown, available_games, game_names, get_game,
                   mission_formula, refuse_reading, register_game)


def _load_spot():
    from .spot_game import SpotGame
    return SpotGame()


def _load_tulip():
    from .tulip_game import TulipGame
    return TulipGame()


register_game("spot", _load_spot)
register_game("tulip", _load_tulip)

__all__ = ["GameBackend", "GameSolution", "GameUnknown", "available_games", "game_names", "get_game",
           "mission_formula", "refuse_reading", "register_game"]
