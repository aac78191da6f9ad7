"""``load_spec``: parse, resolve names, ground schemas and check a spec file."""
from __future__ import annotations

import os
from fractions import Fraction
from typing import Any, Iterable, Iterator, Sequence

from ..errors import SourcePos, SpecError, spec_error_at
from ..logic import ast as A
from ..logic.printer import fmt_number
from ..logic.types import REAL, Type
from . import syntax as S
from .model import (PX, PY, READS_ROUNDS, READS_STATES, Action, Area, Clause, Command, Mission,
                    Problem, Robot, Spec, Task, Warning_)
from .limits import GROUNDING, GroundingLimits
from .parser import parse_spec_text
from .scope import Scope
from .source import read_source
from .world import (build_robot, check_areas, check_moving, check_start, shape_polygon,
                    speed_warnings)


def load_spec(source: "str | bytes | os.PathLike[str]", *, file: str | None = None,
              limits: GroundingLimits = GROUNDING) -> Spec:
    """The checked model of a spec given as a path or as spec text.

    A ``Path``, or a one-line string that names an existing file or does not
    start like spec text (``spec …`` or a comment), is read as a file; any
    other string is spec text, and bytes are UTF-8 spec text.  ``file`` names
    the source in messages.  Raises :class:`~rimmp_fm.SpecError` (with
    file, line, column and ``context()``) for any error in the spec, and
    ``SpecError`` without a line for a missing or unreadable file; a spec whose
    grounding would pass ``limits`` is a :class:`~.limits.SpecLimitError`,
    raised before that grounding is built.
    """
    text, file = read_source(source, file)
    try:
        raw = parse_spec_text(text, file)
        return _Loader(raw, text, file, limits).run()
    except SpecError as e:
        raise e.located(file, text)


