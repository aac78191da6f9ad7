"""rimmp-fm: reactive integrated mission and motion planning with formal guarantees."""
from .errors import RimmpError, SolverNotAvailable, SpecError

__all__ = ["RimmpError", "SpecError", "SolverNotAvailable"]
__version__ = "0.1.0"

from .logic.parse import parse_formula  # noqa: E402

__all__ += ["parse_formula"]
from .lang.load import load_spec  # noqa: E402

__all__ += ["load_spec"]
