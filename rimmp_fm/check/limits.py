"""The audit's work bounds, as data: what a bundle may ask the audit to do.

The reader (:mod:`.reader`) caps bytes; this module caps *work*.  Before any
plan, strategy or solver is run, :func:`check_limits` counts what the bundle
would make the audit do — strategy nodes, edges and successors per node,
computed moves, recorded refuted pairs, plan steps and the geometry each step
is checked against, the mission's state space and the moves enumerated per
state — and refuses a bundle beyond any :class:`AuditLimits` field as
malformed (:class:`~.reader.BundleFormatError`: exit 2, with the file and
the count against its limit).  Every count is computed in one pass over the
parsed JSON and the re-loaded spec, linear in their size.

The limits are far above what honest bundles of realistic specs need (the
bundles of ``specs/`` and of the bench families: at most a few hundred
strategy nodes, K <= 106, a 84 KB spec with 2,000 obstacles), and low enough
that a bundle just under all of them is checked in seconds.  Solver work
cannot be bounded by counting (one honest query may take as long as it
likes): ``solver_seconds`` is a wall-clock budget shared by every solver run
of the audit, and a claim whose re-run did not fit is reported *not
re-checked*, never confirmed.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable, Mapping

from ..errors import SourcePos
from ..lang.limits import GROUNDING, GroundingLimits
from ..lang.limits import product as _product   # stops past the cap: domains may be 0..10^200
from ..logic import ast as A
from ..logic.types import BoolType, EnumType, IntType
from .automaton import checker_options, translation_size
from .moves import _key, _primed, holds
from .reader import BundleFormatError
from .spot_text import mission_objective, spot_text


@dataclass(frozen=True)
class AuditLimits:
    """The most a bundle may ask of the audit (each a count of the thing it names)."""

    spec_bytes: int = 256 * 1024        # the spec copy (checked before it is parsed)
    problems: int = 64
    robots: int = 32                    # each robot adds a set of lemmas and certificates
    horizon: int = 256                  # any K: a plan's, a problem's horizon/K_max, the
    #                                     mission's horizon (the K range of a refuted pair)
    tunnel_halfplanes: int = 64         # half-planes of one tunnel
    plan_work: int = 1_000_000          # Σ over plan steps of (half-planes + 1) x (vertices
    #                                     + 1) + formula nodes: the plan checker's loop
    mission_states: int = 100_000       # product of the mission variables' domain sizes
    state_moves: int = 10_000           # per state, Σ over commands (actions) of the product
    #                                     of the domains their effect primes
    move_work: int = 1_000_000          # effect evaluations of the moves the strategy checker
    #                                     enumerates (opponent states whose guard holds x the
    #                                     moves of that command), and nodes x objective atoms
    strategy_nodes: int = 100_000
    strategy_edges: int = 200_000
    objective_nodes: int = 1_000        # AST nodes of assume -> guarantee (Spot translates it)
    objective_states: int = 10_000      # states of Spot's automaton of the objective and of
    #                                     its negation (the strategy checker builds one)
    objective_cpu: int = 5              # CPU seconds Spot may take to build each of them
    grounded_actions: int = GROUNDING.actions       # the spec loader's limits (lang.limits),
    grounded_nodes: int = GROUNDING.formula_nodes   # the same for production and the audit
    successors: int = 2_000             # edges out of one node
    computed_moves: int = 10_000        # plan records in a strategy over computed moves
    refuted_pairs: int = 10_000         # pairs recorded in refuted.json
    rerun_pairs: int = 256              # refuted pairs a counter-strategy relies on (re-run)
    certificate_terms: int = 20_000     # JSON values of one lemma certificate (counted before
    #                                     any polynomial is built; an honest one has < 4,000)
    unsat_atoms: int = 100_000          # one unsat certificate (check/unsat.py): its atoms,
    unsat_lemmas: int = 100_000         # Farkas lemmas,
    unsat_steps: int = 200_000          # RUP steps,
    unsat_literals: int = 2_000_000     # literals of its clauses,
    unsat_work: int = 4_000_000         # and Σ over its hints of the hinted clause's length
    solver_seconds: float = 15.0        # wall-clock budget of all solver runs together


    def grounding(self) -> GroundingLimits:
        """The spec loader's limits that this record sets (``load_spec(limits=...)``)."""
        return GroundingLimits(actions=self.grounded_actions, formula_nodes=self.grounded_nodes)


