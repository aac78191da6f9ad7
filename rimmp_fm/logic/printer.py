"""Print formulas and terms in the spec language's concrete syntax.

``parse_formula(to_str(f)) == f`` for every formula the parser produces
(parenthesising exactly where precedence requires).  Printing is one
:func:`~rimmp_fm.logic.ast.fold`, so formulas of any depth print.
"""
from __future__ import annotations

from fractions import Fraction

from .._exact import decimal_str
from . import ast as A

# precedence levels, loosest first (quantifiers bind loosest of all)
_QUANT, _IFF, _IMP, _OR, _AND, _BIN, _UNARY, _ATOM = range(8)
_T_SUM, _T_PROD, _T_NEG, _T_ATOM = range(4)


def fmt_number(v: Fraction) -> str:
    """An exact rational as the language writes it: 3, 0.25 or 1/3 -> (1 / 3)."""
    v = Fraction(v)
    s = decimal_str(v)
    return s if s is not None else f"({v.numerator} / {v.denominator})"


def _ref(name: str, index: str | None, primes: int) -> str:
    base = name if index is None else f"{name}[{index}]"
    return base + "'" * primes


def _wrap(part: tuple[str, int], level: int) -> str:
    """A printed part, parenthesised if it binds more loosely than ``level`` needs."""
    s, own = part
    return s if own >= level else f"({s})"


def _render(root: A.Node) -> tuple[str, int]:
    """(text, own precedence level) of a term or formula, bottom-up (:func:`~.ast.fold`)."""
    return A.fold(root, _one)


def term_str(t: object, level: int = _T_SUM) -> str:
    if not isinstance(t, A.TERM_TYPES):
        raise TypeError(f"not a term: {t!r}")
    return _wrap(_render(t), level)


def to_str(f: object, level: int = _QUANT) -> str:
    """The concrete syntax of formula (or term) ``f``."""
    if isinstance(f, A.TERM_TYPES):
        return term_str(f)
    if not isinstance(f, A.Node):
        raise TypeError(f"not a formula: {f!r}")
    return _wrap(_render(f), level)


_Ops = tuple[tuple[type[A.Node], str], ...]
_UNARY_OPS: _Ops = ((A.Not, "!"), (A.Next, "X "), (A.Eventually, "F "), (A.Always, "G "))
_BINARY_TEMPORAL: _Ops = ((A.Until, "U"), (A.Release, "R"), (A.WeakUntil, "W"))


def _one(f: A.Node, k: tuple[tuple[str, int], ...]) -> tuple[str, int]:
    """Print node ``f`` from its children's printed parts ``k``."""
    # ---- terms (levels _T_*)
    if isinstance(f, A.Num):
        s = fmt_number(f.value)  # a non-decimal fraction comes parenthesised already
        return s, (_T_ATOM if f.value >= 0 or s.startswith("(") else _T_SUM)
    if isinstance(f, A.Sym):
        return f.name, _T_ATOM
    if isinstance(f, A.Var):
        return _ref(f.name, f.index, f.primes), _T_ATOM
    if isinstance(f, (A.Add, A.Sub)):
        op = "+" if isinstance(f, A.Add) else "-"
        return f"{_wrap(k[0], _T_SUM)} {op} {_wrap(k[1], _T_PROD)}", _T_SUM
    if isinstance(f, A.Mul):
        return f"{_wrap(k[0], _T_PROD)} * {_wrap(k[1], _T_NEG)}", _T_PROD
    if isinstance(f, A.Neg):
        return f"-{_wrap(k[0], _T_NEG)}", _T_ATOM
    # ---- formulas (levels _QUANT .. _ATOM)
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
        return f"{_wrap(k[0], _T_SUM)} {f.op} {_wrap(k[1], _T_SUM)}", _ATOM
    if isinstance(f, A.In):
        vals = ", ".join(_wrap(v, _T_SUM) for v in k[1:])
        return f"{_wrap(k[0], _T_SUM)} in {{{vals}}}", _ATOM
    for cls, op in _UNARY_OPS:
        if isinstance(f, cls):
            return op + _wrap(k[0], _UNARY), _UNARY
    for cls, op in _BINARY_TEMPORAL:
        if isinstance(f, cls):  # right-associative
            return f"{_wrap(k[0], _UNARY)} {op} {_wrap(k[1], _BIN)}", _BIN
    if isinstance(f, A.And):
        return " & ".join(_wrap(a, _BIN) for a in k), _AND
    if isinstance(f, A.Or):
        return " | ".join(_wrap(a, _AND) for a in k), _OR
    if isinstance(f, A.Implies):  # right-associative
        return f"{_wrap(k[0], _OR)} -> {_wrap(k[1], _IMP)}", _IMP
    if isinstance(f, A.Iff):  # left-associative
        return f"{_wrap(k[0], _IFF)} <-> {_wrap(k[1], _IMP)}", _IFF
    if isinstance(f, A.Quant):
        return f"{f.kind} {f.var} in {f.set_name}: {_wrap(k[0], _QUANT)}", _QUANT
    raise TypeError(f"cannot print {f!r}")
