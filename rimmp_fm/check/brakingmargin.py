"""Custom supervisor margins, decided exactly (trusted core, stdlib only).

A robot may declare ``supervisor margin M`` (grammar ``supervisor_margin``,
checked by :mod:`rimmp_fm.lang.margin`): its supervisor then lets any
a ∈ [−B, A] pass while d∞(p, O) > M(v) and brakes with a = −B otherwise.
The braking branch and the invariant J are unchanged (lemmas L3, L3b, L4,
L5); the accelerate branch needs, with the robot's numbers for A, B, ε, V, D_s,

    M_margin_step:  v ≥ 0, −B ≤ a ≤ A, 0 ≤ t ≤ ε, v + a t ≥ 0, d > M(v),
                    d' ≥ d − (v t + a t²/2) − V t   →   d' > s(v + a t)

(times 2B, as every lemma).  By the identity L2b, at the tightest d',
2B·d' − 2B·s(v + a t) = 2B(d − M(v)) + 2B(M(v) − S(v)) + [QB(v) − (B + a)(a t² + 2t(v + V))],
and the bracket is ≥ 0 (lemma L2a) and 0 at a = A, t = ε (which v + A ε ≥ 0
allows).  So the lemma holds iff

    D(v) = M(v) − S(v) ≥ 0   for every v ≥ 0,

a question in one variable over exact rationals, decided here completely
(:func:`decide`): D = x^m·E with E(0) ≠ 0; Yun's square-free factorisation
E = c·∏ f_k^k; only the odd powers change sign, so with O = ∏_{k odd} f_k
(square-free, O(0) ≠ 0) D ≥ 0 on [0, ∞) iff O has no root in (0, ∞) —
counted by a Sturm sequence, V(0) − V(+∞) — and E(0) > 0.  When D ≥ 0 the
margin lemma follows from the robot's L2c (d > M(v) ≥ S(v) is L2c's guard),
which the same scope certifies.  That reduction is checked here too, not taken
on trust (:func:`reduction_failures`, exact): the margin lemma's conclusion is
L2c's, every other hypothesis of L2c is one of the margin lemma's or the
conclusion of L2a (whose hypotheses are the margin lemma's) or of the identity
L2b, and the two guards differ by exactly 2B·D(v) with B > 0.  When not, :func:`decide` gives an exact
rational v ≥ 0 with D(v) < 0 (bisection on the Sturm counts), and
:func:`counterexample` the point a = A, t = ε, d just above M(v) that breaks
the lemma, checked like every refutation (:func:`.polycert.check_refutation`).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Mapping

from ..errors import spec_error_at
from ..lang.margin import fold
from .braking import Lemma, _P, a, d, d1, t, v
from .brakingform import poly
from .brakingterm import Term, and_, evaluate, ge, gt, le, num, sym, symbols
from .poly import Poly

MARGIN_ID = "M_margin_step"
USES = ("L2a_accel_margin", "L2b_accel_identity", "L2c_accel_step")
_PARAM = {"A": "A", "B": "B", "eps": "eps", "V": "V", "D_s": "Ds"}
Coeffs = list[Fraction]        # a polynomial in v, lowest degree first, no trailing zeros


# ------------------------------------------------------------ the margin lemma
def margin_term(tree: Any, params: Mapping[str, Fraction], robot: str) -> Term:
    """M(v) as a term in v with the robot's numbers (a divisor must be a non-zero number,
    and must not contain v: :func:`rimmp_fm.lang.margin.check_margin`)."""
    def leaf(n: Any) -> Term:
        if n[0] == "num":
            return num(n[1])
        return sym("v") if n[1] == "v" else num(params[_PARAM[n[1]]])

    def node(n: Any, xs: list[Term]) -> Term:
        op = n[0]
        if op == "neg":
            return -xs[0]
        if op == "/":
            if "v" in symbols(xs[1]):
                raise spec_error_at(n[-1], f"robot '{robot}': the supervisor margin is not a "
                                           "polynomial in v (it divides by an expression in v)")
            den = evaluate(xs[1], {})
            if den == 0:
                raise spec_error_at(n[-1], f"robot '{robot}': the supervisor margin divides by "
                                           "zero for this robot's parameters")
            return xs[0] * num(1 / Fraction(den))
        x, y = xs
        return x + y if op == "+" else x - y if op == "-" else x * y
    out: Term = fold(tree, leaf, node)
    return out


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


def difference(lem: Lemma) -> Poly:
    """D(v) = M(v) − S(v) of a margin lemma, with the robot's numbers."""
    if lem.margin is None or lem.params is None:
        raise ValueError(f"{lem.id} is not a custom margin's lemma")
    p = _P(lem.params)
    S = poly(p.SB(v)) * (1 / (2 * Fraction(lem.params["B"])))
    return poly(lem.margin) - S


