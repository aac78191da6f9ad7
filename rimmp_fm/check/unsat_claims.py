"""The core's verdict on a "no plan with K < n" claim from its unsat certificates.

One certificate per K (``unsat/<subject>/k<K>.json``, :func:`cert_file`), each
checked by :func:`.unsat.check_unsat` against the query the core derives now
(:class:`.unsat_encode.Unrolling`, K after K).  The claim is *certified* iff every K in
0..n-1 has one and every one is accepted.  A claim with no certificates, a
spec the core cannot encode is *not* certified here (``fallback``: the audit
falls back to two solvers and says why); a certificate that is present and
rejected is a failure, and one beyond the limits makes the bundle malformed
(:class:`~.reader.BundleFormatError`, like every other limit; the producer
never writes one, so its claim rests on two solvers instead).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Sequence

from ..lang.model import Spec
from .limits import LIMITS, AuditLimits
from .unsat import check_size, check_unsat, why
from .unsat_encode import Unrolling, Unsupported


@dataclass
class NoPlanCheck:
    """``ok``: certified; else ``fallback`` (not certified, no failure) or a failure of
    ``file`` for ``reason``.  ``why``: the conflicting spec constraints (union over K)."""

    ok: bool
    fallback: bool = False
    file: str = ""
    reason: str = ""
    why: list[str] = field(default_factory=list)


def cert_file(subject: str, k: int) -> str:
    """The bundle path of the certificate of K = ``k`` for ``subject`` (a problem's
    name, or ``pair-<i>`` for the i-th refuted pair)."""
    return f"unsat/{subject}/k{k}.json"


def check_no_plan(spec: Spec, upto: int, files: Sequence[str], subject: str,
                  read: Callable[[str], Any], problem: str | None = None,
                  source: Mapping[str, Any] | None = None,
                  target: Mapping[str, Any] | None = None, task: str | None = None,
                  limits: AuditLimits = LIMITS, usage: dict[str, int] | None = None
                  ) -> NoPlanCheck:
    """Whether ``files`` certify "no plan with K < ``upto``" for the problem (or the
    pair ``source`` → ``target`` of ``task``); ``read`` gives a bundle file's JSON."""
    if not files:
        return NoPlanCheck(False, True, reason="the bundle has no unsat certificate for it")
    want = [cert_file(subject, k) for k in range(upto)]
    if list(files) != want:
        return NoPlanCheck(False, False, files[0] if files else "",
                           f"the unsat certificates are {list(files)[:3]}…, not one per K "
                           f"< {upto} ({want[0]} … {want[-1]})")
    seen: dict[str, None] = {}
    queries: Unrolling | None = None      # K = 0, 1, … share their steps
    for k, name in enumerate(want):
        cert = read(name)
        if cert is None:
            return NoPlanCheck(False, False, name, "the certificate cannot be read")
        check_size(cert, name, limits, usage)     # beyond the limits: malformed (exit 2)
        try:
            if queries is None:
                queries = Unrolling(spec, problem, source, target, task)
            q = queries.query(k)
        except Unsupported as e:
            return NoPlanCheck(False, True, name, f"the core cannot encode this spec: {e}")
        res = check_unsat(cert, q)
        if not res.ok:
            return NoPlanCheck(False, False, name, f"K = {k}: {res.reason}")
        seen.update(dict.fromkeys(why(res, q.origins)))
    return NoPlanCheck(True, why=list(seen))


__all__ = ["NoPlanCheck", "cert_file", "check_no_plan"]
