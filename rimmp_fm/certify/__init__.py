"""Certificates and audit (DESIGN.md pipeline step 4).

:func:`certify` runs the pipeline on a spec and writes a certificate bundle
(:mod:`.bundle` has the layout): the plans, the strategy with the plan of
every computed move, the braking-invariant lemmas (:mod:`.lemmas`) with two
solvers' answers (:mod:`.discharge`), and a manifest of claims
(:mod:`.claims`) signed by sha256.  :func:`audit` re-verifies a bundle
without trusting the encoder (:mod:`.auditor`).
"""
from .auditor import AuditFailure, AuditResult, audit
from .build import CertifyResult, certify
from ..check.braking import Lemma, braking_lemmas, false_brake_with_A

__all__ = ["certify", "CertifyResult", "audit", "AuditResult", "AuditFailure", "Lemma",
           "braking_lemmas", "false_brake_with_A"]
