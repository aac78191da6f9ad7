"""Parse spec files and formulas with the Lark grammar in ``grammar/rimmp.lark``.

:func:`parse_spec_text` gives the raw syntax tree (:mod:`.syntax`);
:func:`parse_formula_text` a formula of :mod:`rimmp_fm.logic.ast`.  Syntax
errors become :class:`~rimmp_fm.SpecError` with the position of the offending
token and a message naming what was expected.
"""
from __future__ import annotations

import dataclasses
import functools
from fractions import Fraction
from importlib import resources
from pathlib import Path

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import (UnexpectedCharacters, UnexpectedEOF, UnexpectedInput,
                             UnexpectedToken, VisitError)

from ..errors import SourcePos, SpecError, spec_error_at
from ..logic import ast as A
from . import syntax as S

_GRAMMAR = "rimmp.lark"


def _grammar_dir() -> Path:
    """The folder of the .lark files: the installed data package, else the repo's."""
    try:
        d = Path(str(resources.files("rimmp_fm.grammar")))
        if (d / _GRAMMAR).is_file():
            return d
    except (ModuleNotFoundError, TypeError):
        pass
    return Path(__file__).resolve().parents[2] / "grammar"


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    return Lark.open(str(_grammar_dir() / _GRAMMAR), parser="lalr", start=["start", "formula"],
                     propagate_positions=True, maybe_placeholders=False)


def _pos(x) -> SourcePos | None:
    if isinstance(x, Token):
        return SourcePos(x.line, x.column)
    meta = getattr(x, "meta", None)
    if meta is not None and not getattr(meta, "empty", True):
        return SourcePos(meta.line, meta.column)
    return getattr(x, "pos", None)


def _fraction(tok: Token) -> Fraction:
    return Fraction(str(tok))  # exact: Fraction("0.3") == 3/10


# ------------------------------------------------------------------ formulas
def _as_formula(x):
    """A node in formula position: a bare variable reference becomes a Prop."""
    if isinstance(x, A.Var):
        return A.Prop(x.name, x.primes, x.index, pos=x.pos)
    if isinstance(x, A.TERM_TYPES):
        raise spec_error_at(x.pos, "expected a formula, found an arithmetic term")
    return x


def _as_term(x):
    if isinstance(x, A.TERM_TYPES):
        return x
    raise spec_error_at(x.pos, "expected an arithmetic term, found a formula")


def _flatten(cls, left, right, pos):
    """``a & b & c`` is one n-ary node; a parenthesised ``(b & c)`` stays nested."""
    left, right = _as_formula(left), _as_formula(right)
    args = left.args if isinstance(left, cls) and getattr(left, "_chain", False) else (left,)
    node = cls(args + (right,), pos=pos)
    object.__setattr__(node, "_chain", True)
    return node


