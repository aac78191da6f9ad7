"""Writing the unsat certificates of a bundle (outside the core: it runs the producer).

For a claim "no plan with K < n" every K in 0..n-1 gets the certificate the
certifying producer finds for the core's own query
(:mod:`rimmp_fm.check.unsat_encode`); the producer is the registry's choice
for the capability ``proves_unsat`` (:func:`rimmp_fm.solvers.registry.open_prover`),
one session per claim, so it may reuse what it learned at K for K + 1.  Each
certificate is checked by the trusted core (:func:`rimmp_fm.check.unsat.check_unsat`)
on the very text written, read by the audit's strict reader, before anything is
written: a claim is certified here exactly when the audit would certify it.
All or nothing: if one K is not refuted within the budget, its certificate is
beyond the audit's limits or rejected by the core, or the core cannot encode
the spec, none is written, :class:`Certificates` says which K and why
(:class:`rimmp_fm.check.claims.NoCertificate`), and the claim rests on two
solvers instead.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from ...check.claims import NoCertificate
from ...check.unsat_claims import cert_file
from ...check.unsat_encode import Unrolling, Unsupported

#: seconds the producer may spend on one query
PRODUCER_TIMEOUT = 120.0


def dump_certificate(cert: dict[str, Any]) -> str:
    """A certificate as JSON with one atom, clause or step per line (compact: a
    certificate has thousands of short rows)."""
    parts = []
    for key, value in cert.items():
        if isinstance(value, list) and value:
            rows = ",\n  ".join(json.dumps(r, ensure_ascii=False, separators=(",", ":"))
                                 for r in value)
            parts.append(f"{json.dumps(key)}: [\n  {rows}]")
        else:
            parts.append(f"{json.dumps(key)}: {json.dumps(value, ensure_ascii=False)}")
    return "{" + ",\n ".join(parts) + "}\n"


def _write_bytes(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)


@dataclass(frozen=True)
class Certificates:
    """What :func:`certify_no_plan` did for one claim: the bundle ``files`` written
    (one per K, each accepted by the trusted core), or none and the first K
    (``k``) that got no certificate and why (``missing``)."""

    files: tuple[str, ...] = ()
    k: int | None = None
    missing: NoCertificate | None = None

    @property
    def certified(self) -> bool:
        return bool(self.files)


def _accepted(cert: dict[str, Any], q, name: str
              ) -> tuple[bytes | None, NoCertificate | None, Any]:
    """The certificate's text if the trusted core accepts it as the audit will read
    it (the strict reader on these bytes, the size limits, then
    :func:`~rimmp_fm.check.unsat.check_unsat` against the core's query ``q``), else
    None and why; and the core's check (None when the reader refused the text)."""
    from ...check import reader as R
    from ...check.unsat import check_size, check_unsat
    data = dump_certificate(cert).encode("utf-8")
    try:
        doc = R.loads(data, name)
        check_size(doc, name)
    except (R.BundleFormatError, R.BadNumber):
        return None, NoCertificate.BEYOND_LIMITS, None
    check = check_unsat(doc, q)
    if not check.ok:
        return None, NoCertificate.REJECTED, check
    return data, None, check


def certify_no_plan(out: Path, spec, upto: int | None, subject: str,
                    problem: str | None = None, source: Mapping[str, Any] | None = None,
                    target: Mapping[str, Any] | None = None, task: str | None = None,
                    timeout: float = PRODUCER_TIMEOUT) -> Certificates:
    """The certificates of "no plan with K < ``upto``" (K = 0..upto-1), each produced
    and accepted by the trusted core, then written under ``out``; or, if one K gets
    none, nothing written and that K with the reason."""
    from ...solvers.registry import open_prover
    if not upto:
        return Certificates()
    prover = open_prover()
    texts: list[bytes] = []
    names = tuple(cert_file(subject, k) for k in range(upto))
    for k in range(upto):
        try:
            if k == 0:
                queries = Unrolling(spec, problem, source, target, task)
            q = queries.query(k)
        except Unsupported:
            return Certificates(k=k, missing=NoCertificate.UNSUPPORTED)
        got = prover.prove(q, timeout)
        if got.status == "sat":
            return Certificates(k=k, missing=NoCertificate.SATISFIABLE)
        if got.status != "unsat" or got.certificate is None:
            return Certificates(k=k, missing=NoCertificate.NOT_FOUND)
        data, why, _ = _accepted(got.certificate, q, names[k])
        if data is None:
            return Certificates(k=k, missing=why)
        texts.append(data)
    for name, data in zip(names, texts):
        _write_bytes(Path(out) / name, data)
    return Certificates(names)


def write_unsat_certificates(out: Path, spec, upto: int | None, subject: str,
                             problem: str | None = None, source: Mapping[str, Any] | None = None,
                             target: Mapping[str, Any] | None = None, task: str | None = None,
                             timeout: float = PRODUCER_TIMEOUT) -> tuple[str, ...]:
    """The bundle files of the certificates of K = 0..upto-1 (written, each accepted
    by the trusted core), or () if one of them cannot be produced
    (:func:`certify_no_plan` says why)."""
    return certify_no_plan(out, spec, upto, subject, problem, source, target, task,
                           timeout).files


def certify_horizons(spec, res, out_dir: Path | None = None,
                     timeout: float = PRODUCER_TIMEOUT) -> list[dict[str, Any]]:
    """For every unsat K of the PlanResult ``res``: the producer's certificate of the
    core's query, re-checked by the core now (``rimmp-check plan --certify-unsat``).
    One record per unsat K: ``{"k", "certified", "why"?, "file"?, "reason"?}``
    (``why``: the constraints the refutation uses, with their spec lines); with
    ``out_dir`` the accepted certificates are written there as ``k<K>.json``.  A
    certificate is accepted as a bundle's is (:func:`_accepted`: its text through
    the audit's strict reader and limits, then the core)."""
    from ...check.claims import NO_CERTIFICATE_TEXT
    from ...check.unsat import why
    from ...solvers.registry import open_prover
    prover = open_prover()
    out = []
    queries = None
    for h in res.horizons:
        if str(h.status) != "unsat":
            continue
        rec: dict[str, Any] = {"k": h.k, "certified": False}
        try:
            if queries is None:
                queries = Unrolling(spec, res.problem, None, None,
                                    res.task if not res.problem else None)
            q = queries.query(h.k)
        except Unsupported as e:
            rec["reason"] = f"the core cannot encode this spec: {e}"
            out.append(rec)
            continue
        got = prover.prove(q, timeout)
        if got.certificate is None:
            rec["reason"] = f"the certifying producer answered {got.status}"
        else:
            name = f"k{h.k}.json"
            data, missing, check = _accepted(got.certificate, q, name)
            rec["certified"] = data is not None
            if check is not None:
                rec["why"] = why(check, q.origins)  # the spec lines the refutation uses
            if missing == NoCertificate.REJECTED:
                rec["reason"] = f"the core rejects the certificate: {check.reason}"
            elif missing is not None:
                rec["reason"] = NO_CERTIFICATE_TEXT[missing]
            elif out_dir is not None:
                _write_bytes(Path(out_dir) / name, data)
                rec["file"] = name
        out.append(rec)
    return out


__all__ = ["write_unsat_certificates", "certify_no_plan", "Certificates", "certify_horizons",
           "PRODUCER_TIMEOUT"]