# ------------------------------------------------------------ the reduction to L2c
def reduction_failures(lem: Lemma, scope: Mapping[str, Lemma]) -> list[str]:
    """Why the margin lemma ``lem`` does not follow from its scope's L2a, L2b and L2c
    (``scope``: that scope's lemmas by id) and D(v) ≥ 0 on v ≥ 0; [] if it does.

    Checked exactly, from the lemmas as built (terms compared structurally, the two
    guards as polynomials): with L2a (its hypotheses ⊆ the margin lemma's), L2b (an
    identity) and 2B·d > 2B·M(v) = 2B·S(v) + 2B·D(v) ≥ 2B·S(v) (B > 0, v ≥ 0 a
    hypothesis), every hypothesis of L2c holds, so its conclusion — the margin
    lemma's — does.  The decision D ≥ 0 itself is :func:`decide`'s."""
    if lem.margin is None or lem.params is None:
        return [f"{lem.id} is not a custom margin's lemma"]
    got = {u: scope.get(u) for u in USES}
    missing = [u for u, x in got.items() if x is None or x.scope != lem.scope]
    if missing:
        return [f"the reduction needs {', '.join(missing)} of the same scope"]
    l2a, l2b, l2c = (got[u] for u in USES)
    assert l2a is not None and l2b is not None and l2c is not None
    out = []
    if l2c.conclusion != lem.conclusion:
        out.append("the margin lemma's conclusion is not L2c's")
    if l2b.hypotheses:
        out.append("L2b is not an identity (it has hypotheses)")
    mine = {h for _, h in lem.hypotheses}
    if not {h for _, h in l2a.hypotheses} <= mine:
        out.append("L2a's hypotheses are not all the margin lemma's")
    guards = [h for label, h in l2c.hypotheses if label == "d > S(v)"]
    own = [h for label, h in lem.hypotheses if label == "d > M(v)"]
    if len(guards) != 1 or len(own) != 1:
        return out + ["the guards d > S(v) (L2c) and d > M(v) (the margin's) are not "
                      "one hypothesis each"]
    rest = [h for label, h in l2c.hypotheses if label != "d > S(v)"
            and h not in mine and h not in (l2a.conclusion, l2b.conclusion)]
    if rest:
        out.append(f"{len(rest)} hypothesis(es) of L2c neither the margin lemma's nor "
                   "L2a's or L2b's conclusion")
    g, m = guards[0], own[0]
    B = Fraction(lem.params["B"])
    if g.op != ">" or m.op != ">" or len(g.args) != 2 or len(m.args) != 2:
        return out + ["the guards are not strict comparisons"]
    if poly(g.args[0]) != poly(m.args[0]):
        out.append("the guards compare different left-hand sides")
    if poly(m.args[1]) - poly(g.args[1]) != difference(lem) * (2 * B):
        out.append("the margin's guard is not L2c's plus 2B·(M(v) - S(v))")
    if not B > 0:
        out.append("B is not positive")
    if ge(v, 0) not in mine:
        out.append("v >= 0 is not a hypothesis of the margin lemma")
    return out


# ------------------------------------------------------------ one variable, exactly
def coeffs(p: Poly, var: str = "v") -> Coeffs:
    """The coefficients of ``p`` (a polynomial in ``var`` only), lowest degree first."""
    if p.variables() - {var}:
        raise ValueError(f"not a polynomial in {var} alone: {p}")
    deg = p.degree()
    out = [Fraction(0)] * (deg + 1)
    for m, c in p.terms.items():
        out[sum(e for _, e in m)] = c
    return _trim(out)


def _trim(c: Coeffs) -> Coeffs:
    c = list(c)
    while c and c[-1] == 0:
        c.pop()
    return c


def value(c: Coeffs, x: Fraction) -> Fraction:
    out = Fraction(0)
    for k in reversed(c):
        out = out * x + k
    return out


