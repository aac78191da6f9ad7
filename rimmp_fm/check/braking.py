"""The arithmetic proof obligations of the braking invariant (DESIGN.md "Braking invariant").

The supervisor of seed Def. 7 (with the −A typo fixed to −B) lets the local
planner pick any a ∈ [−B, A] while ``safe ≡ d∞(p, O) > S(v)`` and brakes with
a = −B otherwise; the inductive invariant is the ∞-norm one of Mitsch et al.
(IJRR 2017, Thm. 2; RSS 2013, Thm. 1), read per obstacle point (xo, yo):

    J ≡ v ≥ 0 ∧ (v > 0 → |x − xo| > s(v) ∨ |y − yo| > s(v)),
    s(v) = v²/(2B) + V·v/B + D_s,
    S(v) = s(v) + (A/B + 1)(A·ε²/2 + ε(v + V))      (= the seed's Def. 7 margin).

Over one control cycle of length t ≤ ε with constant a, on each axis the robot
moves at most v·t + a·t²/2 (while v + a·τ ≥ 0) and the obstacle at most V·t;
those bounds are the differential cuts of the proof (recorded in
:data:`RECORDED_STEPS`, not machine-checked).  What *is* machine-checked is
the arithmetic: each :class:`Lemma` is ``∀x. H(x) → C(x)``, emitted as the
unsatisfiability of H ∧ ¬C (QF_NRA; every symbol is implicitly universal).

Every inequality ``e > s(u)`` is written multiplied by 2B > 0 (an
equivalence), ``2B·e > u² + 2V·u + 2B·D_s``, so no lemma divides by a
variable: solvers treat x/B with B symbolic as a partial function, and cvc5
then gives up.  L2 (the accelerate branch) is split by two cuts, L2a and L2b,
whose conclusions are hypotheses of L2c; without them cvc5 does not decide L2
(z3 does).  :func:`braking_lemmas` gives the universal set (parameters are
symbols, with A ≥ 0, B > 0, ε > 0, V ≥ 0, D_s ≥ 0) or its instance for one
robot (parameters are the robot's exact numbers).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from fractions import Fraction
from typing import Any, Mapping

from .brakingterm import (Term, abs_, and_, eq, evaluate, ge, gt, implies, le, num, num_text,
                          or_, sym, symbols, to_smt2)

PARAMS = ("A", "B", "eps", "V", "Ds")

#: The proof steps that are not arithmetic: recorded, not machine-checked.
RECORDED_STEPS = [
    {"step": "loop invariant",
     "text": "J holds initially (every robot starts at rest, v = 0) and every control cycle "
             "(supervisor; plant) preserves it: the [*] induction rule of dL with invariant J "
             "(Mitsch et al., IJRR 2017, Thm. 2).",
     "status": "recorded, not machine-checked"},
    {"step": "differential cuts (dC, dI)",
     "text": "along x' = v cos θ, y' = v sin θ, v' = a, t' = 1 & v >= 0 ∧ t <= ε, and an obstacle "
             "point with ‖(xo', yo')‖ <= V: v = v0 + a t, |x - x0| <= v0 t + a t²/2, |y - y0| <= "
             "v0 t + a t²/2, |xo - xo0| <= V t, |yo - yo0| <= V t (each by differential "
             "induction; |cos θ|, |sin θ| <= 1).",
     "status": "recorded, not machine-checked"},
    {"step": "differential weakening (dW)",
     "text": "after the cuts, J after the cycle follows from the evolution domain and the cuts by "
             "first-order real arithmetic: lemmas L2a-L2d (accelerate) and L3, L3b (brake).",
     "status": "recorded, not machine-checked"},
    {"step": "∞-norm case split",
     "text": "d∞(p, O) > S(v) means |x - xo| > S(v) or |y - yo| > S(v) for the obstacle point in "
             "question; each axis is the 1-D argument of L2c / L3 with d the distance on that axis "
             "(L2d bounds it after the step); d∞ is a minimum over O's points, so the argument is "
             "per point.",
     "status": "recorded, not machine-checked"},
    {"step": "composition of L2",
     "text": "L2c takes the conclusions of L2a and L2b (proved for all values) as hypotheses, so "
             "∀(H → L2a) ∧ ∀L2b ∧ ∀(H ∧ L2a ∧ L2b → C) gives ∀(H → C): modus ponens.",
     "status": "recorded, not machine-checked"},
]


@dataclass(frozen=True)
class Lemma:
    """``∀ variables. hypotheses → conclusion`` with a witness of the hypotheses."""

    id: str
    title: str
    statement: str
    hypotheses: tuple[tuple[str, Term], ...]   # (label, term)
    conclusion: Term
    witness: Mapping[str, Fraction]             # a point where every hypothesis holds
    scope: str = "universal"                    # "universal" | "robot R1"
    params: Mapping[str, Fraction] | None = None
    uses: tuple[str, ...] = ()                  # lemmas whose conclusions are hypotheses here
    expect: str = "unsat"                       # the answer to H ∧ ¬C ("sat" for a false variant)
    margin: Term | None = field(default=None, compare=False)   # M(v) of a custom margin lemma

    @property
    def variables(self) -> list[str]:
        return list(self._variables)

    @cached_property
    def _variables(self) -> tuple[str, ...]:
        # asked for by every goal, file and check of the lemma: its terms walked once
        names: set[str] = set()
        for _, h in self.hypotheses:
            names |= symbols(h)
        names |= symbols(self.conclusion)
        order = [p for p in PARAMS if p in names]
        return tuple(order + sorted(names - set(order)))

    def smt2(self) -> str:
        """The lemma as an SMT-LIB2 script with two checks: the witness (expect sat:
        the hypotheses are consistent, the lemma is not vacuous), then H ∧ ¬C."""
        lines = [f"; rimmp-fm braking-invariant lemma {self.id} ({self.scope}): {self.title}"]
        lines += [f"; {row}" for row in self.statement.splitlines()]
        if self.params:
            lines.append("; parameters: " + ", ".join(f"{k} = {v}" for k, v in self.params.items()))
        if self.uses:
            lines.append(f"; cut: the conclusions of {', '.join(self.uses)} are hypotheses here")
        lines += ["; check 1 (expect sat): the hypotheses hold at the witness",
                  f"; check 2 (expect {self.expect}): hypotheses and the negated conclusion",
                  "(set-info :smt-lib-version 2.6)", "(set-logic QF_NRA)"]
        names = self.variables
        lines += [f"(declare-fun {v} () Real)" for v in names]
        for label, h in self.hypotheses:
            lines.append(f"(assert {to_smt2(h)}) ; {label}")
        lines.append("(push 1)")
        lines.append("(assert (and " + " ".join(f"(= {v} {num_text(self.witness[v])})"
                                                for v in names) + "))")
        lines += ["(check-sat)", "(pop 1)", f"(assert (not {to_smt2(self.conclusion)}))",
                  "(check-sat)", "(exit)"]
        return "\n".join(lines) + "\n"

    def holds_at(self, point: Mapping[str, Fraction]) -> bool:
        """H(point) → C(point), exactly (for the sampling tests)."""
        return (not all(evaluate(h, point) for _, h in self.hypotheses)
                or bool(evaluate(self.conclusion, point)))


# ------------------------------------------------------------ the polynomials
class _P:
    """The symbols and the doubled stopping distances 2B·s(u), 2B·S(u)."""

    def __init__(self, values: Mapping[str, Fraction] | None):
        self.values = dict(values or {})
        self.A, self.B, self.eps, self.V, self.Ds = (self._param(x) for x in PARAMS)

    def _param(self, name: str) -> Term:
        return num(self.values[name]) if name in self.values else sym(name)

    def sB(self, u: Term) -> Term:      # 2B·s(u) = u² + 2V·u + 2B·D_s
        return u * u + 2 * self.V * u + 2 * self.B * self.Ds

    def QB(self, u: Term) -> Term:      # 2B·(S(u) − s(u)) = (A + B)(A·ε² + 2ε(u + V))
        return (self.A + self.B) * (self.A * self.eps * self.eps + 2 * self.eps * (u + self.V))

    def SB(self, u: Term) -> Term:      # 2B·S(u)
        return self.sB(u) + self.QB(u)

    def assumptions(self) -> list[tuple[str, Term]]:
        A, B, eps, V, Ds = self.A, self.B, self.eps, self.V, self.Ds
        return [("A >= 0", ge(A, 0)), ("B > 0", gt(B, 0)), ("eps > 0", gt(eps, 0)),
                ("V >= 0", ge(V, 0)), ("Ds >= 0", ge(Ds, 0))]

    def val(self, t: Term, point: Mapping[str, Fraction]) -> Fraction:
        x = evaluate(t, {**self.values, **point})
        assert not isinstance(x, bool), "internal: a formula where a number was expected"
        return x


v, a, t, d, d1 = sym("v"), sym("a"), sym("t"), sym("d"), sym("d1")
dx, dy, n = sym("dx"), sym("dy"), sym("n")
UNIVERSAL_POINT = {"A": Fraction(1, 2), "B": Fraction(1), "eps": Fraction(1, 10),
                   "V": Fraction(4, 5), "Ds": Fraction(3, 10)}


def _accel_margin(p: _P) -> Term:     # L2a's conclusion
    return le((p.B + a) * (a * t * t + 2 * t * (v + p.V)), p.QB(v))


def _accel_identity(p: _P) -> Term:   # L2b's conclusion
    return eq(p.B * (2 * v * t + a * t * t + 2 * p.V * t) + p.sB(v + a * t),
              p.sB(v) + (p.B + a) * (a * t * t + 2 * t * (v + p.V)))


def _invariant_axes(p: _P) -> Term:   # |dx| > s(v) ∨ |dy| > s(v), times 2B
    return or_(gt(2 * p.B * abs_(dx), p.sB(v)), gt(2 * p.B * abs_(dy), p.sB(v)))


def _norm(p: _P) -> list[tuple[str, Term]]:
    return [("n = ‖(dx, dy)‖₂", and_(ge(n, 0), eq(n * n, dx * dx + dy * dy)))]


def _lemmas(p: _P) -> list[dict[str, Any]]:
    """The lemma table: id, title, statement, hypotheses, conclusion, witness builder."""
    P = p.assumptions()
    acc = [("v >= 0", ge(v, 0)), ("-B <= a <= A", and_(le(-p.B, a), le(a, p.A))),
           ("0 <= t <= eps", and_(le(0, t), le(t, p.eps)))]
    def s_at(u: Term, pt: Mapping[str, Fraction]) -> Fraction:
        return p.val(p.sB(u), pt) / (2 * p.val(p.B, pt))

    def S_at(u: Term, pt: Mapping[str, Fraction]) -> Fraction:
        return p.val(p.SB(u), pt) / (2 * p.val(p.B, pt))
    z = {"v": Fraction(0), "a": Fraction(0), "t": Fraction(0)}
    return [
        dict(id="L0_seed_margin", title="S(v) is the seed's Def. 7 margin",
             statement="2B·S(v) = 2B·(v²/(2B) + V(ε + (v + Aε)/B) + (A/B + 1)(A ε²/2 + ε v)\n"
                       "+ D_s) (a polynomial identity: the margin of DESIGN.md is the seed's).",
             hyps=[], concl=eq(p.SB(v), v * v + 2 * p.B * p.V * p.eps + 2 * p.V * (v + p.A * p.eps)
                                + (p.A + p.B) * (p.A * p.eps * p.eps + 2 * p.eps * v)
                                + 2 * p.B * p.Ds),
             wit=lambda pt: dict(z)),
        dict(id="L1_margin", title="S(v) >= s(v) >= D_s",
             statement="The supervisor's margin S(v) dominates the stopping distance s(v),\n"
                       "which dominates the robot radius D_s (all times 2B > 0).",
             hyps=P + [("v >= 0", ge(v, 0))],
             concl=and_(ge(p.SB(v), p.sB(v)), ge(p.sB(v), 2 * p.B * p.Ds)),
             wit=lambda pt: dict(z)),
        dict(id="L2a_accel_margin", title="cut: the margin covers one cycle of any a in [-B, A]",
             statement="(B + a)(a t² + 2t(v + V)) <= (A + B)(A ε² + 2ε(v + V)) for a in [-B, A],\n"
                       "0 <= t <= ε: the distance used up by one cycle, doubled times B.",
             hyps=P + acc, concl=_accel_margin(p), wit=lambda pt: dict(z)),
        dict(id="L2b_accel_identity", title="cut: the stopping distance after a cycle",
             statement="2B·(v t + a t²/2 + V t) + 2B·s(v + a t)\n"
                       "= 2B·s(v) + (B + a)(a t² + 2t(v + V)) (a polynomial identity).",
             hyps=[], concl=_accel_identity(p), wit=lambda pt: dict(z)),
        dict(id="L2c_accel_step", title="accelerate branch: d > S(v) gives d' > s(v + a t)",
             statement="If d > S(v) (the safe guard on one axis), a in [-B, A], 0 <= t <= ε,\n"
                       "v + a t >= 0 and d' >= d - (v t + a t²/2) - V t, then d' > s(v + a t).",
             hyps=P + acc + [("v + a t >= 0", ge(v + a * t, 0)),
                             ("d > S(v)", gt(2 * p.B * d, p.SB(v))),
                             ("d' >= d - (v t + a t²/2) - V t",
                              ge(2 * d1, 2 * d - (2 * v * t + a * t * t) - 2 * p.V * t)),
                             ("L2a", _accel_margin(p)), ("L2b", _accel_identity(p))],
             concl=gt(2 * p.B * d1, p.sB(v + a * t)), uses=("L2a_accel_margin",
                                                            "L2b_accel_identity"),
             wit=lambda pt: {**z, "d": S_at(num(0), pt) + 1, "d1": S_at(num(0), pt) + 1}),
        dict(id="L2d_axis", title="per-axis distance after a step (triangle inequality)",
             statement="If the robot moves at most m and the obstacle at most k along an axis,\n"
                       "the distance on that axis shrinks by at most m + k.",
             hyps=[("|x1 - x| <= m", le(abs_(sym("x1") - sym("x")), sym("m"))),
                   ("|xo1 - xo| <= k", le(abs_(sym("xo1") - sym("xo")), sym("k")))],
             concl=ge(abs_(sym("x1") - sym("xo1")),
                      abs_(sym("x") - sym("xo")) - sym("m") - sym("k")),
             wit=lambda pt: {q: Fraction(0) for q in ("x", "x1", "xo", "xo1", "m", "k")},
             universal_only=True),
        dict(id="L3_brake_step", title="braking branch: d > s(v) gives d' > s(v - B t)",
             statement="With a = -B, 0 <= t <= v/B: if d > s(v) and\n"
                       "d' >= d - (v t - B t²/2) - V t, then d' > s(v - B t)\n"
                       "(s shrinks exactly by the distance lost).",
             hyps=P + [("v >= 0", ge(v, 0)), ("t >= 0", ge(t, 0)),
                       ("v - B t >= 0", ge(v - p.B * t, 0)),
                       ("d > s(v)", gt(2 * p.B * d, p.sB(v))),
                       ("d' >= d - (v t - B t²/2) - V t",
                        ge(2 * d1, 2 * d - (2 * v * t - p.B * t * t) - 2 * p.V * t))],
             concl=gt(2 * p.B * d1, p.sB(v - p.B * t)),
             wit=lambda pt: {"v": Fraction(1), "t": Fraction(0),
                             "d": s_at(num(1), pt) + 1, "d1": s_at(num(1), pt) + 1}),
        dict(id="L3b_brake_stopped", title="braking at rest keeps the robot at rest",
             statement="With v = 0 the evolution domain v - B t >= 0 allows only t = 0.",
             hyps=[("B > 0", gt(p.B, 0)), ("v = 0", eq(v, 0)), ("t >= 0", ge(t, 0)),
                   ("v - B t >= 0", ge(v - p.B * t, 0))],
             concl=and_(eq(t, 0), eq(v - p.B * t, 0)), wit=lambda pt: dict(z)),
        dict(id="L4_no_collision", title="J with v > 0 keeps the obstacle point off the robot",
             statement="If v > 0 and |dx| > s(v) or |dy| > s(v), the ∞-distance exceeds D_s\n"
                       "and so does the Euclidean one: no obstacle point is in the robot's disc.",
             hyps=P + [("v > 0", gt(v, 0)), ("J, v > 0 case", _invariant_axes(p))] + _norm(p),
             concl=and_(or_(gt(abs_(dx), p.Ds), gt(abs_(dy), p.Ds)), gt(n, p.Ds)),
             wit=lambda pt: {"v": Fraction(1, 2), **_far(s_at(num(Fraction(1, 2)), pt))}),
        dict(id="L5_passive_safety", title="J implies the seed's Euclidean φ_pf (Lemma 3)",
             statement="v >= 0 ∧ (v > 0 → |dx| > s(v) ∨ |dy| > s(v)) implies\n"
                       "v = 0 ∨ ‖(dx, dy)‖₂ > s(v), since ‖·‖₂ >= ‖·‖∞.",
             hyps=P + [("v >= 0", ge(v, 0)), ("J", implies(gt(v, 0), _invariant_axes(p)))]
             + _norm(p),
             concl=or_(eq(v, 0), gt(2 * p.B * n, p.sB(v))),
             wit=lambda pt: {"v": Fraction(1, 2), **_far(s_at(num(Fraction(1, 2)), pt))}),
        dict(id="L6a_dI_heading", title="dI side condition: the robot moves at most v per time",
             statement="With the heading a unit vector (dx² + dy² = 1) and v >= 0,\n"
                       "|v·dx| <= v and |v·dy| <= v: the cut |x - x0| <= v0 t + a t²/2 holds.",
             hyps=[("v >= 0", ge(v, 0)), ("dx² + dy² = 1", eq(dx * dx + dy * dy, 1))],
             concl=and_(le(v * dx, v), le(-(v * dx), v), le(v * dy, v), le(-(v * dy), v)),
             wit=lambda pt: {"v": Fraction(1), "dx": Fraction(3, 5), "dy": Fraction(4, 5)},
             universal_only=True),
        dict(id="L6b_dI_obstacle", title="dI side condition: an obstacle moves at most V per time",
             statement="With V >= 0 and dxo² + dyo² <= V², |dxo| <= V and |dyo| <= V:\n"
                       "the cuts |xo - xo0| <= V t and |yo - yo0| <= V t hold.",
             hyps=[("V >= 0", ge(p.V, 0)),
                   ("dxo² + dyo² <= V²", le(sym("dxo") * sym("dxo") + sym("dyo") * sym("dyo"),
                                            p.V * p.V))],
             concl=and_(le(sym("dxo"), p.V), le(-sym("dxo"), p.V), le(sym("dyo"), p.V),
                        le(-sym("dyo"), p.V)),
             wit=lambda pt: {"dxo": Fraction(0), "dyo": Fraction(0)}, universal_only=True),
        dict(id="L6c_dI_norm", title="dI: the heading stays a unit vector",
             statement="Along dx' = -w dy, dy' = w dx: (dx² + dy²)' = 2dx(-w dy) + 2dy(w dx) = 0\n"
                       "(a polynomial identity), so dx² + dy² = 1 is invariant.",
             hyps=[], concl=eq(2 * dx * (-(sym("w") * dy)) + 2 * dy * (sym("w") * dx), 0),
             wit=lambda pt: {"dx": Fraction(1), "dy": Fraction(0), "w": Fraction(0)},
             universal_only=True),
        dict(id="L6d_norm_square", title="the step n > D_s gives n² > D_s² (the postcondition)",
             statement="With D_s >= 0 and n > D_s, n² > D_s²: L4's ‖(dx, dy)‖₂ > D_s is the\n"
                       "archive's postcondition (x - xo)² + (y - yo)² > Ds².",
             hyps=[("Ds >= 0", ge(p.Ds, 0)), ("n > Ds", gt(n, p.Ds))],
             concl=gt(n * n, p.Ds * p.Ds),
             wit=lambda pt: {"n": pt["Ds"] + 1}, universal_only=True),
    ]


def _far(s: Fraction) -> dict[str, Fraction]:
    """dx, dy, n = 3k, 4k, 5k with 3k > s: a rational point with its exact norm."""
    k = Fraction(int(s) + 1)
    return {"dx": 3 * k, "dy": 4 * k, "n": 5 * k}


def braking_lemmas(params: Mapping[str, Fraction] | None = None,
                   scope: str = "universal") -> list[Lemma]:
    """The braking-invariant lemmas, universal (``params`` None) or instantiated."""
    p = _P(params)
    out = []
    for row in _lemmas(p):
        if params is not None and row.get("universal_only"):
            continue
        at = {**UNIVERSAL_POINT, **p.values} if params is None else p.values
        lem = Lemma(row["id"], row["title"], row["statement"], tuple(row["hyps"]), row["concl"],
                    {}, scope, dict(params) if params is not None else None, row.get("uses", ()))
        point = {**at, **row["wit"](at)}
        names = set(lem.variables)        # walks every term: once per lemma, not per key
        out.append(_with_witness(lem, {k: Fraction(x) for k, x in point.items()
                                       if k in names}))
    return out


def _with_witness(lem: Lemma, witness: Mapping[str, Fraction]) -> Lemma:
    missing = [x for x in lem.variables if x not in witness]
    if missing or not all(evaluate(h, witness) for _, h in lem.hypotheses):
        raise AssertionError(f"internal: bad witness for {lem.id} (missing {missing})")
    return replace(lem, witness=dict(witness))


def robot_params(spec: Any, robot: Any) -> tuple[dict[str, Fraction] | None, str | None]:
    """(A, B, ε, V, D_s) of a controllable robot, or (None, why the lemmas do not apply)."""
    if robot.accel is None or robot.delay is None:
        return None, f"robot {robot.name} declares no {'accel' if robot.accel is None else 'delay'}"
    vals = {"A": Fraction(robot.max_accel), "B": Fraction(robot.braking),
            "eps": Fraction(robot.delay),
            "V": Fraction(spec.moving_obstacle_speed or 0), "Ds": Fraction(robot.radius or 0)}
    bad = [f"{k} = {x}" for k, x, ok in (("A", vals["A"], vals["A"] >= 0),
                                          ("B", vals["B"], vals["B"] > 0),
                                          ("eps", vals["eps"], vals["eps"] > 0)) if not ok]
    if bad:
        return None, (f"robot {robot.name} has {', '.join(bad)}: the invariant needs A >= 0, "
                      "B > 0, eps > 0")
    return vals, None


def stopping_distances(params: Mapping[str, Fraction], speed: Fraction) -> dict[str, Fraction]:
    """s(v) and S(v) at one speed, exactly (for the README)."""
    p = _P(params)
    B = params["B"]
    u = num(speed)
    return {"s": p.val(p.sB(u), {}) / (2 * B), "S": p.val(p.SB(u), {}) / (2 * B)}


# ------------------------------------------------------------ deliberately false variants
def false_brake_with_A(params: Mapping[str, Fraction] | None = None) -> Lemma:
    """The seed's typo: braking with a = −A instead of −B, when A < B.  FALSE
    (a solver finds H ∧ ¬C satisfiable); used by the tests, never in a bundle."""
    p = _P(params)
    hyps = p.assumptions() + [("A < B", gt(p.B, p.A)), ("A > 0", gt(p.A, 0)),
                              ("v >= 0", ge(v, 0)), ("t >= 0", ge(t, 0)),
                              ("v - A t >= 0", ge(v - p.A * t, 0)),
                              ("d > s(v)", gt(2 * p.B * d, p.sB(v))),
                              ("d' >= d - (v t - A t²/2) - V t",
                               ge(2 * d1, 2 * d - (2 * v * t - p.A * t * t) - 2 * p.V * t))]
    lem = Lemma("F3_brake_with_A", "FALSE: braking with -A (the seed's typo)",
                "With a = -A < B in magnitude the stopping distance s is not reached in time.",
                tuple(hyps), gt(2 * p.B * d1, p.sB(v - p.A * t)), {},
                "universal" if params is None else "instance",
                dict(params) if params else None, (), "sat")
    base = dict(UNIVERSAL_POINT) if params is None else dict(params)
    s1 = p.val(p.sB(num(1)), base) / (2 * base["B"])
    return _with_witness(lem, {k: x for k, x in {**base, "v": Fraction(1), "t": Fraction(0),
                                                  "d": s1 + 1, "d1": s1 + 1}.items()
                               if k in lem.variables})


__all__ = ["Lemma", "braking_lemmas", "robot_params", "stopping_distances",
           "false_brake_with_A", "RECORDED_STEPS", "PARAMS"]
