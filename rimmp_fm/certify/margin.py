"""Custom supervisor margins: the lemma a margin must satisfy, certified or refuted.

A robot may declare ``supervisor margin M`` (grammar ``supervisor_margin``,
checked by :mod:`rimmp_fm.lang.margin`): its supervisor then lets any
a ∈ [−B, A] pass while d∞(p, O) > M(v) and brakes with a = −B otherwise.
The braking branch and the invariant J are unchanged (lemmas L3, L3b, L4,
L5); the accelerate branch needs, with the robot's numbers for A, B, ε, V, D_s,

    M_margin_step:  v ≥ 0, −B ≤ a ≤ A, 0 ≤ t ≤ ε, v + a t ≥ 0, d > M(v),
                    d' ≥ d − (v t + a t²/2) − V t   →   d' > s(v + a t)

(times 2B, as every lemma).  rimmp-fm finds a polynomial certificate at run
time (:mod:`.certfind`: HiGHS LP, rationalised, verified exactly) or refutes
the margin with an exact counterexample: by the identity L2b,
2B·d' − 2B·s(v + a t) = 2B(d − M(v)) + C(v, a, t) at the tightest d', with
C = 2B·M(v) − 2B·s(v) − (B + a)(a t² + 2t(v + V)); a rational grid point
with C < 0 and d just above M(v) is a counterexample, checked exactly.
"""
from __future__ import annotations

from fractions import Fraction
from typing import Mapping

from ..errors import spec_error_at
from ..lang.margin import fold
from .lemmas import Lemma, _P, a, d, d1, t, v
from .smt import Term, and_, evaluate, ge, gt, le, num, sym

MARGIN_ID = "M_margin_step"
_PARAM = {"A": "A", "B": "B", "eps": "eps", "V": "V", "D_s": "Ds"}


def margin_term(tree, params: Mapping[str, Fraction], robot: str) -> Term:
    """M(v) as a term in v with the robot's numbers (a divisor must be a non-zero number)."""
    def leaf(n) -> Term:
        if n[0] == "num":
            return num(n[1])
        return sym("v") if n[1] == "v" else num(params[_PARAM[n[1]]])

    def node(n, xs: list[Term]) -> Term:
        op = n[0]
        if op == "neg":
            return -xs[0]
        if op == "/":
            den = evaluate(xs[1], {})
            if den == 0:
                raise spec_error_at(n[-1], f"robot '{robot}': the supervisor margin divides by "
                                           "zero for this robot's parameters")
            return xs[0] * num(1 / den)
        x, y = xs
        return x + y if op == "+" else x - y if op == "-" else x * y
    return fold(tree, leaf, node)


def margin_lemma(params: Mapping[str, Fraction], M: Term, scope: str, text: str) -> Lemma:
    """The accelerate-branch lemma of the margin ``M`` (a term in v) for one robot."""
    p = _P(params)
    hyps = p.assumptions() + [
        ("v >= 0", ge(v, 0)), ("-B <= a <= A", and_(le(-p.B, a), le(a, p.A))),
        ("0 <= t <= eps", and_(le(0, t), le(t, p.eps))), ("v + a t >= 0", ge(v + a * t, 0)),
        ("d > M(v)", gt(2 * p.B * d, 2 * p.B * M)),
        ("d' >= d - (v t + a t²/2) - V t",
         ge(2 * d1, 2 * d - (2 * v * t + a * t * t) - 2 * p.V * t))]
    M0 = Fraction(evaluate(M, {"v": Fraction(0)}))
    witness = {"v": Fraction(0), "a": Fraction(0), "t": Fraction(0), "d": M0 + 1, "d1": M0 + 1}
    return Lemma(MARGIN_ID, "custom supervisor margin: d > M(v) gives d' > s(v + a t)",
                 f"The robot's own margin M(v) = {text}: if d > M(v) (its safe guard on one\n"
                 "axis), a in [-B, A], 0 <= t <= ε, v + a t >= 0 and d' >= d - (v t + a t²/2)"
                 " - V t,\nthen d' > s(v + a t): the accelerate branch keeps the invariant.",
                 tuple(hyps), gt(2 * p.B * d1, p.sB(v + a * t)), witness, scope, dict(params),
                 margin=M)


def counterexample(lem: Lemma, vmax: Fraction | None = None) -> dict[str, Fraction] | None:
    """Exact values breaking ``lem`` (a margin lemma) found on a rational grid, or None."""
    if lem.margin is None or lem.params is None:
        return None
    P, margin = dict(lem.params), lem.margin
    A, B, eps, V = P["A"], P["B"], P["eps"], P["V"]
    top = max(Fraction(vmax or 1), Fraction(1))
    speeds = sorted({top * k / 16 for k in range(0, 33)} | {top * 4, top * 16})
    accels = sorted({-B + (A + B) * k / 8 for k in range(9)})
    times = [eps * k / 8 for k in range(8, 0, -1)]
    for vv in speeds:
        M = Fraction(evaluate(margin, {"v": vv}))
        for aa in reversed(accels):
            for tt in times:
                if vv + aa * tt < 0:
                    continue
                C = (2 * B * M - (vv * vv + 2 * V * vv + 2 * B * P["Ds"])
                     - (B + aa) * (aa * tt * tt + 2 * tt * (vv + V)))
                if C >= 0:
                    continue
                dd = M - C / (4 * B)                  # 2B(d - M) = -C/2: the gap stays < 0
                point = {**P, "v": vv, "a": aa, "t": tt, "d": dd,
                         "d1": dd - (vv * tt + aa * tt * tt / 2) - V * tt}
                if not lem.holds_at(point):
                    return point
    return None


_CACHE: dict[str, dict] = {}


def margin_certificate(lem: Lemma, vmax: Fraction | None = None) -> dict:
    """The certificate (found at run time) or the refutation of a margin lemma; a
    document the core checker verifies; {"unknown": reason} when neither is found."""
    from . import certs
    key = lem.smt2()
    if key not in _CACHE:
        cex = counterexample(lem, vmax)
        doc: dict | None
        if cex is not None:
            doc = certs.refutation_doc(lem, cex)
        else:
            doc = certs.find_certificate(lem, factors=3) or certs.find_certificate(lem, factors=4)
        _CACHE[key] = doc if doc is not None else {
            "format": certs.FORMAT, "lemma": lem.id, "scope": lem.scope, "goals": [],
            "note": "no certificate and no counterexample found"}
    return _CACHE[key]


def describe(values: Mapping[str, Fraction]) -> str:
    """The counterexample as the issue asks: A, B, eps, V, D_s, v, a, t, distances."""
    names = [("A", "A"), ("B", "B"), ("eps", "eps"), ("V", "V"), ("Ds", "D_s"), ("v", "v"),
             ("a", "a"), ("t", "t"), ("d", "d"), ("d1", "d'")]
    return ", ".join(f"{label} = {values[k]}" for k, label in names if k in values)


__all__ = ["margin_term", "margin_lemma", "counterexample", "margin_certificate", "describe",
           "MARGIN_ID"]