def _deriv(c: Coeffs) -> Coeffs:
    return _trim([k * c[k] for k in range(1, len(c))])


def _divmod(n: Coeffs, d: Coeffs) -> tuple[Coeffs, Coeffs]:
    n, q = list(n), [Fraction(0)] * max(1, len(n) - len(d) + 1)
    while len(n) >= len(d) and n:
        k, s = n[-1] / d[-1], len(n) - len(d)
        q[s] = k
        for i, x in enumerate(d):
            n[s + i] -= k * x
        n = _trim(n[:-1] if n[-1] == 0 else n)
    return _trim(q), n


def _gcd(x: Coeffs, y: Coeffs) -> Coeffs:
    while y:
        x, y = y, _divmod(x, y)[1]
    return [k / x[-1] for k in x] if x else x     # monic


def _squarefree_odd(e: Coeffs) -> Coeffs:
    """O = ∏ f_k over the odd k of Yun's factorisation e = c·∏ f_k^k (monic, square-free)."""
    out: Coeffs = [Fraction(1)]
    g = _gcd(e, _deriv(e))
    w = _divmod(e, g)[0]            # ∏ f_k: the square-free part
    k = 1
    while len(w) > 1:
        y = _gcd(w, g)
        f = _divmod(w, y)[0]        # f_k: the factors of multiplicity exactly k
        if k % 2 == 1:
            out = _mul(out, f)
        w, g, k = y, _divmod(g, y)[0], k + 1
    return [x / out[-1] for x in out]


def _mul(x: Coeffs, y: Coeffs) -> Coeffs:
    out = [Fraction(0)] * (len(x) + len(y) - 1)
    for i, p in enumerate(x):
        for j, q in enumerate(y):
            out[i + j] += p * q
    return out


def sturm(c: Coeffs) -> list[Coeffs]:
    chain = [c, _deriv(c)]
    while chain[-1]:
        r = _divmod(chain[-2], chain[-1])[1]
        if not r:
            break
        chain.append([-x for x in r])
    return [p for p in chain if p]


def _changes(signs: list[int]) -> int:
    s = [x for x in signs if x]
    return sum(1 for i in range(1, len(s)) if s[i] != s[i - 1])


def _sign(x: Fraction) -> int:
    return (x > 0) - (x < 0)


def changes_at(chain: list[Coeffs], x: Fraction | None) -> int:
    """Sign changes of the Sturm chain at ``x`` (None: +∞, the leading coefficients)."""
    return _changes([_sign(p[-1]) if x is None else _sign(value(p, x)) for p in chain])


def cauchy_bound(c: Coeffs) -> Fraction:
    """1 + max |c_i / c_n|: every real root lies strictly inside (−bound, bound)."""
    return 1 + max((abs(k / c[-1]) for k in c[:-1]), default=Fraction(0))


@dataclass(frozen=True)
class Decision:
    """``holds``: D ≥ 0 on [0, ∞); else ``v`` (≥ 0, exact) has D(v) < 0.  ``roots``: the
    roots in (0, ∞) of O (the odd-multiplicity part), ``e0``: E(0) of D = v^m·E."""

    holds: bool
    zeros_at_0: int
    e0: Fraction
    odd_part: Coeffs
    roots: int
    v: Fraction | None = None

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "holds": self.holds, "method": "Sturm sequence of the odd-multiplicity part",
            "zeros_at_0": self.zeros_at_0, "E(0)": _text(self.e0),
            "odd_part": [_text(x) for x in self.odd_part], "roots_in_(0,inf)": self.roots}
        if self.v is not None:
            out["v"] = _text(self.v)
        return out


def decide(D: Coeffs, max_steps: int = 100_000) -> Decision:
    """Whether D(v) ≥ 0 for every v ≥ 0, exactly; a rational v ≥ 0 with D(v) < 0 if not."""
    if not D:
        return Decision(True, 0, Fraction(0), [], 0)
    m = next(i for i, x in enumerate(D) if x != 0)
    E = D[m:]
    e0 = E[0]
    O = _squarefree_odd(E)
    chain = sturm(O) if len(O) > 1 else [O]
    roots = changes_at(chain, Fraction(0)) - changes_at(chain, None) if len(O) > 1 else 0
    if roots == 0 and e0 > 0:
        return Decision(True, m, e0, O, 0)
    return Decision(False, m, e0, O, roots, _negative_point(D, O, chain, e0, max_steps))


