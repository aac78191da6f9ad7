"""The ``smtlib`` backend: one self-contained SMT-LIB2 script per query, no solving.

Every :meth:`~SmtLibFileSession.check` writes the assertions made so far, the
assumption literals as plain assertions (portable to every solver, including
yices-smt2 in non-incremental mode) and ``(check-sat)`` to a new file in
``directory``, then answers "unknown" (reason: the file).  Scripts are
printed by pySMT's ``SmtLibScript`` (daggified with ``let``), inside the
session's own environment.

``file_name`` names the file of each query: a ``str.format`` template with
the fields ``index`` (1, 2, …), ``label`` (the caller's label or "query")
and ``logic``, or a callable ``(index, label) -> str``.  The default is
``"{label}.smt2"`` when a label is given and ``"query_{index:04d}.smt2"``
otherwise.  The paths written are kept in :attr:`SmtLibFileSession.files`.
"""
from __future__ import annotations

import os
from typing import Callable

from .base import CAPABILITIES, BackendError, BaseSession, SolverResult


class SmtLibFileSession(BaseSession):
    name = "smtlib"
    capabilities = CAPABILITIES["smtlib"]

    def __init__(self, env, logic: str, timeout: float | None = None,
                 directory: str | os.PathLike | None = None,
                 file_name: "str | Callable[[int, str | None], str] | None" = None,
                 comment: str | None = None):
        super().__init__(env, logic, timeout)
        if directory is None:
            raise BackendError("backend 'smtlib' writes scripts and needs a directory "
                               "(BMCSession(..., smt2_dir=DIR) or directory=DIR)")
        self.directory = os.fspath(directory)
        os.makedirs(self.directory, exist_ok=True)
        self.file_name = file_name
        self.comment = comment
        self.assertions: list = []
        self.files: list[str] = []

    def _add(self, formula) -> None:
        self.assertions.append(formula)

    def _name(self, label: str | None) -> str:
        index = len(self.files) + 1
        if callable(self.file_name):
            return self.file_name(index, label)
        if self.file_name is None:
            return f"{label}.smt2" if label else f"query_{index:04d}.smt2"
        return self.file_name.format(index=index, label=label or "query", logic=self.logic)

    def script(self, assumptions=()):
        """The pySMT ``SmtLibScript`` of the current assertions and ``assumptions``."""
        import pysmt.smtlib.commands as smtcmd
        from pysmt.smtlib.script import SmtLibScript
        formulas = self.assertions + list(assumptions)
        script = SmtLibScript()
        if self.comment:
            script.add(smtcmd.SET_INFO, [":source", self.comment])
        script.add(smtcmd.SET_OPTION, [":produce-models", "true"])
        script.add(smtcmd.SET_LOGIC, [self.logic])
        seen: set = set()
        fvo = self.env.fvo
        for f in formulas:
            for v in sorted(fvo.get_free_variables(f), key=lambda s: s.symbol_name()):
                if v not in seen:
                    seen.add(v)
                    script.add(smtcmd.DECLARE_FUN, [v])
        for f in formulas:
            script.add(smtcmd.ASSERT, [f])
        script.add(smtcmd.CHECK_SAT, [])
        script.add(smtcmd.EXIT, [])
        return script

    def write(self, path: str, assumptions=()) -> str:
        with open(path, "w", encoding="utf-8") as out:
            self.script(assumptions).serialize(out, daggify=True)
        return path

    def _check(self, assumptions, label) -> SolverResult:
        path = self.write(os.path.join(self.directory, self._name(label)), assumptions)
        self.files.append(path)
        return SolverResult("unknown", f"not solved: SMT-LIB2 script written to {path}",
                            stats={"file": path})

    def _recoverable(self, e: Exception) -> bool:
        return True