@v_args(meta=True, inline=True)
class _ToAst(Transformer):
    """Lark tree -> syntax/AST nodes."""

    # ---- formulas
    def number_lit(self, meta, tok):
        return A.Num(_fraction(tok), pos=_pos(tok))

    def true(self, meta):
        return A.BoolConst(True, pos=SourcePos(meta.line, meta.column))

    def false(self, meta):
        return A.BoolConst(False, pos=SourcePos(meta.line, meta.column))

    def last(self, meta):
        return A.Last(pos=SourcePos(meta.line, meta.column))

    def stay(self, meta):
        return A.Stay(pos=SourcePos(meta.line, meta.column))

    def inside(self, meta, name):
        return A.Inside(str(name), pos=SourcePos(meta.line, meta.column))

    def ref(self, meta, name, *rest):
        index = None
        primes = 0
        for t in rest:
            if t.type == "PRIME":
                primes += 1
            else:
                index = str(t)
        return A.Var(str(name), primes, index, pos=_pos(name))

    def neg(self, meta, x):
        x = _as_term(x)
        if isinstance(x, A.Num):
            return A.Num(-x.value, pos=SourcePos(meta.line, meta.column))
        return A.Neg(x, pos=SourcePos(meta.line, meta.column))

    def _arith(self, cls, meta, a, b):
        return cls(_as_term(a), _as_term(b), pos=_pos(a) or SourcePos(meta.line, meta.column))

    def add(self, meta, a, b):
        return self._arith(A.Add, meta, a, b)

    def sub(self, meta, a, b):
        return self._arith(A.Sub, meta, a, b)

    def mul(self, meta, a, b):
        return self._arith(A.Mul, meta, a, b)

    def div(self, meta, a, b):
        a, b = _as_term(a), _as_term(b)
        if not isinstance(b, A.Num):
            raise spec_error_at(_pos(b), "non-linear term: can only divide by a constant number")
        if b.value == 0:
            raise spec_error_at(_pos(b), "division by zero")
        if isinstance(a, A.Num):
            return A.Num(a.value / b.value, pos=_pos(a))
        return A.Mul(a, A.Num(1 / b.value, pos=_pos(b)), pos=_pos(a))

    def cmp(self, meta, a, op, b):
        return A.Cmp(str(op), _as_term(a), _as_term(b), pos=_pos(a))

    def member(self, meta, a, *values):
        return A.In(_as_term(a), tuple(_as_term(v) for v in values), pos=_pos(a))

    def not_(self, meta, x):
        return A.Not(_as_formula(x), pos=SourcePos(meta.line, meta.column))

    def _unary(self, cls, meta, x):
        return cls(_as_formula(x), pos=SourcePos(meta.line, meta.column))

    def next_(self, meta, x):
        return self._unary(A.Next, meta, x)

    def eventually(self, meta, x):
        return self._unary(A.Eventually, meta, x)

    def always(self, meta, x):
        return self._unary(A.Always, meta, x)

    def _binary(self, cls, meta, a, b):
        return cls(_as_formula(a), _as_formula(b), pos=SourcePos(meta.line, meta.column))

    def until(self, meta, a, b):
        return self._binary(A.Until, meta, a, b)

    def release(self, meta, a, b):
        return self._binary(A.Release, meta, a, b)

    def weak_until(self, meta, a, b):
        return self._binary(A.WeakUntil, meta, a, b)

    def implies(self, meta, a, b):
        return self._binary(A.Implies, meta, a, b)

    def iff(self, meta, a, b):
        return self._binary(A.Iff, meta, a, b)

    def paren(self, meta, x):
        # a fresh copy: a parenthesised chain is not extended by the operator outside
        return dataclasses.replace(x)

    def and_(self, meta, a, b):
        return _flatten(A.And, a, b, SourcePos(meta.line, meta.column))

    def or_(self, meta, a, b):
        return _flatten(A.Or, a, b, SourcePos(meta.line, meta.column))

    def forall(self, meta, var, set_name, body):
        return A.Quant("all", str(var), str(set_name), _as_formula(body),
                       pos=SourcePos(meta.line, meta.column))

    def exists(self, meta, var, set_name, body):
        return A.Quant("some", str(var), str(set_name), _as_formula(body),
                       pos=SourcePos(meta.line, meta.column))

    # ---- numbers and shapes
    def pos_number(self, meta, tok):
        return (_fraction(tok), _pos(tok))

    def neg_number(self, meta, tok):
        return (-_fraction(tok), SourcePos(meta.line, meta.column))

    def point(self, meta, x, y):
        return ((x[0], y[0]), SourcePos(meta.line, meta.column))

    def box(self, meta, x0, y0, x1, y1):
        return S.RawShape("box", ((x0[0], y0[0]), (x1[0], y1[0])), (x0[1], y0[1], x1[1], y1[1]),
                          pos=SourcePos(meta.line, meta.column))

    def polygon(self, meta, *points):
        return S.RawShape("polygon", tuple(p for p, _ in points), tuple(q for _, q in points),
                          pos=SourcePos(meta.line, meta.column))

    def workspace(self, meta, shape):
        return S.RawNamedShape("workspace", None, shape, pos=SourcePos(meta.line, meta.column))

    def obstacle(self, meta, name, shape):
        return S.RawNamedShape("obstacle", str(name), shape, pos=SourcePos(meta.line, meta.column),
                               name_pos=_pos(name))

    def region(self, meta, name, shape):
        return S.RawNamedShape("region", str(name), shape, pos=SourcePos(meta.line, meta.column),
                               name_pos=_pos(name))

    # ---- robots
    def controllable(self, meta):
        return True

    def env_robot(self, meta):
        return False

    def robot_body(self, meta, *attrs):
        return attrs

    def robot(self, meta, name, kind, attrs=()):
        return S.RawRobot(str(name), kind, tuple(attrs), pos=SourcePos(meta.line, meta.column),
                          name_pos=_pos(name))

    def _attr(self, name, meta, *nums):
        return S.RawAttr(name, tuple(n[0] for n in nums), pos=SourcePos(meta.line, meta.column))

    def radius(self, meta, *n):
        return self._attr("radius", meta, *n)

    def accel(self, meta, *n):
        return self._attr("accel", meta, *n)

    def speed(self, meta, *n):
        return self._attr("speed", meta, *n)

    def turn(self, meta, *n):
        return self._attr("turn", meta, *n)

    def delay(self, meta, *n):
        return self._attr("delay", meta, *n)

    def start_pose(self, meta, *n):
        return self._attr("start", meta, *n)

    def moving(self, meta, n):
        return S.RawMoving(n[0], pos=SourcePos(meta.line, meta.column))

    # ---- sets, types, tasks
    def name_list(self, meta, *names):
        return tuple((str(n), _pos(n)) for n in names)

    def set_decl(self, meta, name, elements):
        return S.RawSet(str(name), elements, pos=SourcePos(meta.line, meta.column), name_pos=_pos(name))

    def set_type(self, meta, name):
        return S.RawDomain(str(name), pos=_pos(name))

    def inline_set(self, meta, elements):
        return S.RawDomain(None, elements, pos=SourcePos(meta.line, meta.column))

    def bool_type(self, meta):
        return S.RawType("bool", pos=SourcePos(meta.line, meta.column))

    def real_type(self, meta):
        return S.RawType("real", pos=SourcePos(meta.line, meta.column))

    def int_range(self, meta, lo, hi):
        return S.RawType("int", lo=lo[0], hi=hi[0], pos=SourcePos(meta.line, meta.column))

    def param(self, meta, name, domain):
        return S.RawParam(str(name), domain, pos=_pos(name))

    def var_index(self, meta, name, domain):
        return S.RawParam(str(name), domain, pos=_pos(name))

    def var_decl(self, meta, name, *rest):
        index = rest[0] if len(rest) == 2 else None
        typ = rest[-1]
        if isinstance(typ, S.RawDomain):
            typ = S.RawType("enum", domain=typ, pos=typ.pos)
        return S.RawVar(str(name), index, typ, pos=_pos(name))

    def params(self, meta, *ps):
        return tuple(ps)

    def pre(self, meta, f):
        return ("pre", _as_formula(f))

    def eff(self, meta, f):
        return ("eff", _as_formula(f))

    def action(self, meta, name, *rest):
        params: tuple = ()
        pre = eff = None
        for r in rest:
            if isinstance(r, tuple) and r and r[0] == "pre":
                pre = r[1]
            elif isinstance(r, tuple) and r and r[0] == "eff":
                eff = r[1]
            else:
                params = r
        return S.RawAction(str(name), params, pre, eff, pos=_pos(name))

    def task(self, meta, name, robot, *items):
        return S.RawTask(str(name), str(robot),
                         tuple(i for i in items if isinstance(i, S.RawVar)),
                         tuple(i for i in items if isinstance(i, S.RawAction)),
                         pos=SourcePos(meta.line, meta.column), robot_pos=_pos(robot))

    # ---- clauses, problems, missions
    def _clause(self, kw, meta, f):
        f = _as_formula(f)
        return S.RawClause(kw, formula=f, pos=SourcePos(meta.line, meta.column), value_pos=_pos(f))

    def init(self, meta, f):
        return self._clause("init", meta, f)

    def goal(self, meta, f):
        return self._clause("goal", meta, f)

    def require(self, meta, f):
        return self._clause("require", meta, f)

    def assume(self, meta, f):
        return self._clause("assume", meta, f)

    def guarantee(self, meta, f):
        return self._clause("guarantee", meta, f)

    def horizon(self, meta, n):
        return S.RawClause("horizon", number=n[0], pos=SourcePos(meta.line, meta.column),
                           value_pos=n[1])

    def problem(self, meta, name, robot, task, *clauses):
        return S.RawProblem(str(name), str(robot), str(task), tuple(clauses),
                            pos=SourcePos(meta.line, meta.column), robot_pos=_pos(robot),
                            task_pos=_pos(task))

    def command(self, meta, name, *rest):
        params = rest[0] if len(rest) == 3 else ()
        guard, effect = rest[-2], rest[-1]
        return S.RawCommand(str(name), params, _as_formula(guard), _as_formula(effect),
                            pos=_pos(name))

    def system(self, meta, *commands):
        return S.RawBlock("system", None, tuple(commands), pos=SourcePos(meta.line, meta.column))

    def environment(self, meta, *rest):
        robot = None
        if rest and isinstance(rest[0], Token):
            robot, rest = rest[0], rest[1:]
        return S.RawBlock("environment", str(robot) if robot else None, tuple(rest),
                          pos=SourcePos(meta.line, meta.column), robot_pos=_pos(robot) if robot else None)

    def mission_for(self, meta, robot, task):
        return ("for", str(robot), str(task), _pos(robot), _pos(task))

    def mission(self, meta, *items):
        robot = task = None
        rpos = tpos = None
        if items and isinstance(items[0], tuple) and items[0][0] == "for":
            _, robot, task, rpos, tpos = items[0]
            items = items[1:]
        return S.RawMission(robot, task,
                            tuple(i for i in items if isinstance(i, S.RawVar)),
                            tuple(i for i in items if isinstance(i, S.RawClause)),
                            tuple(i for i in items if isinstance(i, S.RawBlock)),
                            pos=SourcePos(meta.line, meta.column), robot_pos=rpos, task_pos=tpos)

    def spec_header(self, meta, name):
        return (str(name), _pos(name))

    def start(self, meta, header, *items):
        return S.RawSpec(header[0], tuple(items), pos=header[1])


