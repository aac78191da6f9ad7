"""Lark tree -> raw syntax nodes (:mod:`.syntax`): the spec half of the transformer."""
from __future__ import annotations

from lark import Token, v_args

from . import syntax as S
from .build_formula import FormulaBuilder, as_formula, at, formula_start, fraction, pos_of


@v_args(meta=True, inline=True)
class SpecBuilder(FormulaBuilder):
    """Every rule of the grammar (``rimmp_fm/grammar/rimmp.lark``); positions point at names
    where there is one."""

    # ---- shapes
    def point(self, meta, x, y):
        return ((x[0], y[0]), at(meta))

    def box(self, meta, x0, y0, x1, y1):
        return S.RawShape("box", ((x0[0], y0[0]), (x1[0], y1[0])), (x0[1], y0[1], x1[1], y1[1]),
                          pos=at(meta))

    def polygon(self, meta, *points):
        return S.RawShape("polygon", tuple(p for p, _ in points), tuple(q for _, q in points),
                          pos=at(meta))

    def workspace(self, meta, shape):
        return S.RawNamedShape("workspace", None, shape, pos=at(meta), name_pos=at(meta))

    def obstacle(self, meta, name, shape):
        return S.RawNamedShape("obstacle", str(name), shape, pos=at(meta), name_pos=pos_of(name))

    def region(self, meta, name, shape):
        return S.RawNamedShape("region", str(name), shape, pos=at(meta), name_pos=pos_of(name))

    # ---- robots
    def controllable(self, meta):
        return True

    def env_robot(self, meta):
        return False

    def robot_body(self, meta, *attrs):
        return attrs

    def robot(self, meta, name, kind, attrs=()):
        return S.RawRobot(str(name), kind, tuple(attrs), pos=at(meta), name_pos=pos_of(name))

    @staticmethod
    def _attr(name, meta, nums):
        return S.RawAttr(name, tuple(n[0] for n in nums), tuple(n[1] for n in nums), pos=at(meta))

    def radius(self, meta, *n):
        return self._attr("radius", meta, n)

    def accel(self, meta, *n):
        return self._attr("accel", meta, n)

    def speed(self, meta, *n):
        return self._attr("speed", meta, n)

    def turn(self, meta, *n):
        return self._attr("turn", meta, n)

    def delay(self, meta, *n):
        return self._attr("delay", meta, n)

    def start_pose(self, meta, *n):
        return self._attr("start", meta, n)

    # the supervisor margin: a small exact expression tree (lang/margin.py checks it)
    def supervisor_margin(self, meta, e):
        return S.RawAttr("margin", (e,), (at(meta),), pos=at(meta))

    def m_num(self, meta, tok):
        return ("num", fraction(tok), pos_of(tok))

    def m_name(self, meta, tok):
        return ("name", str(tok), pos_of(tok))

    def m_add(self, meta, a, b):
        return ("+", a, b, at(meta))

    def m_sub(self, meta, a, b):
        return ("-", a, b, at(meta))

    def m_mul(self, meta, a, op, b):
        return ("*", a, b, pos_of(op))

    def m_div(self, meta, a, b):
        return ("/", a, b, at(meta))

    def m_negate(self, meta, a):
        return ("neg", a, at(meta))

    def moving(self, meta, n):
        return S.RawMoving(n[0], pos=at(meta), value_pos=n[1])

    # ---- sets, types, tasks
    def name_list(self, meta, *names):
        return tuple((str(n), pos_of(n)) for n in names)

    def set_decl(self, meta, name, elements):
        return S.RawSet(str(name), elements, pos=at(meta), name_pos=pos_of(name))

    def set_type(self, meta, name):
        return S.RawDomain(str(name), pos=pos_of(name))

    def inline_set(self, meta, elements):
        return S.RawDomain(None, elements, pos=at(meta))

    def bool_type(self, meta):
        return S.RawType("bool", pos=at(meta))

    def real_type(self, meta):
        return S.RawType("real", pos=at(meta))

    def int_range(self, meta, lo, hi):
        return S.RawType("int", lo=lo[0], hi=hi[0], pos=at(meta), lo_pos=lo[1], hi_pos=hi[1])

    def param(self, meta, name, domain):
        return S.RawParam(str(name), domain, pos=pos_of(name))

    def var_index(self, meta, name, domain):
        return S.RawParam(str(name), domain, pos=pos_of(name))

    def var_decl(self, meta, name, *rest):
        index = rest[0] if len(rest) == 2 else None
        typ = rest[-1]
        if isinstance(typ, S.RawDomain):
            typ = S.RawType("enum", domain=typ, pos=typ.pos)
        return S.RawVar(str(name), index, typ, pos=pos_of(name))

    def params(self, meta, *ps):
        return tuple(ps)

    def pre(self, meta, f):
        return ("pre", as_formula(f))

    def eff(self, meta, f):
        return ("eff", as_formula(f))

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
        return S.RawAction(str(name), params, pre, eff, pos=pos_of(name))

    def task(self, meta, name, robot, *items):
        return S.RawTask(str(name), str(robot),
                         tuple(i for i in items if isinstance(i, S.RawVar)),
                         tuple(i for i in items if isinstance(i, S.RawAction)),
                         pos=at(meta), robot_pos=pos_of(robot), name_pos=pos_of(name))

    # ---- clauses, problems, missions
    def _clause(self, kw, meta, f):
        f = as_formula(f)
        return S.RawClause(kw, formula=f, pos=at(meta), value_pos=formula_start(f) or at(meta))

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
        return S.RawClause("horizon", number=n[0], pos=at(meta), value_pos=n[1])

    def problem(self, meta, name, robot, task, *clauses):
        return S.RawProblem(str(name), str(robot), str(task), tuple(clauses),
                            pos=at(meta), robot_pos=pos_of(robot), task_pos=pos_of(task),
                            name_pos=pos_of(name))

    def command(self, meta, name, *rest):
        params = rest[0] if len(rest) == 3 else ()
        guard, effect = rest[-2], rest[-1]
        return S.RawCommand(str(name), params, as_formula(guard), as_formula(effect),
                            pos=pos_of(name))

    def system(self, meta, *commands):
        return S.RawBlock("system", None, tuple(commands), pos=at(meta))

    def environment(self, meta, *rest):
        robot = None
        if rest and isinstance(rest[0], Token):
            robot, rest = rest[0], rest[1:]
        return S.RawBlock("environment", str(robot) if robot else None, tuple(rest),
                          pos=at(meta), robot_pos=pos_of(robot) if robot else None)

    def mission_for(self, meta, robot, task):
        return ("for", str(robot), str(task), pos_of(robot), pos_of(task))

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
                            pos=at(meta), robot_pos=rpos, task_pos=tpos)

    def spec_header(self, meta, name):
        return (str(name), pos_of(name))

    def start(self, meta, header, *items):
        return S.RawSpec(header[0], tuple(items), pos=header[1], aux_pos=self.aux_pos)
