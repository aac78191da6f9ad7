"""rimmp-fm: reactive integrated mission and motion planning with formal guarantees.

The public names are loaded lazily (PEP 562): ``import rimmp_fm`` imports only
the error types and the version, so that importing one layer (say the trusted
checking core :mod:`rimmp_fm.check`) does not drag in the encoder, ITMP, the
games or the solvers.  ``rimmp_fm.plan`` and the others load on first use.
"""
from __future__ import annotations

import sys
import types
from typing import Any

from ._lazy import lazy_names
from ._version import __version__  # noqa: F401  (re-exported)
from .errors import RimmpError, SolverNotAvailable, SpecError

# public name -> the module that defines it (relative to this package)
_LAZY = {
    "parse_formula": ".lang.formula",
    "load_spec": ".lang.load",
    "evaluate": ".lang.text_api",      # the text-accepting forms of the logic layer's API
    "bounded_check": ".lang.text_api", "BMCSession": ".lang.text_api", "BMCResult": ".logic.bmc",
    "available_backends": ".solvers",
    "plan": ".tmp",
    "synthesize": ".mission", "SynthesisResult": ".mission",
    "simulate": ".motion", "SimResult": ".motion",
    "certify": ".certify", "audit": ".certify", "CertifyResult": ".certify",
    "AuditResult": ".certify",
}

__all__ = ["RimmpError", "SpecError", "SolverNotAvailable", "parse_formula", "load_spec",
           "evaluate", "bounded_check", "BMCSession", "BMCResult", "available_backends",
           "plan", "synthesize", "SynthesisResult", "simulate", "SimResult", "certify", "audit",
           "CertifyResult", "AuditResult"]


__getattr__ = lazy_names(__name__, _LAZY, globals())


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


# ``certify`` is both a subpackage and the public function.  Importing the
# subpackage binds the package attribute to the module; the eager root used to
# re-bind it to the function, and this keeps that meaning: the attribute stays
# the function (the module is always reachable as sys.modules["rimmp_fm.certify"]).
_SHADOWED = frozenset({"certify"})


class _Package(types.ModuleType):
    def __setattr__(self, name: str, value: Any) -> None:
        if name in _SHADOWED and isinstance(value, types.ModuleType):
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
