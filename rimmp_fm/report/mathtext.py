"""The braking lemmas' terms in mathematical notation (HTML: ·, ², ≥, ∧, ⇒).

Printed from the lemma terms rimmp-fm derives for the spec
(:mod:`rimmp_fm.check.braking`), not from the bundle's files.
"""
from __future__ import annotations

from fractions import Fraction
from html import escape
from typing import Any

_REL = {">=": "≥", ">": ">", "<=": "≤", "<": "<", "=": "="}
_NAMES = {"eps": "ε", "Ds": "D<sub>s</sub>", "d1": "d′", "xo": "x<sub>o</sub>",
          "yo": "y<sub>o</sub>"}
_SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")

_SUM, _PROD, _ATOM = 1, 2, 3


def Term_num(v: Fraction):
    from ..check.brakingterm import num
    return num(v)


def number(v: Fraction) -> str:
    v = Fraction(v)
    return str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"


def name(n: str) -> str:
    return _NAMES.get(n, escape(n))


def _term(t) -> tuple[str, int]:
    op = t.op
    if op == "sym":
        return name(str(t.name)), _ATOM
    if op == "num":
        v = Fraction(t.value or 0)
        return number(v), (_ATOM if v >= 0 and v.denominator == 1 else _PROD)
    if op == "+":
        terms = [_term(a)[0] for a in t.args]
        return " + ".join(terms).replace("+ −", "− "), _SUM
    if op == "-":
        if len(t.args) == 1:
            s, lvl = _term(t.args[0])
            return "−" + (s if lvl >= _PROD else f"({s})"), _PROD
        head = _term(t.args[0])[0]
        rest = [_wrap(_term(a), _PROD) for a in t.args[1:]]
        return " − ".join([head, *rest]), _SUM
    if op == "*":
        # x·x → x²
        flat: list[Any] = []            # (A·ε)·ε is A·ε·ε
        todo = list(t.args)
        while todo:
            a = todo.pop(0)
            if a.op == "*":
                todo[:0] = list(a.args)
            else:
                flat.append(a)
        coef = Fraction(1)              # a robot's numbers substituted: 2·1·1/4 is 1/2
        rest: list[Any] = []
        for a in flat:
            if a.op == "num":
                coef *= Fraction(a.value or 0)
            else:
                rest.append(a)
        if coef == 0 or not rest:
            return number(coef), (_ATOM if coef >= 0 and coef.denominator == 1 else _PROD)
        if coef != 1:
            rest.insert(0, Term_num(coef))
        parts: list[list[Any]] = []     # runs of one symbol become powers: ε·ε -> ε²
        for a in rest:
            if parts and a.op == "sym" and parts[-1][0] == a:
                parts[-1][1] += 1
            else:
                parts.append([a, 1])
        text = [_wrap(_term(a), _PROD) + (str(k).translate(_SUP) if k > 1 else "")
                for a, k in parts]
        return "·".join(text), (_ATOM if len(text) == 1 else _PROD)
    if op == "ite":
        c, a, b = t.args
        if c.op in (">=", ">") and b.op == "-" and len(b.args) == 1 and b.args[0] == a \
                and c.args[0] == a:       # |x| = ite(x >= 0, x, -x)
            return f"|{_term(a)[0]}|", _ATOM
        return f"(if {formula(c)} then {_term(a)[0]} else {_term(b)[0]})", _ATOM
    return formula(t), _ATOM


def _wrap(part: tuple[str, int], level: int) -> str:
    s, lvl = part
    return s if lvl >= level else f"({s})"


def term(t) -> str:
    return _term(t)[0]


def formula(f) -> str:
    op = f.op
    if op in _REL:
        return f"{term(f.args[0])} {_REL[op]} {term(f.args[1])}"
    if op == "and":
        return " ∧ ".join(_par(a) for a in f.args)
    if op == "or":
        return " ∨ ".join(_par(a) for a in f.args)
    if op == "not":
        return f"¬{_par(f.args[0])}"
    if op == "=>":
        return f"{_par(f.args[0])} ⇒ {_par(f.args[1])}"
    return term(f)


def _par(f) -> str:
    s = formula(f)
    return f"({s})" if f.op in ("and", "or", "=>") else s


def lemma_statement(lem) -> str:
    """``∀ vars. H₁ ∧ … ⇒ C`` with each hypothesis as the lemma states it."""
    hyps = " ∧ ".join(f'<span class="hyp" title="{escape(label)}">{_par(h)}</span>'
                      for label, h in lem.hypotheses)
    vs = ", ".join(name(v) for v in lem.variables)
    head = f"{hyps}<br><strong>⇒</strong> " if hyps else ""
    return f"∀ {vs}:  {head}{_par(lem.conclusion)}"


def values(point) -> str:
    return ", ".join(f"{name(k)} = {number(v)}" for k, v in point.items())


__all__ = ["term", "formula", "lemma_statement", "values", "number", "name"]