LIMITS = AuditLimits()


class SpecBeyondLimit(BundleFormatError):
    """A spec count beyond an :class:`AuditLimits` field; ``pos`` is the spec construct
    it counts (the pipeline reports it there, ``FILE:LINE:COL``, before any work)."""

    def __init__(self, file: str, reason: str, pos: SourcePos | None = None):
        super().__init__(file, reason)
        self.pos = pos


class _Meter:
    """Compares each count with its limit (by field name) and keeps the largest
    count seen per limit (``usage``: what an honest bundle needs, for the docs)."""

    def __init__(self, limits: AuditLimits, usage: dict[str, int] | None):
        self.limits, self.usage = limits, usage if usage is not None else {}

    def __call__(self, key: str, file: str, what: str, n: int,
                 pos: SourcePos | None = None) -> None:
        self.usage[key] = max(self.usage.get(key, 0), n)
        limit = getattr(self.limits, key)
        if n > limit:
            reason = f"{n:,} {what} exceeds the audit's limit of {limit:,}"
            if pos is not None or file == "spec.rimmp":
                raise SpecBeyondLimit(file, reason, pos)
            raise BundleFormatError(file, reason)


def _len(x: Any) -> int:
    return len(x) if isinstance(x, (list, dict)) else 0


def domain_size(t: Any) -> int:
    """The number of values of a finite type (1 for a type the checker will refuse)."""
    if isinstance(t, BoolType):
        return 2
    if isinstance(t, EnumType):
        return max(1, len(t.values))
    if isinstance(t, IntType) and t.lo is not None and t.hi is not None:
        return max(1, t.hi - t.lo + 1)
    return 1


def moves_per_state(effects: Iterable[Any], variables: Iterable[Any], cap: int) -> int:
    """Σ over ``effects`` of the product of the domains of the variables each primes."""
    dom = {v.name: domain_size(v.type) for v in variables}
    total = 0
    for eff in effects:
        total += _product((dom[n] for n in sorted(_primed(eff)) if n in dom), cap)
        if total > cap:
            return cap + 1
    return total


def _enumerations(cmds: Any, variables: Any, states: Iterable[Any], cap: int) -> int:
    """Effect evaluations :class:`.moves.Moves` makes for ``states``: for each state and
    each command whose guard holds there, the product of the domains it primes."""
    per = [(c, moves_per_state([c.effect], variables, cap)) for c in cmds]
    total = 0
    for st in states:
        for c, n in per:
            try:
                enabled = holds(c.guard, st) is True
            except Exception:       # a state the shape check will refuse: count it
                enabled = True
            total += n if enabled else 0
        if total > cap:
            return cap + 1
    return total


def _nodes(f: Any) -> int:
    return sum(1 for _ in A.walk(f)) if f is not None else 0


def _geometry(spec: Any) -> int:
    areas = list(spec.obstacles) + list(spec.regions) + (
        [spec.workspace] if spec.workspace is not None else [])
    return sum(len(a.polygon.vertices) for a in areas)


def check_spec(spec: Any, options: Mapping[str, Any], limits: AuditLimits = LIMITS,
               usage: dict[str, int] | None = None) -> None:
    """The spec's own counts (:class:`SpecBeyondLimit` naming spec.rimmp and the spec
    construct counted).  The pipeline calls it on the user's spec before any work, with
    its own options, so that it never writes a bundle its audit calls malformed."""
    at, f = _Meter(limits, usage), "spec.rimmp"
    at("problems", f, "problems", len(spec.problems),
       spec.problems[limits.problems].pos if len(spec.problems) > limits.problems else None)
    at("robots", f, "robots", len(spec.robots),
       spec.robots[limits.robots].pos if len(spec.robots) > limits.robots else None)
    kmax = options.get("kmax")
    if isinstance(kmax, int) and not isinstance(kmax, bool):
        at("horizon", "manifest.json", "as the option kmax", kmax)
    for p in spec.problems:
        if p.horizon is not None:
            at("horizon", f, f"as the horizon of problem {p.name}", p.horizon, p.pos)
    m = spec.mission
    if m is None:
        return
    if m.horizon is not None:
        at("horizon", f, "as the mission's horizon (the K range of every refuted pair)",
           m.horizon, m.pos)
    objective = mission_objective(m)
    at("objective_nodes", f, "formula nodes in the mission's objective", _nodes(objective),
       m.guarantee.pos)
    at("mission_states", f, "mission states (the product of its variables' domains)",
       _product((domain_size(v.type) for v in m.variables), limits.mission_states), m.pos)
    for who, cmds in (("environment", m.environment), ("system", m.system or ())):
        at("state_moves", f, f"moves enumerated per state for the {who}",
           moves_per_state((c.effect for c in cmds), m.variables, limits.state_moves), m.pos)
    if m.system is None and m.task is not None:
        task = next((t for t in spec.tasks if t.name == m.task), None)
        if task is not None:
            at("state_moves", f, f"moves enumerated per state of task {task.name}",
               moves_per_state((a.eff for a in task.actions), task.variables,
                               limits.state_moves), task.pos)