# --------------------------------------------------------------- errors
_TOKEN_TEXT = {
    "LPAR": "'('", "RPAR": "')'", "LSQB": "'['", "RSQB": "']'", "LBRACE": "'{'",
    "RBRACE": "'}'", "COMMA": "','", "COLON": "':'", "EQUAL": "'='", "NAME": "a name",
    "NUMBER": "a number", "PRIME": "\"'\"", "CMPOP": "a comparison", "MINUS": "'-'",
    "PLUS": "'+'", "STAR": "'*'", "SLASH": "'/'", "BANG": "'!'", "AMPERSAND": "'&'",
    "VBAR": "'|'", "$END": "end of input", "__ANON_0": "'..'",
}


def _describe_token(t: Token) -> str:
    if t.type == "$END":
        return "end of input"
    return f"'{t.value}'"


def _expected(names) -> str:
    out = []
    for n in sorted(names):
        if n in _TOKEN_TEXT:
            out.append(_TOKEN_TEXT[n])
            continue
        term = next((t for t in _parser().terminals if t.name == n), None)
        if term is not None and term.pattern.type == "str":
            out.append(f"'{term.pattern.value}'")
        else:
            out.append(n.lower())
    out = sorted(set(out))
    if len(out) > 8:
        return ", ".join(out[:8]) + ", …"
    return ", ".join(out)


