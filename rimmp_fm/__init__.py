"""rimmp-fm: reactive integrated mission and motion planning with formal guarantees."""
from .errors import RimmpError, SolverNotAvailable, SpecError

__all__ = ["RimmpError", "SpecError", "SolverNotAvailable"]
from ._version import __version__  # noqa: E402

from .lang.formula import parse_formula  # noqa: E402

__all__ += ["parse_formula"]
from .lang.load import load_spec  # noqa: E402

__all__ += ["load_spec"]

from .lang.text_api import BMCSession, bounded_check, evaluate  # noqa: E402
from .logic.bmc import BMCResult  # noqa: E402
from .solvers import available_backends  # noqa: E402

__all__ += ["evaluate", "bounded_check", "BMCSession", "BMCResult", "available_backends"]
from .tmp import plan  # noqa: E402

__all__ += ["plan"]
from .mission import SynthesisResult, synthesize  # noqa: E402

__all__ += ["synthesize", "SynthesisResult"]
from .motion import SimResult, simulate  # noqa: E402

__all__ += ["simulate", "SimResult"]
from .certify import AuditResult, CertifyResult, audit, certify  # noqa: E402

__all__ += ["certify", "audit", "CertifyResult", "AuditResult"]
