"""``load_spec``: parse, resolve names, ground schemas and check a spec file."""
from __future__ import annotations

import itertools
import os
from fractions import Fraction
from pathlib import Path

from ..errors import RimmpError, SourcePos, SpecError, spec_error_at
from ..logic import ast as A
from ..logic.typecheck import TypeEnv, check_formula
from ..logic.types import BOOL, REAL, EnumType, IntType, Type
from . import syntax as S
from .model import (PX, PY, Action, Area, Clause, Command, Mission, Problem, Spec, Task,
                    VarDecl)
from .parser import parse_spec_text
from .substitute import bind
from .world import build_robot, check_areas, check_start, shape_polygon


def load_spec(source: "str | os.PathLike", *, file: str | None = None) -> Spec:
    """The checked model of a spec given as a path or as spec text.

    A string that names an existing file, or any ``Path``, is read as a file;
    other strings are spec text.  Raises :class:`~rimmp_fm.SpecError` (with
    file, line, column and ``context()``) for any error in the spec, and
    ``SpecError`` without a line for a missing or unreadable file.
    """
    text, file = _read(source, file)
    try:
        raw = parse_spec_text(text, file)
        return _Loader(raw, text, file).run()
    except SpecError as e:
        raise e.located(file, text)


def _read(source, file):
    is_path = isinstance(source, os.PathLike) or (
        isinstance(source, str) and "\n" not in source and not source.lstrip().startswith("spec ")
        and len(source) < 4096)
    if not is_path:
        return str(source), file
    path = Path(source)
    name = file or str(source)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise SpecError("no such file", file=name) from None
    except IsADirectoryError:
        raise SpecError("is a directory, not a spec file", file=name) from None
    except OSError as e:
        raise SpecError(f"cannot read file: {e.strerror or e}", file=name) from None
    try:
        return data.decode("utf-8"), name
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        col = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        raise SpecError("file is not valid UTF-8 text", line, col, file=name) from None


_KIND_NAMES = {"obstacle": "an obstacle", "region": "a region", "robot": "a robot",
               "set": "a set", "task": "a task", "problem": "a problem"}