class _Loader(Scope):
    def __init__(self, raw: S.RawSpec, text: str, file: str | None,
                 limits: GroundingLimits = GROUNDING) -> None:
        super().__init__(raw.aux_pos, limits)
        self.raw, self.text, self.file = raw, text, file
        self.regions: dict[str, Area] = {}
        self.robots: dict[str, Robot] = {}

    # --------------------------------------------------------------- run
    def run(self) -> Spec:
        items = self.raw.items
        workspace, areas, warnings = self._geometry(items)
        obstacles = tuple(a for k, a, _ in areas if k == "obstacle")
        raw_robots: dict[str, S.RawRobot] = {}
        for r in (i for i in items if isinstance(i, S.RawRobot)):
            self.declare(r.name, "robot", r.name_pos or r.pos)
            robot = build_robot(r)
            check_start(robot, r, workspace, obstacles)
            self.robots[r.name], raw_robots[r.name] = robot, r
        moving = self._moving(items)
        check_moving(self.robots.values(), raw_robots, moving)
        warnings += speed_warnings(self.robots.values(), raw_robots, moving)
        for s in (i for i in items if isinstance(i, S.RawSet)):
            self.declare_set(s)
        raw_tasks = [t for t in items if isinstance(t, S.RawTask)]
        if raw_tasks and workspace is None:
            t = raw_tasks[0]
            raise spec_error_at(t.name_pos or t.pos, f"task '{t.name}' needs a workspace to move "
                                                     "in, and the spec has none")
        tasks = tuple(self._task(t) for t in raw_tasks)
        task_by_name = {t.name: t for t in tasks}
        problems = []
        for p in (i for i in items if isinstance(i, S.RawProblem)):
            self.declare(p.name, "problem", p.name_pos or p.pos)
            problems.append(self._problem(p, task_by_name))
        missions = [i for i in items if isinstance(i, S.RawMission)]
        if len(missions) > 1:
            raise spec_error_at(missions[1].pos, "a spec has at most one mission (found a "
                                                 f"second one; the first is at line "
                                                 f"{_line(missions[0].pos)})")
        mission = self._mission(missions[0], task_by_name) if missions else None
        return Spec(self.raw.name, self.file, workspace, obstacles,
                    tuple(a for k, a, _ in areas if k == "region"), tuple(self.robots.values()),
                    moving, dict(self.sets), tasks, tuple(problems), mission, tuple(warnings),
                    text=self.text)

    def _geometry(self, items: Sequence[Any]
                  ) -> tuple[Area | None, list[tuple[str, Area, S.RawNamedShape]],
                             list[Warning_]]:
        workspace: Area | None = None
        areas: list[tuple[str, Area, S.RawNamedShape]] = []
        for i in items:
            if not isinstance(i, S.RawNamedShape):
                continue
            poly = shape_polygon(i.shape)
            if i.keyword == "workspace":
                if workspace is not None:
                    raise spec_error_at(i.pos, "a spec has one workspace; this is the second "
                                               f"(the first is at line {_line(workspace.pos)})")
                workspace = Area(None, poly, pos=i.pos)
                continue
            assert i.name is not None          # only the workspace has no name
            self.declare(i.name, i.keyword, i.name_pos or i.pos)
            area = Area(i.name, poly, pos=i.shape.pos)
            areas.append((i.keyword, area, i))
            if i.keyword == "region":
                self.regions[i.name] = area
        if areas and workspace is None:
            kind, a, raw = areas[0]
            raise spec_error_at(raw.name_pos or a.pos, f"{kind} '{a.name}' is declared but the "
                                                       "spec has no workspace")
        return workspace, areas, check_areas(workspace, areas)

    @staticmethod
    def _moving(items: Sequence[Any]) -> Fraction | None:
        moves = [i for i in items if isinstance(i, S.RawMoving)]
        if len(moves) > 1:
            raise spec_error_at(moves[1].pos, "moving_obstacles declared twice")
        if moves and moves[0].speed < 0:
            raise spec_error_at(moves[0].value_pos or moves[0].pos, "moving obstacle speed must "
                                f"be >= 0 (found {fmt_number(moves[0].speed)})")
        return moves[0].speed if moves else None

    # --------------------------------------------------------------- tasks
    def _task(self, t: S.RawTask) -> Task:
        self.declare(t.name, "task", t.name_pos or t.pos)
        self.want(t.robot, "robot", t.robot_pos)
        if not self.robots[t.robot].controllable:
            raise spec_error_at(t.robot_pos, f"task for environment robot '{t.robot}': tasks are "
                                             "for controllable robots")
        decls = self.variables(t.variables, reserved=(PX, PY))
        types = {PX: REAL, PY: REAL, **{d.name: d.type for d in decls}}
        actions: dict[str, Action] = {}
        schemas: dict[str, SourcePos | None] = {}
        for a in t.actions:
            if a.name in schemas:
                raise spec_error_at(a.pos, f"duplicate action '{a.name}' (already declared at "
                                           f"line {_line(schemas[a.name])})")
            schemas[a.name] = a.pos
            for binding, args in self.bindings(a.params, types, pos=a.pos,
                                               what=f"action '{a.name}'"):
                pre = self.check(a.pre or A.TRUE, types, primes=False, temporal=False,
                                 context="a precondition", binding=binding, motion=True)
                eff = self.check(a.eff or A.TRUE, types, primes=True, temporal=False,
                                 context="an effect", binding=binding, motion=True, max_primes=1)
                name = f"{a.name}({','.join(args)})" if args else a.name
                actions[name] = Action(name, a.name, args, pre, eff, pos=a.pos)
        return Task(t.name, t.robot, decls, tuple(actions.values()), pos=t.pos)

    # --------------------------------------------------------------- problems
    def clauses(self, raw_clauses: Iterable[S.RawClause], allowed: tuple[str, ...],
                owner: str) -> dict[str, list[S.RawClause]]:
        out: dict[str, list[S.RawClause]] = {}
        for c in raw_clauses:
            if c.keyword not in allowed:
                raise spec_error_at(c.pos, f"'{c.keyword}' is not allowed in {owner}")
            if c.keyword not in ("require",) and c.keyword in out:
                raise spec_error_at(c.pos, f"'{c.keyword}' given twice in {owner}")
            out.setdefault(c.keyword, []).append(c)
        return out

    @staticmethod
    def horizon(cl: dict[str, list[S.RawClause]]) -> int | None:
        if "horizon" not in cl:
            return None
        c = cl["horizon"][0]
        assert c.number is not None             # the grammar gives a horizon its number
        if c.number.denominator != 1 or c.number < 0:
            raise spec_error_at(c.value_pos, "horizon must be a non-negative integer "
                                             f"(found {fmt_number(c.number)})")
        return int(c.number)

    def _for_task(self, robot: str, robot_pos: SourcePos | None, task: str,
                  task_pos: SourcePos | None, tasks: dict[str, Task]) -> Task:
        self.want(robot, "robot", robot_pos)
        self.want(task, "task", task_pos)
        t = tasks[task]
        if t.robot != robot:
            raise spec_error_at(task_pos, f"task '{task}' is for robot '{t.robot}', not '{robot}'")
        return t

    def _problem(self, p: S.RawProblem, tasks: dict[str, Task]) -> Problem:
        task = self._for_task(p.robot, p.robot_pos, p.task, p.task_pos, tasks)
        cl = self.clauses(p.clauses, ("init", "goal", "horizon", "require"), f"problem '{p.name}'")
        if "goal" not in cl:
            raise spec_error_at(p.name_pos or p.pos, f"problem '{p.name}' has no goal "
                                                     "(add 'goal φ')")
        types = {PX: REAL, PY: REAL, **task.var_types()}

        def state(kw: str) -> Clause | None:
            if kw not in cl:
                return None
            c = cl[kw][0]
            return Clause(self.check(c.formula, types, primes=False, temporal=False,
                                     context=f"the {kw}", motion=True), pos=c.value_pos)
        req = tuple(Clause(self.check(c.formula, types, primes=True, temporal=True,
                                      context="a require constraint", motion=True),
                           pos=c.value_pos) for c in cl.get("require", ()))
        return Problem(p.name, p.robot, p.task, state("init"), state("goal"), self.horizon(cl),
                       req, pos=p.pos)

    # --------------------------------------------------------------- mission
    def _mission(self, m: S.RawMission, tasks: dict[str, Task]) -> Mission:
        owner = "the mission"
        if m.task is not None:
            assert m.robot is not None           # 'mission for ROBOT using TASK'
            task = self._for_task(m.robot, m.robot_pos, m.task, m.task_pos, tasks)
            if m.variables:
                raise spec_error_at(m.variables[0].pos, "a mission over a task has the task's "
                                                        "variables; it declares none of its own")
            decls = task.variables
        else:
            decls = self.variables(m.variables)
        types = {d.name: d.type for d in decls}
        cl = self.clauses(m.clauses, ("init", "horizon", "assume", "guarantee", "reads"), owner)
        reads = READS_STATES
        if "reads" in cl:
            c = cl["reads"][0]
            if c.word not in (READS_STATES, READS_ROUNDS):
                raise spec_error_at(c.value_pos, f"a mission reads '{READS_STATES}' (every "
                                    f"visited state) or '{READS_ROUNDS}' (one letter per "
                                    f"round), not '{c.word}'")
            if m.task is not None and c.word == READS_ROUNDS:
                raise spec_error_at(c.pos, "'reads rounds' is for missions that declare their "
                                           "system moves (not over a task)")
            reads = c.word
        if "horizon" in cl and m.task is None:
            raise spec_error_at(cl["horizon"][0].pos, "horizon is for missions over a task "
                                                      "(this mission declares its system moves)")
        system = None
        env: list[Command] = []
        env_robot = None
        env_seen: dict[str, SourcePos | None] = {}  # command names over every environment block
        for b in m.blocks:
            if b.player == "system":
                if m.task is not None:
                    raise spec_error_at(b.pos, f"system moves are computed from task '{m.task}'; "
                                               "a mission over a task has no system block")
                if system is not None:
                    raise spec_error_at(b.pos, "system block given twice")
                system = tuple(self.commands(b, types, {}))
            else:
                if b.robot is not None:
                    self.want(b.robot, "robot", b.robot_pos)
                    if self.robots[b.robot].controllable:
                        raise spec_error_at(b.robot_pos, f"'{b.robot}' is controllable, not an "
                                                         "environment robot")
                    if env_robot is not None and env_robot != b.robot:
                        raise spec_error_at(b.robot_pos, f"the environment is already robot "
                                                         f"'{env_robot}'; a mission has one "
                                                         "environment robot")
                    env_robot = b.robot
                env.extend(self.commands(b, types, env_seen))
        if m.task is None and system is None:
            raise spec_error_at(m.pos, "a mission without a task ('mission for ROBOT using "
                                       "TASK') needs a system block")
        if "guarantee" not in cl:
            raise spec_error_at(m.pos, "the mission has no guarantee (add 'guarantee φ')")

        def clause(kw: str, temporal: bool) -> Clause | None:
            if kw not in cl:
                return None
            c = cl[kw][0]
            return Clause(self.check(c.formula, dict(types), primes=False, temporal=temporal,
                                     context=f"the {kw}"), pos=c.value_pos)
        guarantee = clause("guarantee", True)
        assert guarantee is not None             # refused above when missing
        return Mission(m.robot, m.task, decls, clause("init", False), self.horizon(cl), system,
                       tuple(env), env_robot, clause("assume", True), guarantee, reads,
                       pos=m.pos)

    def commands(self, block: S.RawBlock, types: dict[str, Type],
                 seen: dict[str, SourcePos | None]) -> Iterator[Command]:
        for c in block.commands:
            if c.name in seen:
                raise spec_error_at(c.pos, f"duplicate command '{c.name}' (already declared at "
                                           f"line {_line(seen[c.name])})")
            seen[c.name] = c.pos
            for binding, args in self.bindings(c.params, types, pos=c.pos,
                                               what=f"command '{c.name}'"):
                guard = self.check(c.guard, dict(types), primes=False, temporal=False,
                                   context="a guard", binding=binding)
                effect = self.check(c.effect, dict(types), primes=True, temporal=False,
                                    context="an effect", binding=binding, max_primes=1)
                name = f"{c.name}({','.join(args)})" if args else c.name
                yield Command(name, guard, effect, pos=c.pos)


def _line(pos: SourcePos | None) -> str:
    return str(pos.line) if pos is not None else "?"


__all__ = ["load_spec"]