def _syntax_error(e: UnexpectedInput, text: str) -> SpecError:
    if isinstance(e, UnexpectedToken):
        tok = e.token
        if tok.type == "$END":
            lines = text.splitlines() or [""]
            line, col = len(lines), len(lines[-1]) + 1
            return SpecError(f"unexpected end of input; expected {_expected(e.expected)}", line, col)
        return SpecError(f"unexpected {_describe_token(tok)}; expected {_expected(e.expected)}",
                         tok.line, tok.column)
    if isinstance(e, UnexpectedCharacters):
        ch = text[e.pos_in_stream] if 0 <= e.pos_in_stream < len(text) else "?"
        return SpecError(f"unexpected character {ch!r}", e.line, e.column)
    if isinstance(e, UnexpectedEOF):
        lines = text.splitlines() or [""]
        return SpecError("unexpected end of input", len(lines), len(lines[-1]) + 1)
    return SpecError(str(e), getattr(e, "line", None), getattr(e, "column", None))


def _parse(text: str, start: str):
    try:
        tree = _parser().parse(text, start=start)
    except UnexpectedInput as e:
        raise _syntax_error(e, text) from None
    try:
        return _ToAst().transform(tree)
    except VisitError as e:
        if isinstance(e.orig_exc, SpecError):
            raise e.orig_exc from None
        raise


def parse_spec_text(text: str, file: str | None = None) -> S.RawSpec:
    """The raw syntax tree of a spec file (raises SpecError on a syntax error)."""
    try:
        return _parse(text, "start")
    except SpecError as e:
        raise e.located(file, text)


def parse_formula_text(text: str, file: str | None = None):
    """A formula AST (not yet type checked); raises SpecError on syntax errors."""
    try:
        return _as_formula(_parse(text, "formula"))
    except SpecError as e:
        raise e.located(file, text)