#: the formula the strategy checker translates for a strategy of each owner
CHECKED_FORMULA = {"sys": "the negation of the mission's objective",
                   "env": "the mission's objective"}


def objective_reason(objective: Any, owner: str, limits: AuditLimits = LIMITS,
                     usage: dict[str, int] | None = None, edges: int = 0) -> str | None:
    """Why Spot's automaton of what the strategy checker translates for a strategy of
    ``owner`` (``sys``: the objective's negation, ``env``: the objective) is beyond the
    audit's limits, or None.  Built as the checker builds it (its options for a graph of
    ``edges`` edges), under ``objective_cpu`` seconds of CPU, against
    ``objective_states``."""
    try:
        text, _ = spot_text(objective)
    except ValueError:       # an atom Spot cannot take: the strategy check reports it
        return None
    what = CHECKED_FORMULA[owner]
    t = translation_size(f"!({text})" if owner == "sys" else text, limits.objective_cpu,
                         options=checker_options(edges))
    if t.exhausted:
        return (f"Spot's automaton of {what} was not built within {t.reason} (the audit's "
                f"limits: {limits.objective_cpu} s of CPU and {limits.objective_states:,} "
                "states)")
    if usage is not None:
        usage["objective_states"] = max(usage.get("objective_states", 0), t.states)
    if t.states > limits.objective_states:
        return (f"{t.states:,} states in Spot's automaton of {what} exceeds the audit's "
                f"limit of {limits.objective_states:,}")
    return None


def check_objective(objective: Any, owner: str, pos: SourcePos | None,
                    limits: AuditLimits = LIMITS, usage: dict[str, int] | None = None,
                    edges: int = 0, file: str = "spec.rimmp") -> None:
    """:func:`objective_reason` as a :class:`SpecBeyondLimit` (malformed)."""
    reason = objective_reason(objective, owner, limits, usage, edges)
    if reason is not None:
        raise SpecBeyondLimit(file, reason, pos)


def _plan_record(at: _Meter, file: str, d: Any, vertices: int, formula_nodes: int) -> int:
    """The plan checker's work on record ``d`` (BundleFormatError beyond a limit)."""
    if not isinstance(d, dict):
        return 0
    for key in ("actions", "waypoints", "tunnels", "states"):
        at("horizon", file, f"{key} in a plan (the limit is on K)",
           max(0, _len(d.get(key)) - (key in ("waypoints", "states"))))
    work = 0
    for t in d.get("tunnels") or []:
        at("tunnel_halfplanes", file, "half-planes in a tunnel", _len(t))
        work += (_len(t) + 1) * (vertices + 1) + formula_nodes
    return work + formula_nodes


def _formula_nodes(spec: Any, problem: Any = None, task_name: str | None = None) -> int:
    task = next((t for t in spec.tasks if t.name == (task_name or getattr(problem, "task",
                                                                           None))), None)
    n = sum(_nodes(a.pre) + _nodes(a.eff) for a in (task.actions if task else ()))
    if problem is not None:
        clauses = [problem.init, problem.goal, *problem.require]
        n += sum(_nodes(c.formula) for c in clauses if c is not None)
    return n


PLAN_WORK = "plan checks (steps x (tunnel half-planes x obstacle vertices + formula size))"


