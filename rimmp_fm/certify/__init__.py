"""Certificates and audit (DESIGN.md pipeline step 4).

:func:`certify` runs the pipeline on a spec and writes a certificate bundle
(:mod:`.bundle` has the layout): the plans, the strategy with the plan of
every computed move, the braking-invariant lemmas (stated by the trusted core,
:mod:`rimmp_fm.check.braking`) with their certificates (:mod:`.certs`) and, on
request, two solvers' answers (:mod:`.confirm`), and a manifest of claims
(:mod:`.claims`) signed by sha256.  :func:`audit` re-verifies a bundle
without trusting the encoder (:mod:`.auditor`).
"""
from .auditor import AuditFailure, AuditResult, audit
from .build import CertifyResult, certify
from ..check.braking import Lemma, braking_lemmas, false_brake_with_A

__all__ = ["certify", "CertifyResult", "audit", "AuditResult", "AuditFailure", "Lemma",
           "braking_lemmas", "false_brake_with_A"]
