"""Lark tree -> raw syntax nodes (:mod:`.syntax`): the spec half of the transformer."""
from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Any, cast

from lark import Token, v_args
from lark.tree import Meta

from ..errors import SourcePos
from ..logic import ast as A
from . import syntax as S
from .build_formula import (Expr, FormulaBuilder, Number, as_formula, at, formula_start, fraction,
                            pos_of)

if TYPE_CHECKING:
    from .margin import MarginTree

#: a vertex of a polygon and the position of its ``(``
Vertex = tuple[S.Point, SourcePos | None]
#: the elements of a set with their positions
Names = tuple[tuple[str, SourcePos | None], ...]


@v_args(meta=True, inline=True)
class SpecBuilder(FormulaBuilder["S.RawSpec | Expr"]):
    """Every rule of the grammar (``rimmp_fm/grammar/rimmp.lark``); positions point at names
    where there is one."""

    # ---- shapes
    def point(self, meta: Meta, x: Number, y: Number) -> Vertex:
        return ((x[0], y[0]), at(meta))

    def box(self, meta: Meta, x0: Number, y0: Number, x1: Number, y1: Number) -> S.RawShape:
        return S.RawShape("box", ((x0[0], y0[0]), (x1[0], y1[0])), (x0[1], y0[1], x1[1], y1[1]),
                          pos=at(meta))

    def polygon(self, meta: Meta, *points: Vertex) -> S.RawShape:
        return S.RawShape("polygon", tuple(p for p, _ in points), tuple(q for _, q in points),
                          pos=at(meta))

    def workspace(self, meta: Meta, shape: S.RawShape) -> S.RawNamedShape:
        return S.RawNamedShape("workspace", None, shape, pos=at(meta), name_pos=at(meta))

    def obstacle(self, meta: Meta, name: Token, shape: S.RawShape) -> S.RawNamedShape:
        return S.RawNamedShape("obstacle", str(name), shape, pos=at(meta), name_pos=pos_of(name))

    def region(self, meta: Meta, name: Token, shape: S.RawShape) -> S.RawNamedShape:
        return S.RawNamedShape("region", str(name), shape, pos=at(meta), name_pos=pos_of(name))

    # ---- robots
    def controllable(self, meta: Meta) -> bool:
        return True

    def env_robot(self, meta: Meta) -> bool:
        return False

    def robot_body(self, meta: Meta, *attrs: S.RawAttr) -> tuple[S.RawAttr, ...]:
        return attrs

    def robot(self, meta: Meta, name: Token, kind: bool,
              attrs: tuple[S.RawAttr, ...] = ()) -> S.RawRobot:
        return S.RawRobot(str(name), kind, tuple(attrs), pos=at(meta), name_pos=pos_of(name))

    @staticmethod
    def _attr(name: str, meta: Meta, nums: tuple[Number, ...]) -> S.RawAttr:
        return S.RawAttr(name, tuple(n[0] for n in nums), tuple(n[1] for n in nums), pos=at(meta))

    def radius(self, meta: Meta, *n: Number) -> S.RawAttr:
        return self._attr("radius", meta, n)

    def accel(self, meta: Meta, *n: Number) -> S.RawAttr:
        return self._attr("accel", meta, n)

    def speed(self, meta: Meta, *n: Number) -> S.RawAttr:
        return self._attr("speed", meta, n)

    def turn(self, meta: Meta, *n: Number) -> S.RawAttr:
        return self._attr("turn", meta, n)

    def delay(self, meta: Meta, *n: Number) -> S.RawAttr:
        return self._attr("delay", meta, n)

    def start_pose(self, meta: Meta, *n: Number) -> S.RawAttr:
        return self._attr("start", meta, n)

    # the supervisor margin: a small exact expression tree (lang/margin.py checks it)
    def supervisor_margin(self, meta: Meta, e: MarginTree) -> S.RawAttr:
        # the one value of a margin is its expression tree, not a number (lang/margin.py)
        return S.RawAttr("margin", cast("tuple[Fraction, ...]", (e,)), (at(meta),), pos=at(meta))

    def m_num(self, meta: Meta, tok: Token) -> tuple[str, Fraction, SourcePos | None]:
        return ("num", fraction(tok), pos_of(tok))

    def m_name(self, meta: Meta, tok: Token) -> tuple[str, str, SourcePos | None]:
        return ("name", str(tok), pos_of(tok))

    def m_add(self, meta: Meta, a: MarginTree, b: MarginTree) -> MarginTree:
        return ("+", a, b, at(meta))

    def m_sub(self, meta: Meta, a: MarginTree, b: MarginTree) -> MarginTree:
        return ("-", a, b, at(meta))

    def m_mul(self, meta: Meta, a: MarginTree, op: Token, b: MarginTree) -> MarginTree:
        return ("*", a, b, pos_of(op))

    def m_div(self, meta: Meta, a: MarginTree, b: MarginTree) -> MarginTree:
        return ("/", a, b, at(meta))

    def m_negate(self, meta: Meta, a: MarginTree) -> MarginTree:
        return ("neg", a, at(meta))

    def moving(self, meta: Meta, n: Number) -> S.RawMoving:
        return S.RawMoving(n[0], pos=at(meta), value_pos=n[1])

    # ---- sets, types, tasks
    def name_list(self, meta: Meta, *names: Token) -> Names:
        return tuple((str(n), pos_of(n)) for n in names)

    def set_decl(self, meta: Meta, name: Token, elements: Names) -> S.RawSet:
        return S.RawSet(str(name), elements, pos=at(meta), name_pos=pos_of(name))

    def set_type(self, meta: Meta, name: Token) -> S.RawDomain:
        return S.RawDomain(str(name), pos=pos_of(name))

    def inline_set(self, meta: Meta, elements: Names) -> S.RawDomain:
        return S.RawDomain(None, elements, pos=at(meta))

    def bool_type(self, meta: Meta) -> S.RawType:
        return S.RawType("bool", pos=at(meta))

    def real_type(self, meta: Meta) -> S.RawType:
        return S.RawType("real", pos=at(meta))

    def int_range(self, meta: Meta, lo: Number, hi: Number) -> S.RawType:
        return S.RawType("int", lo=lo[0], hi=hi[0], pos=at(meta), lo_pos=lo[1], hi_pos=hi[1])

    def param(self, meta: Meta, name: Token, domain: S.RawDomain) -> S.RawParam:
        return S.RawParam(str(name), domain, pos=pos_of(name))

    def var_index(self, meta: Meta, name: Token, domain: S.RawDomain) -> S.RawParam:
        return S.RawParam(str(name), domain, pos=pos_of(name))

    def var_decl(self, meta: Meta, name: Token, *rest: Any) -> S.RawVar:
        index = rest[0] if len(rest) == 2 else None
        typ = rest[-1]
        if isinstance(typ, S.RawDomain):
            typ = S.RawType("enum", domain=typ, pos=typ.pos)
        return S.RawVar(str(name), index, typ, pos=pos_of(name))

    def params(self, meta: Meta, *ps: S.RawParam) -> tuple[S.RawParam, ...]:
        return tuple(ps)

    def pre(self, meta: Meta, f: Expr) -> tuple[str, A.Formula]:
        return ("pre", as_formula(f))

    def eff(self, meta: Meta, f: Expr) -> tuple[str, A.Formula]:
        return ("eff", as_formula(f))

    def action(self, meta: Meta, name: Token, *rest: tuple[Any, ...]) -> S.RawAction:
        params: tuple[S.RawParam, ...] = ()
        pre: A.Formula | None = None
        eff: A.Formula | None = None
        for r in rest:
            if isinstance(r, tuple) and r and r[0] == "pre":
                pre = r[1]
            elif isinstance(r, tuple) and r and r[0] == "eff":
                eff = r[1]
            else:
                params = r
        return S.RawAction(str(name), params, pre, eff, pos=pos_of(name))

    def task(self, meta: Meta, name: Token, robot: Token, *items: object) -> S.RawTask:
        return S.RawTask(str(name), str(robot),
                         tuple(i for i in items if isinstance(i, S.RawVar)),
                         tuple(i for i in items if isinstance(i, S.RawAction)),
                         pos=at(meta), robot_pos=pos_of(robot), name_pos=pos_of(name))

    # ---- clauses, problems, missions
    def _clause(self, kw: str, meta: Meta, f: Expr) -> S.RawClause:
        f = as_formula(f)
        return S.RawClause(kw, formula=f, pos=at(meta), value_pos=formula_start(f) or at(meta))

    def init(self, meta: Meta, f: Expr) -> S.RawClause:
        return self._clause("init", meta, f)

    def goal(self, meta: Meta, f: Expr) -> S.RawClause:
        return self._clause("goal", meta, f)

    def require(self, meta: Meta, f: Expr) -> S.RawClause:
        return self._clause("require", meta, f)

    def assume(self, meta: Meta, f: Expr) -> S.RawClause:
        return self._clause("assume", meta, f)

    def guarantee(self, meta: Meta, f: Expr) -> S.RawClause:
        return self._clause("guarantee", meta, f)

    def horizon(self, meta: Meta, n: Number) -> S.RawClause:
        return S.RawClause("horizon", number=n[0], pos=at(meta), value_pos=n[1])

    def reads(self, meta: Meta, word: Token) -> S.RawClause:
        return S.RawClause("reads", word=str(word), pos=at(meta), value_pos=pos_of(word))

    def problem(self, meta: Meta, name: Token, robot: Token, task: Token,
                *clauses: S.RawClause) -> S.RawProblem:
        return S.RawProblem(str(name), str(robot), str(task), tuple(clauses),
                            pos=at(meta), robot_pos=pos_of(robot), task_pos=pos_of(task),
                            name_pos=pos_of(name))

    def command(self, meta: Meta, name: Token, *rest: Any) -> S.RawCommand:
        params = rest[0] if len(rest) == 3 else ()
        guard, effect = rest[-2], rest[-1]
        return S.RawCommand(str(name), params, as_formula(guard), as_formula(effect),
                            pos=pos_of(name))

    def system(self, meta: Meta, *commands: S.RawCommand) -> S.RawBlock:
        return S.RawBlock("system", None, tuple(commands), pos=at(meta))

    def environment(self, meta: Meta, *rest: Any) -> S.RawBlock:
        robot = None
        if rest and isinstance(rest[0], Token):
            robot, rest = rest[0], rest[1:]
        return S.RawBlock("environment", str(robot) if robot else None, tuple(rest),
                          pos=at(meta), robot_pos=pos_of(robot) if robot else None)

    def mission_for(self, meta: Meta, robot: Token, task: Token
                    ) -> tuple[str, str, str, SourcePos | None, SourcePos | None]:
        return ("for", str(robot), str(task), pos_of(robot), pos_of(task))

    def mission(self, meta: Meta, *items: object) -> S.RawMission:
        robot = task = None
        rpos = tpos = None
        if items and isinstance(items[0], tuple) and items[0][0] == "for":
            _, robot, task, rpos, tpos = items[0]
            items = items[1:]
        return S.RawMission(robot, task,
                            tuple(i for i in items if isinstance(i, S.RawVar)),
                            tuple(i for i in items if isinstance(i, S.RawClause)),
                            tuple(i for i in items if isinstance(i, S.RawBlock)),
                            pos=at(meta), robot_pos=rpos, task_pos=tpos)

    def spec_header(self, meta: Meta, name: Token) -> tuple[str, SourcePos | None]:
        return (str(name), pos_of(name))

    def start(self, meta: Meta, header: tuple[str, SourcePos | None], *items: object) -> S.RawSpec:
        return S.RawSpec(header[0], tuple(items), pos=header[1], aux_pos=self.aux_pos)
