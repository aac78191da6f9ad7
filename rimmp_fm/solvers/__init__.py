"""SMT backends behind one interface: z3, cvc5 (pySMT native), yices (SMT-LIB process), smtlib (files).

>>> from rimmp_fm.solvers import available_backends, open_session
>>> available_backends()                                  # doctest: +SKIP
['z3', 'cvc5', 'yices', 'smtlib']

Every session works over an explicit ``pysmt.environment.Environment`` given
by the caller (never pySMT's global one); see :mod:`.base` for the interface
and :mod:`.registry` for selection by capabilities.
"""
from .base import (CAPABILITIES, BackendError, BaseSession, Capabilities, Requirements,
                   SolverResult, SolverSession)
from .registry import (BACKENDS, PROVERS, BackendInfo, ProverInfo, available_backends,
                       backend_info, backend_names, explain, load, open_prover, open_session,
                       register_backend, select_backend, select_prover, unregister_backend)

__all__ = ["CAPABILITIES", "BACKENDS", "BackendError", "BackendInfo", "BaseSession",
           "Capabilities", "Requirements", "SolverResult", "SolverSession",
           "available_backends", "backend_info", "backend_names", "explain", "load",
           "open_session", "register_backend", "select_backend", "unregister_backend",
           "PROVERS", "ProverInfo", "open_prover", "select_prover"]