def _negative_point(D: Coeffs, O: Coeffs, chain: list[Coeffs], e0: Fraction,
                    max_steps: int) -> Fraction:
    """A rational v ≥ 0 with D(v) < 0, given that one exists."""
    if e0 < 0:
        return _near(D, Fraction(0), Fraction(1), max_steps, right_only=True)
    c0 = _sign(value(O, Fraction(0)))       # the sign of c·O at 0 is E(0)'s: positive
    bound = cauchy_bound(D)
    lo, hi = Fraction(0), bound
    if _sign(value(O, hi)) != c0:           # an odd number of sign changes: D(bound) < 0
        return _near(D, hi, bound, max_steps)
    for _ in range(max_steps):              # isolate O's first root in (lo, hi]
        mid = (lo + hi) / 2
        om = value(O, mid)
        if om == 0:
            return _near(D, mid, (hi - lo) / 2, max_steps)
        if changes_at(chain, lo) - changes_at(chain, mid) >= 1:
            hi = mid
            if _sign(om) != c0:             # past exactly the first sign change
                return _near(D, hi, hi - lo, max_steps)
        else:
            lo = mid
    raise AssertionError("internal: no negative point found within the step bound")


def _near(D: Coeffs, p: Fraction, h: Fraction, max_steps: int,
          right_only: bool = False) -> Fraction:
    """A point near ``p`` (within h, ≥ 0) where D < 0, given that D < 0 arbitrarily close."""
    if p >= 0 and value(D, p) < 0:
        return p
    for _ in range(max_steps):
        for x in (p + h,) if right_only else (p + h, p - h):
            if x >= 0 and value(D, x) < 0:
                return x
        h /= 2
    raise AssertionError("internal: no negative point found near a sign change")


def _text(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


# ------------------------------------------------------------ the lemma's verdict
def counterexample(lem: Lemma, at: Fraction) -> dict[str, Fraction]:
    """The point that breaks the margin lemma at speed ``at`` (where D(at) < 0): a = A,
    t = ε, d just above M(at) and d' the tightest the step allows."""
    assert lem.params is not None and lem.margin is not None
    P = {k: Fraction(x) for k, x in lem.params.items()}
    A, B, eps, V = P["A"], P["B"], P["eps"], P["V"]
    M = Fraction(evaluate(lem.margin, {"v": at}))
    C = 2 * B * value(coeffs(difference(lem)), at)       # 2B·(M − S)(at) < 0
    dd = M - C / (4 * B)
    return {**P, "v": at, "a": A, "t": eps, "d": dd,
            "d1": dd - (at * eps + A * eps * eps / 2) - V * eps}


def margin_certificate(lem: Lemma, fmt: str, dec: Decision | None = None) -> dict[str, Any]:
    """The certificate document of a margin lemma: its difference D(v) and the decision
    (the core re-derives both from the spec and compares, :func:`check_margin`);
    ``dec``: the decision of D when the caller has it already (it is not made twice)."""
    D = difference(lem)
    dec = dec if dec is not None else decide(coeffs(D))
    return {"format": fmt, "lemma": lem.id, "scope": lem.scope,
            "margin": {"difference": D.to_json(), "decision": dec.to_json(), "uses": list(USES),
                       "form": "M(v) - S(v) >= 0 for every v >= 0 gives the lemma from "
                               "L2c (d > M(v) >= S(v)); decided by a Sturm sequence"}}


def describe(values: Mapping[str, Fraction]) -> str:
    """A counterexample in words: A, B, eps, V, D_s, v, a, t and the distances."""
    names = [("A", "A"), ("B", "B"), ("eps", "eps"), ("V", "V"), ("Ds", "D_s"), ("v", "v"),
             ("a", "a"), ("t", "t"), ("d", "d"), ("d1", "d'")]
    return ", ".join(f"{label} = {values[k]}" for k, label in names if k in values)


__all__ = ["describe", "MARGIN_ID", "USES", "margin_term", "margin_lemma", "difference", "coeffs",
           "decide", "Decision", "counterexample", "margin_certificate", "reduction_failures",
           "sturm", "cauchy_bound", "value"]
