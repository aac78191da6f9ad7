"""Print formulas and terms in the spec language's concrete syntax.

``parse_formula(to_str(f)) == f`` for every formula the parser produces
(parenthesising exactly where precedence requires).
"""
from __future__ import annotations

from fractions import Fraction

from . import ast as A

# precedence levels, loosest first (quantifiers bind loosest of all)
_QUANT, _IFF, _IMP, _OR, _AND, _BIN, _UNARY, _ATOM = range(8)
_T_SUM, _T_PROD, _T_NEG, _T_ATOM = range(4)


def fmt_number(v: Fraction) -> str:
    """An exact rational as the language writes it: 3, 0.25 or 1/3 -> (1/3)."""
    v = Fraction(v)
    if v.denominator == 1:
        return str(v.numerator)
    d = v.denominator
    # a finite decimal iff the denominator has no prime factors but 2 and 5
    while d % 2 == 0:
        d //= 2
    while d % 5 == 0:
        d //= 5
    if d == 1:
        sign = "-" if v < 0 else ""
        a = abs(v)
        digits = 0
        while (a * 10 ** digits).denominator != 1:
            digits += 1
        whole = int(a * 10 ** digits)
        s = str(whole).rjust(digits + 1, "0")
        return f"{sign}{s[:-digits]}.{s[-digits:]}"
    return f"({v.numerator} / {v.denominator})"


def _ref(name: str, index: str | None, primes: int) -> str:
    base = name if index is None else f"{name}[{index}]"
    return base + "'" * primes


def term_str(t, level: int = _T_SUM) -> str:
    if isinstance(t, A.Num):
        s = fmt_number(t.value)
        return s if t.value >= 0 or level <= _T_SUM else f"({s})"
    if isinstance(t, A.Sym):
        return t.name
    if isinstance(t, A.Var):
        return _ref(t.name, t.index, t.primes)
    if isinstance(t, (A.Add, A.Sub)):
        op = "+" if isinstance(t, A.Add) else "-"
        s = f"{term_str(t.left, _T_SUM)} {op} {term_str(t.right, _T_PROD)}"
        return s if level <= _T_SUM else f"({s})"
    if isinstance(t, A.Mul):
        s = f"{term_str(t.left, _T_PROD)} * {term_str(t.right, _T_NEG)}"
        return s if level <= _T_PROD else f"({s})"
    if isinstance(t, A.Neg):
        return f"-{term_str(t.arg, _T_NEG)}"
    raise TypeError(f"not a term: {t!r}")


def to_str(f, level: int = _QUANT) -> str:
    """The concrete syntax of formula (or term) ``f``."""
    if isinstance(f, A.TERM_TYPES):
        return term_str(f)
    s, own = _fmt(f)
    return s if own >= level else f"({s})"


def _fmt(f) -> tuple[str, int]:
    if isinstance(f, A.BoolConst):
        return ("true" if f.value else "false"), _ATOM
    if isinstance(f, A.Prop):
        return _ref(f.name, f.index, f.primes), _ATOM
    if isinstance(f, A.Last):
        return "last", _ATOM
    if isinstance(f, A.Stay):
        return "stay", _ATOM
    if isinstance(f, A.Inside):
        return f"inside({f.region})", _ATOM
    if isinstance(f, A.Cmp):
        return f"{term_str(f.left)} {f.op} {term_str(f.right)}", _ATOM
    if isinstance(f, A.In):
        vals = ", ".join(term_str(v) for v in f.values)
        return f"{term_str(f.term)} in {{{vals}}}", _ATOM
    if isinstance(f, A.Not):
        return "!" + to_str(f.arg, _UNARY), _UNARY
    for cls, op in ((A.Next, "X"), (A.Eventually, "F"), (A.Always, "G")):
        if isinstance(f, cls):
            return f"{op} {to_str(f.arg, _UNARY)}", _UNARY
    for cls, op in ((A.Until, "U"), (A.Release, "R"), (A.WeakUntil, "W")):
        if isinstance(f, cls):  # right-associative
            return f"{to_str(f.left, _UNARY)} {op} {to_str(f.right, _BIN)}", _BIN
    if isinstance(f, A.And):
        return " & ".join(to_str(a, _BIN) for a in f.args), _AND
    if isinstance(f, A.Or):
        return " | ".join(to_str(a, _AND) for a in f.args), _OR
    if isinstance(f, A.Implies):  # right-associative
        return f"{to_str(f.left, _OR)} -> {to_str(f.right, _IMP)}", _IMP
    if isinstance(f, A.Iff):  # left-associative
        return f"{to_str(f.left, _IFF)} <-> {to_str(f.right, _IMP)}", _IFF
    if isinstance(f, A.Quant):
        return f"{f.kind} {f.var} in {f.set_name}: {to_str(f.body, _QUANT)}", _QUANT
    raise TypeError(f"not a formula: {f!r}")
