"""Certificates and audit (DESIGN.md pipeline step 4), one subpackage per job.

- :mod:`.braking`: the braking-invariant lemmas' files and evidence outside the
  core: their polynomial certificates (:mod:`.braking.certs`, found by
  :mod:`.braking.certfind`), the solver runs (:mod:`.braking.discharge`,
  :mod:`.braking.confirm`) and what a bundle records of them
  (:mod:`.braking.obligations`).  The lemmas themselves are stated by the
  trusted core, :mod:`rimmp_fm.check.braking`.
- :mod:`.bundle`: writing a bundle.  :func:`certify` (:mod:`.bundle.build`) runs
  the pipeline on a spec and writes the plans, the strategy with the plan of
  every computed move, the lemmas with their certificates, the unsat
  certificates, the README and a manifest of claims signed by sha256
  (:mod:`.bundle.bundle` has the layout).
- :mod:`.auditing`: :func:`audit` (:mod:`.auditing.auditor`) re-verifies a
  bundle without trusting the encoder: I/O orchestration around the core's
  verdicts, and the solver re-runs.

Imports go down this list (braking, then bundle, then auditing).  The public names
load on first use (PEP 562): the main job (``certify``) does not import the
audit, nor an audit the writer.
"""
from __future__ import annotations

from .._lazy import lazy_names

_LAZY = {"audit": ".auditing.auditor", "AuditResult": ".auditing.auditor",
         "AuditFailure": ".auditing.auditor",
         "certify": ".bundle.build", "CertifyResult": ".bundle.build",
         "Lemma": "..check.braking", "braking_lemmas": "..check.braking",
         "false_brake_with_A": "..check.braking"}

__all__ = ["certify", "CertifyResult", "audit", "AuditResult", "AuditFailure", "Lemma",
           "braking_lemmas", "false_brake_with_A"]

__getattr__ = lazy_names(__name__, _LAZY, globals())


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