def check_bundle(spec: Any, docs: Mapping[str, Any], limits: AuditLimits = LIMITS,
                 usage: dict[str, int] | None = None) -> None:
    """Every count of the parsed bundle files ``docs`` (name -> JSON; files with a
    wrong hash left out) against ``limits``, before any of them is checked."""
    at = _Meter(limits, usage)
    vertices = _geometry(spec)
    plan_work = 0
    for p in spec.problems:
        name = f"plans/{p.name}.json"
        if name in docs:
            plan_work += _plan_record(at, name, docs[name], vertices, _formula_nodes(spec, p))
            at("plan_work", name, PLAN_WORK, plan_work)
    m = spec.mission
    for name in ("strategy.json", "counter_strategy.json"):
        doc = docs.get(name)
        if m is None or not isinstance(doc, dict):
            continue
        nodes, edges = doc.get("nodes"), doc.get("edges")
        n = _len(nodes)
        at("strategy_nodes", name, "nodes", n)
        at("strategy_edges", name, "edges", _len(edges))
        out: dict[Any, int] = {}
        for edge in edges if isinstance(edges, list) else ():
            if isinstance(edge, list) and edge and isinstance(edge[0], (int, str)):
                out[edge[0]] = out.get(edge[0], 0) + 1
        src, most = max(out.items(), key=lambda kv: kv[1]) if out else (None, 0)
        at("successors", name, f"successors of node {src!r}", most)
        # the checker enumerates moves at the opponent's nodes only, once per state and
        # command whose guard holds there; it labels every node with the objective's atoms
        owner = doc.get("owner")
        cmds = m.environment if owner == "sys" else (m.system or ())
        seen: dict[Any, Any] = {}
        for x in nodes if isinstance(nodes, list) else ():
            if isinstance(x, dict) and x.get("turn") != owner and isinstance(x.get("state"), dict):
                try:
                    seen.setdefault(_key(x["state"]), x["state"])
                except TypeError:     # an unhashable value: the shape check refuses it
                    continue
        opponent = len(seen)
        evaluations = _enumerations(cmds, m.variables, seen.values(), limits.move_work)
        at("move_work", name, "move evaluations (opponent states x the moves of each command "
           "enabled there)", evaluations)
        if isinstance(owner, str) and owner in CHECKED_FORMULA:   # else the shape check refuses it
            check_objective(mission_objective(m), owner, None, limits, usage,
                            _len(edges), name)
        atoms = sum(1 for a in A.walk(mission_objective(m))
                    if isinstance(a, (A.Cmp, A.Prop, A.In)))
        at("move_work", name, "atom evaluations (nodes x the objective's atoms)", n * atoms)
        moves = doc.get("moves")
        at("computed_moves", name, "computed moves", _len(moves))
        if m.system is not None or not isinstance(moves, list):
            continue
        task = next((t for t in spec.tasks if t.name == m.task), None)
        tvars = task.variables if task else ()
        fn = _formula_nodes(spec, task_name=m.task)
        t_states = _product((domain_size(v.type) for v in tvars), limits.mission_states)
        t_moves = max(1, moves_per_state((a.eff for a in (task.actions if task else ())), tvars,
                                         limits.state_moves))
        per_action = {a.name: max(1, moves_per_state([a.eff], tvars, limits.move_work))
                      for a in (task.actions if task else ())}
        replay = 0
        for i, mv in enumerate(moves):
            rec = mv.get("plan") if isinstance(mv, dict) else None
            plan_work += _plan_record(at, name, rec, vertices, fn)
            at("plan_work", name, PLAN_WORK, plan_work)
            acts = rec.get("actions") if isinstance(rec, dict) else None
            for act in acts if isinstance(acts, list) else ():   # a layer of <= t_states
                replay += t_states * (per_action.get(act, 1) if isinstance(act, str) else 1)
            if replay > limits.move_work:
                break
        if owner == "env":   # the position-free reachability from each sys node
            replay += min(opponent, t_states) * t_states * t_moves
        at("move_work", name, "replay evaluations (task states x moves, per move and node)",
           replay)
    refuted = docs.get("refuted.json")
    if isinstance(refuted, dict):
        at("refuted_pairs", "refuted.json", "refuted pairs", _len(refuted.get("pairs")))


def check_reruns(used: int, limits: AuditLimits = LIMITS,
                 usage: dict[str, int] | None = None) -> None:
    """The refuted pairs a counter-strategy relies on, before any is re-run."""
    _Meter(limits, usage)("rerun_pairs", "refuted.json",
                          "refuted pairs relied on (each re-run on two solvers)", used)


__all__ = ["AuditLimits", "LIMITS", "SpecBeyondLimit", "check_spec", "check_objective",
           "objective_reason", "CHECKED_FORMULA", "check_bundle", "check_reruns",
           "domain_size", "moves_per_state"]