class _Loader:
    def __init__(self, raw: S.RawSpec, text: str, file: str | None):
        self.raw, self.text, self.file = raw, text, file
        self.kinds: dict[str, str] = {}  # global name -> kind
        self.sets: dict[str, tuple[str, ...]] = {}
        self.symbols: dict[str, EnumType] = {}
        self.regions: dict[str, Area] = {}
        self.robots = {}
        self.raw_robots = {}

    # --------------------------------------------------------------- names
    def declare(self, name: str, kind: str, pos):
        if name in self.kinds:
            raise spec_error_at(pos, f"duplicate name '{name}' (already {_KIND_NAMES[self.kinds[name]]})")
        self.kinds[name] = kind

    def kind_of(self, name: str) -> str | None:
        k = self.kinds.get(name)
        return _KIND_NAMES.get(k) if k else None

    def want(self, name: str, kind: str, pos) -> None:
        k = self.kinds.get(name)
        if k is None:
            raise spec_error_at(pos, f"undefined {kind} '{name}'")
        if k != kind:
            raise spec_error_at(pos, f"'{name}' is {_KIND_NAMES[k]}, not {_KIND_NAMES[kind]}")

    # --------------------------------------------------------------- run
    def run(self) -> Spec:
        items = self.raw.items
        workspace, areas, warnings = self._geometry(items)
        obstacles = tuple(a for k, a in areas if k == "obstacle")
        for r in (i for i in items if isinstance(i, S.RawRobot)):
            self.declare(r.name, "robot", r.name_pos or r.pos)
            robot = build_robot(r)
            check_start(robot, r, workspace, obstacles)
            self.robots[r.name], self.raw_robots[r.name] = robot, r
        moving = self._moving(items)
        for s in (i for i in items if isinstance(i, S.RawSet)):
            self._set(s)
        tasks = tuple(self._task(t) for t in items if isinstance(t, S.RawTask))
        task_by_name = {t.name: t for t in tasks}
        problems = []
        for p in (i for i in items if isinstance(i, S.RawProblem)):
            self.declare(p.name, "problem", p.pos)
            problems.append(self._problem(p, task_by_name))
        missions = [i for i in items if isinstance(i, S.RawMission)]
        if len(missions) > 1:
            raise spec_error_at(missions[1].pos, "a spec has at most one mission")
        mission = self._mission(missions[0], task_by_name) if missions else None
        if (tasks or obstacles) and workspace is None:
            raise spec_error_at(self.raw.pos, "the spec has tasks or obstacles but no workspace")
        return Spec(self.raw.name, self.file, workspace, obstacles,
                    tuple(a for k, a in areas if k == "region"), tuple(self.robots.values()),
                    moving, dict(self.sets), tasks, tuple(problems), mission, tuple(warnings),
                    text=self.text)

    def _geometry(self, items):
        workspace = None
        areas: list[tuple[str, Area]] = []
        for i in items:
            if not isinstance(i, S.RawNamedShape):
                continue
            poly = shape_polygon(i.shape)
            if i.keyword == "workspace":
                if workspace is not None:
                    raise spec_error_at(i.pos, "workspace declared twice")
                workspace = Area(None, poly, pos=i.pos)
                continue
            self.declare(i.name, i.keyword, i.name_pos or i.pos)
            area = Area(i.name, poly, pos=i.shape.pos)
            areas.append((i.keyword, area))
            if i.keyword == "region":
                self.regions[i.name] = area
        if areas and workspace is None:
            raise spec_error_at(areas[0][1].pos, f"{areas[0][0]} '{areas[0][1].name}' declared "
                                                 "but the spec has no workspace")
        return workspace, areas, check_areas(workspace, areas)

    @staticmethod
    def _moving(items):
        moves = [i for i in items if isinstance(i, S.RawMoving)]
        if len(moves) > 1:
            raise spec_error_at(moves[1].pos, "moving_obstacles declared twice")
        if moves and moves[0].speed < 0:
            raise spec_error_at(moves[0].pos, "moving obstacle speed must be >= 0")
        return moves[0].speed if moves else None

    def _set(self, s: S.RawSet):
        self.declare(s.name, "set", s.name_pos or s.pos)
        seen = set()
        for e, pos in s.elements:
            if e in seen:
                raise spec_error_at(pos, f"set '{s.name}' lists '{e}' twice")
            k = self.kinds.get(e)
            if k is not None and k != "region":
                raise spec_error_at(pos, f"set element '{e}' clashes with {_KIND_NAMES[k]} of that name")
            seen.add(e)
        self.sets[s.name] = tuple(e for e, _ in s.elements)
        t = EnumType(s.name, self.sets[s.name])
        for e in self.sets[s.name]:
            self.symbols.setdefault(e, t)

    # --------------------------------------------------------------- types
    def domain(self, d: S.RawDomain) -> tuple[str, tuple[str, ...]]:
        """(set name or '', its elements) of a parameter or enum domain."""
        if d.set_name is not None:
            self.want(d.set_name, "set", d.pos)
            return d.set_name, self.sets[d.set_name]
        seen = []
        for e, pos in d.elements:
            if e in seen:
                raise spec_error_at(pos, f"'{e}' listed twice")
            if e not in self.symbols:
                if self.kinds.get(e) not in (None, "region"):
                    raise spec_error_at(pos, f"'{e}' is {self.kind_of(e)}, not a set element")
                self.symbols[e] = EnumType("", tuple(x for x, _ in d.elements))
            seen.append(e)
        return "", tuple(seen)

    def vtype(self, t: S.RawType) -> Type:
        if t.kind == "bool":
            return BOOL
        if t.kind == "real":
            return REAL
        if t.kind == "int":
            for v in (t.lo, t.hi):
                if v.denominator != 1:
                    raise spec_error_at(t.pos, f"integer range bounds must be integers (found {v})")
            if t.hi < t.lo:
                raise spec_error_at(t.pos, f"empty integer range {t.lo}..{t.hi}")
            return IntType(int(t.lo), int(t.hi))
        name, elems = self.domain(t.domain)
        return EnumType(name, elems)

    def variables(self, raws, reserved=()) -> tuple[VarDecl, ...]:
        out: dict[str, VarDecl] = {}
        for v in raws:
            if v.name in reserved:
                raise spec_error_at(v.pos, f"'{v.name}' is the robot position, always a variable")
            if v.name in self.kinds or v.name in self.symbols:
                raise spec_error_at(v.pos, f"variable '{v.name}' clashes with "
                                           f"{self.kind_of(v.name) or 'a set element'} of that name")
            if any(d.name == v.name or d.name.startswith(v.name + "[") for d in out.values()):
                raise spec_error_at(v.pos, f"duplicate variable '{v.name}'")
            ty = self.vtype(v.type)
            if v.index is None:
                out[v.name] = VarDecl(v.name, ty, pos=v.pos)
            else:
                _, elems = self.domain(v.index.domain)
                for e in elems:
                    out[f"{v.name}[{e}]"] = VarDecl(f"{v.name}[{e}]", ty, pos=v.pos)
        return tuple(out.values())

    # --------------------------------------------------------------- formulas
    def check(self, f, variables: dict[str, Type], *, primes: bool, temporal: bool, context: str,
              binding=None, motion: bool = False):
        """Bind parameters, expand sugar, resolve and type check ``f``."""
        f = bind(f, binding or {}, self.sets, {n: self.kind_of(n) for n in self.kinds})
        for n in A.walk(f):
            if isinstance(n, A.Inside):
                if not motion:
                    raise spec_error_at(n.pos, f"inside(...) needs a robot position; not allowed in {context}")
                if n.region not in self.regions:
                    k = self.kind_of(n.region)
                    raise spec_error_at(n.pos, f"'{n.region}' is {k}, not a region" if k
                                        else f"undefined region '{n.region}'")
            if isinstance(n, A.Stay) and not (motion and primes):
                raise spec_error_at(n.pos, f"'stay' is only allowed in effects, not in {context}")
        env = TypeEnv(variables=variables, symbols=self.symbols, allow_primes=primes,
                      allow_temporal=temporal, infer=False, context=context)
        return check_formula(f, env)

    # --------------------------------------------------------------- tasks
    def _task(self, t: S.RawTask) -> Task:
        self.declare(t.name, "task", t.pos)
        self.want(t.robot, "robot", t.robot_pos)
        if not self.robots[t.robot].controllable:
            raise spec_error_at(t.robot_pos, f"task for environment robot '{t.robot}': tasks are "
                                             "for controllable robots")
        decls = self.variables(t.variables, reserved=(PX, PY))
        types = {PX: REAL, PY: REAL, **{d.name: d.type for d in decls}}
        actions: dict[str, Action] = {}
        schemas = set()
        for a in t.actions:
            if a.name in schemas:
                raise spec_error_at(a.pos, f"duplicate action '{a.name}'")
            schemas.add(a.name)
            for binding, args in self.bindings(a.params):
                pre = self.check(a.pre or A.TRUE, types, primes=False, temporal=False,
                                 context="a precondition", binding=binding, motion=True)
                eff = self.check(a.eff or A.TRUE, types, primes=True, temporal=False,
                                 context="an effect", binding=binding, motion=True)
                name = f"{a.name}({','.join(args)})" if args else a.name
                actions[name] = Action(name, a.name, args, pre, eff, pos=a.pos)
        return Task(t.name, t.robot, decls, tuple(actions.values()), pos=t.pos)

    def bindings(self, params):
        """Every (binding, argument tuple) of a schema's parameters."""
        names = set()
        doms = []
        for p in params:
            if p.name in names:
                raise spec_error_at(p.pos, f"duplicate parameter '{p.name}'")
            names.add(p.name)
            doms.append(self.domain(p.domain)[1])
        for combo in itertools.product(*doms):
            yield {p.name: e for p, e in zip(params, combo)}, tuple(combo)

    # --------------------------------------------------------------- problems
    def clauses(self, raw_clauses, allowed, owner):
        out: dict[str, list[S.RawClause]] = {}
        for c in raw_clauses:
            if c.keyword not in allowed:
                raise spec_error_at(c.pos, f"'{c.keyword}' is not allowed in {owner}")
            if c.keyword not in ("require",) and c.keyword in out:
                raise spec_error_at(c.pos, f"'{c.keyword}' given twice in {owner}")
            out.setdefault(c.keyword, []).append(c)
        return out

    @staticmethod
    def horizon(cl) -> int | None:
        if "horizon" not in cl:
            return None
        c = cl["horizon"][0]
        if c.number.denominator != 1 or c.number < 0:
            raise spec_error_at(c.value_pos, f"horizon must be a non-negative integer (found {c.number})")
        return int(c.number)

    def _problem(self, p: S.RawProblem, tasks) -> Problem:
        self.want(p.robot, "robot", p.robot_pos)
        self.want(p.task, "task", p.task_pos)
        task = tasks[p.task]
        if task.robot != p.robot:
            raise spec_error_at(p.task_pos, f"task '{p.task}' is for robot '{task.robot}', "
                                            f"not '{p.robot}'")
        cl = self.clauses(p.clauses, ("init", "goal", "horizon", "require"), f"problem '{p.name}'")
        if "goal" not in cl:
            raise spec_error_at(p.pos, f"problem '{p.name}' has no goal")
        types = {PX: REAL, PY: REAL, **task.var_types()}

        def state(kw):
            if kw not in cl:
                return None
            c = cl[kw][0]
            return Clause(self.check(c.formula, types, primes=False, temporal=False,
                                     context=f"the {kw}", motion=True), pos=c.value_pos)
        req = tuple(Clause(self.check(c.formula, types, primes=True, temporal=True,
                                      context="a require constraint", motion=True), pos=c.value_pos)
                    for c in cl.get("require", ()))
        return Problem(p.name, p.robot, p.task, state("init"), state("goal"), self.horizon(cl),
                       req, pos=p.pos)

    # --------------------------------------------------------------- mission
    def _mission(self, m: S.RawMission, tasks) -> Mission:
        owner = "the mission"
        if m.task is not None:
            self.want(m.robot, "robot", m.robot_pos)
            self.want(m.task, "task", m.task_pos)
            task = tasks[m.task]
            if task.robot != m.robot:
                raise spec_error_at(m.task_pos, f"task '{m.task}' is for robot '{task.robot}', "
                                                f"not '{m.robot}'")
            if m.variables:
                raise spec_error_at(m.variables[0].pos, "a mission over a task has the task's "
                                                        "variables; it declares none of its own")
            decls = task.variables
        else:
            decls = self.variables(m.variables)
        types = {d.name: d.type for d in decls}
        cl = self.clauses(m.clauses, ("init", "horizon", "assume", "guarantee"), owner)
        if "guarantee" not in cl:
            raise spec_error_at(m.pos, "the mission has no guarantee")
        system = None
        env: list[Command] = []
        env_robot = None
        for b in m.blocks:
            if b.player == "system":
                if m.task is not None:
                    raise spec_error_at(b.pos, f"system moves are computed from task '{m.task}'; "
                                               "a mission over a task has no system block")
                if system is not None:
                    raise spec_error_at(b.pos, "system block given twice")
                system = tuple(self.commands(b, types))
            else:
                if b.robot is not None:
                    self.want(b.robot, "robot", b.robot_pos)
                    if self.robots[b.robot].controllable:
                        raise spec_error_at(b.robot_pos, f"'{b.robot}' is controllable, not an "
                                                         "environment robot")
                    env_robot = env_robot or b.robot
                env.extend(self.commands(b, types))
        if m.task is None and system is None:
            raise spec_error_at(m.pos, "a mission without a task needs a system block")

        def clause(kw, temporal):
            if kw not in cl:
                return None
            c = cl[kw][0]
            return Clause(self.check(c.formula, dict(types), primes=False, temporal=temporal,
                                     context=f"the {kw}"), pos=c.value_pos)
        if "horizon" in cl and m.task is None:
            raise spec_error_at(cl["horizon"][0].pos, "horizon is for missions over a task")
        return Mission(m.robot, m.task, decls, clause("init", False), self.horizon(cl), system,
                       tuple(env), env_robot, clause("assume", True), clause("guarantee", True),
                       pos=m.pos)

    def commands(self, block: S.RawBlock, types):
        seen = set()
        for c in block.commands:
            if c.name in seen:
                raise spec_error_at(c.pos, f"duplicate command '{c.name}'")
            seen.add(c.name)
            for binding, args in self.bindings(c.params):
                guard = self.check(c.guard, dict(types), primes=False, temporal=False,
                                   context="a guard", binding=binding)
                effect = self.check(c.effect, dict(types), primes=True, temporal=False,
                                    context="an effect", binding=binding)
                name = f"{c.name}({','.join(args)})" if args else c.name
                yield Command(name, guard, effect, pos=c.pos)


__all__ = ["load_spec"]
