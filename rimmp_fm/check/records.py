"""The bundle's records against its claims: the claim table, every bound, the files.

What an audit decides about the bundle's own files before (and apart from) any
solver run, each a function of the re-loaded spec, the typed claims
(:mod:`.claims`) and the parsed JSON (:mod:`.reader`), returning failures
(:class:`.verdict.AuditFailure`) instead of raising:

- :func:`file_hashes`: every listed file present with its sha256, nothing
  unlisted; :func:`manifest_head` and :func:`spec_name`: the manifest's free
  text (tool, version) and the spec it names;
- :func:`claim_table`: exactly one claim per expected id (problems, mission,
  lemma sets), each exactly what its facts give; :func:`mission_shape`: the
  mission claim's kind of moves is the spec's;
- :func:`problem_record`: a plan record matches its claim (status, K_max,
  per-K answers), K <= the problem's horizon, the recorded ``kmax`` and K_max,
  and the plan passes :func:`.plan.check_plan`;
- :func:`refuted_record`: refuted.json values the mission's variables and
  answers unsat at every K up to the mission's horizon;
- :func:`mission_record`: the strategy's owner, every computed move's plan
  (K <= the mission's horizon, :func:`.plan.check_plan`) and the outcome graph
  (:func:`.strategy.check_outcome`);
- :func:`needed_files` / :func:`unneeded`: every listed file is one a claim
  needs (a bogus ``strategy.json`` next to a counter-strategy is refused);
  :func:`duplicate_rows`: results.json lists each lemma once.

Malformed content may still raise (ValueError, TypeError, KeyError): the
auditor reports that as a failure of the file.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from ..status import GameStatus, SolverStatus
from .claims import REFUTED_FILE, Claim, MissionClaim, ProblemClaim, claim_from_json
from .verdict import AuditFailure, failure, shown

MANIFEST = "manifest.json"
SPEC_FILE = "spec.rimmp"
README = "README.txt"


def file_hashes(root: Path, files: Mapping[str, str]
                ) -> tuple[list[AuditFailure], set[str], int]:
    """(failures, the files that failed, how many matched): every listed file present
    with the manifest's sha256, and no unlisted file but the manifest and the unsigned
    ones (the reader refuses symlinks and special files)."""
    from . import reader as R
    present = R.list_files(root)
    out: list[AuditFailure] = []
    bad: set[str] = set()
    for name, digest in files.items():
        if not (Path(root) / name).is_file():
            out.append(failure(name, "missing (listed in the manifest)"))
            bad.add(name)
        elif R.sha256_file(root, name) != digest:
            out.append(failure(name, "sha256 differs from the manifest: modified after signing"))
            bad.add(name)
    for name in present:
        if name not in files and name != R.MANIFEST and name not in R.UNSIGNED:
            out.append(failure(name, "not listed in the manifest (unsigned content)"))
    return out, bad, len(files) - len(bad)


def spec_name(spec: Any, m: Mapping[str, Any]) -> list[AuditFailure]:
    """The re-loaded spec is the one the manifest names."""
    if spec.name != m.get("spec"):
        return [failure(SPEC_FILE, f"spec '{spec.name}', but the manifest says "
                                   f"'{shown(m.get('spec'))}'")]
    return []


def mission_shape(spec: Any, c: MissionClaim) -> list[AuditFailure]:
    """The mission claim's kind of moves is the spec's (computed iff no system block),
    and so is its reading (``reads rounds`` or every state)."""
    if c.computed != (spec.mission.system is None):
        return [failure(MANIFEST, "computed_moves does not match the spec's mission", c.id)]
    if c.rounds != (getattr(spec.mission, "reads", "states") == "rounds"):
        return [failure(MANIFEST, "the claim's reading ('reads') is not the spec's mission's",
                        c.id)]
    return []


_VERSION = re.compile(r"[0-9A-Za-z][0-9A-Za-z.+-]{0,63}")


def manifest_head(m: Mapping[str, Any]) -> list[AuditFailure]:
    """The manifest's free text that reaches the regenerated README: the tool and its
    version must be a version string (no newline, no control character)."""
    out = []
    if m.get("tool") != "rimmp-fm":
        out.append(failure(MANIFEST, f"'tool' is {shown(repr(m.get('tool')))}, not 'rimmp-fm'"))
    v = m.get("tool_version")
    if not isinstance(v, str) or not _VERSION.fullmatch(v):
        out.append(failure(MANIFEST, f"'tool_version' {shown(repr(v))} is not a version string"))
    return out


def duplicate_rows(rows: Any, file: str) -> list[AuditFailure]:
    """results.json lists each lemma file once (a second row would be printed twice
    but checked once)."""
    seen: set[Any] = set()
    out = []
    for r in rows if isinstance(rows, list) else ():
        name = r.get("file") if isinstance(r, dict) else None
        if name in seen:
            out.append(failure(file, f"lemma {shown(repr(name))} is listed twice"))
        seen.add(name)
    return out


def expected_ids(spec: Any, lemma_scopes: Sequence[str]) -> list[str]:
    """The claim ids a bundle of ``spec`` must hold: one per problem, the mission,
    one per lemma scope (``universal``, ``robot R``)."""
    ids = [f"problem {p.name}" for p in spec.problems]
    if spec.mission is not None:
        ids.append("mission")
    return ids + [f"braking invariant ({s})" for s in lemma_scopes]


def claim_table(raw: Sequence[Any], want: Sequence[str]
                ) -> tuple[list[Claim], list[AuditFailure]]:
    """The typed claims, exactly one per id in ``want``: duplicate, missing, unknown
    or extra claims, and claims that are not what their facts give, are failures."""
    out: list[AuditFailure] = []
    seen: dict[str, Claim | None] = {}
    for i, d in enumerate(raw):
        cid = d.get("id") if isinstance(d, dict) else None
        if not isinstance(cid, str):
            out.append(failure(MANIFEST, f"claim {i} has no id"))
            continue
        if cid in seen:
            out.append(failure(MANIFEST, "a second claim with this id (claims must be unique)",
                               cid))
            seen[cid] = None
            continue
        try:
            seen[cid] = claim_from_json(d)
        except ValueError as e:
            out.append(failure(MANIFEST, str(e), cid))
            seen[cid] = None
            continue
        if cid not in want:
            out.append(failure(MANIFEST, "not a claim this spec has (unknown problem, mission "
                                         "or lemma set)", cid))
            seen[cid] = None
    for cid in want:
        if cid not in seen:
            out.append(failure(MANIFEST, "missing: the spec needs this claim", cid))
    for cid, c in seen.items():
        if c is not None and cid != c.id:
            out.append(failure(MANIFEST, "the id does not match the claim's subject", cid))
            seen[cid] = None
    return [c for c in seen.values() if c is not None], out


# ------------------------------------------------------------ plans
def problem_bound(spec: Any, problem: Any) -> int | None:
    """The K a problem's plans may not exceed: its horizon, else the mission's."""
    if problem.horizon is not None:
        return int(problem.horizon)
    return spec.mission.horizon if spec.mission is not None else None


def problem_record(spec: Any, c: ProblemClaim, d: Any, options: Mapping[str, Any]
                   ) -> list[AuditFailure]:
    """Plan record ``d`` of claim ``c`` against the claim, the bounds and the plan
    checker (``options``: the manifest's, for the recorded ``kmax``)."""
    from .decode import plan_from_json
    from .plan import check_plan
    f = c.file
    if not isinstance(d, dict):
        raise ValueError("a plan record must be an object")
    if d.get("status") != str(c.status):
        return [failure(f, f"the claim is '{shown(c.to_json()['claim'])}' but the record's "
                           f"status is {d.get('status')!r}", c.id)]
    out: list[AuditFailure] = []
    if d.get("k_max") != c.k_max or d.get("problem") != c.problem:
        out.append(failure(f, f"the record's k_max {d.get('k_max')!r} / problem "
                              f"{d.get('problem')!r} do not match the claim", c.id))
    horizons = d.get("horizons")
    mine = [h.get("status") for h in horizons] if isinstance(horizons, list) \
        and all(isinstance(h, dict) for h in horizons) else None
    primary = dict(c.answers).get(d.get("backend"))   # type: ignore[arg-type]
    if mine is None or primary is None or [str(x) for x in primary] != mine:
        out.append(failure(f, "the record's per-K answers are not the claim's answers of "
                              f"{d.get('backend')!r}", c.id))
    problem = spec.problem(c.problem)
    kmax_option = options.get("kmax")
    bound = problem_bound(spec, problem)
    searched = kmax_option if kmax_option is not None else bound
    if c.k_max != searched:
        out.append(failure(MANIFEST, f"k_max {c.k_max} is not the K_max the bundle's options "
                                     f"give ({searched})", c.id))
    if c.status != SolverStatus.SAT:
        return out
    k = len(d.get("actions") or [])
    if d.get("k") != k or c.k != k:
        out.append(failure(f, f"the claim says K={c.k}, the record k={d.get('k')!r}, but it "
                              f"has {k} actions", c.id))
    for what, limit in (("the problem's horizon", bound), ("the recorded kmax", kmax_option),
                        ("K_max", c.k_max)):
        if isinstance(limit, int) and k > limit:
            out.append(failure(f, f"a plan with K={k} exceeds {what} ({limit})", c.id))
    types = spec.task(problem.task).var_types()
    check = check_plan(spec, plan_from_json(d, types), problem=problem)
    out += [failure(f, f"check_plan: {x}", c.id) for x in check.failures]
    return out


# ------------------------------------------------------------ the mission
def key(s: Any) -> tuple[Any, ...]:
    return tuple(sorted(dict(s or {}).items()))


def show_state(s: Any) -> str:
    return ", ".join(f"{k}={v}" for k, v in sorted(dict(s or {}).items()))


def refuted_record(spec: Any, c: MissionClaim, doc: Any
                   ) -> tuple[list[dict[str, Any]], list[AuditFailure]]:
    """(the refuted pairs, failures) of refuted.json: each pair values the mission's
    variables, with K_max the mission's horizon and every K's answer unsat."""
    mission = spec.mission
    rows = doc.get("pairs") if isinstance(doc, dict) else None
    if not isinstance(rows, list) or doc.get("k_max") != mission.horizon \
            or doc.get("task") != mission.task:
        raise ValueError("needs 'pairs', the mission's task and its horizon as 'k_max'")
    out: list[AuditFailure] = []
    if len(rows) != c.refuted:
        out.append(failure(REFUTED_FILE, f"{len(rows)} pairs, the claim says {c.refuted}",
                           c.id))
    names = {v.name for v in mission.variables}
    for i, r in enumerate(rows):
        if not isinstance(r, dict) or set(r) != {"source", "target", "k_max", "answers"}:
            raise ValueError(f"pair {i} needs exactly source, target, k_max and answers")
        if not all(isinstance(r[k], dict) and set(r[k]) == names for k in ("source", "target")):
            raise ValueError(f"pair {i}: source and target must value the mission variables")
        if r["k_max"] != mission.horizon or not isinstance(r["answers"], dict) \
                or not r["answers"] or any(a != ["unsat"] * (mission.horizon + 1)
                                            for a in r["answers"].values()):
            out.append(failure(REFUTED_FILE, f"pair {i}: K_max must be the mission's horizon "
                                             f"({mission.horizon}) and every K's answer unsat",
                               c.id))
    return rows, out


@dataclass
class MissionCheck:
    """What :func:`mission_record` found: failures, what was checked, and which
    refuted pairs the strategy check relied on."""

    failures: list[AuditFailure] = field(default_factory=list)
    refuted_used: frozenset[Any] = frozenset()
    nodes: int = 0
    moves: int = 0


def mission_record(spec: Any, c: MissionClaim, doc: Any,
                   refuted_rows: Sequence[Mapping[str, Any]]) -> MissionCheck:
    """The strategy (counter-strategy) file ``doc`` of claim ``c``: its owner, every
    computed move's plan within the mission's horizon, and the outcome graph."""
    from .decode import plan_from_json
    from .plan import check_plan
    from .strategy import Evidence, check_outcome
    mission = spec.mission
    owner = "sys" if c.status == GameStatus.REALIZABLE else "env"
    file = str(c.file)
    res = MissionCheck()
    if not isinstance(doc, dict) or doc.get("owner") != owner:
        has = doc.get("owner") if isinstance(doc, dict) else None
        res.failures.append(failure(file, f"owner {has!r}, but the claim needs {owner!r}", c.id))
        return res
    plans: dict[Any, Any] = {}
    task = None
    if c.computed:
        task = spec.task(mission.task)
        types = task.var_types()
        for i, mv in enumerate(doc.get("moves") or []):
            src, dst, rec = mv.get("source"), mv.get("target"), mv.get("plan") or {}
            plans[(key(src), key(dst))] = rec
            where = f"move {i} ({show_state(src)} -> {show_state(dst)})"
            k = len(rec.get("actions") or [])
            if rec.get("k") != k:
                res.failures.append(failure(file, f"{where}: k {rec.get('k')!r} but {k} "
                                                  "actions", c.id))
            if mission.horizon is not None and k > mission.horizon:
                res.failures.append(failure(file, f"{where}: a plan with K={k} exceeds the "
                                                  f"mission's horizon ({mission.horizon})", c.id))
            check = check_plan(spec, plan_from_json(rec, types), source=src, target=dst,
                               task=task.name)
            res.failures += [failure(file, f"{where}: check_plan: {x}", c.id)
                             for x in check.failures]
    refuted = frozenset((key(r["source"]), key(r["target"])) for r in refuted_rows) \
        if c.rests_on_refuted else None
    graph = {k: doc.get(k) for k in ("owner", "nodes", "initial", "edges")}
    outcome = check_outcome(mission, graph, None, Evidence(plans, task, refuted, mission.horizon))
    res.refuted_used = frozenset(outcome.refuted_used)
    res.failures += [failure(file, f"verify: {x}", c.id) for x in outcome.failures]
    res.nodes, res.moves = len(graph["nodes"] or ()), len(plans)
    return res


def used_pairs(rows: Sequence[Mapping[str, Any]], used: frozenset[Any]
               ) -> list[tuple[int, Mapping[str, Any]]]:
    """(index, row) of the refuted pairs the strategy check relied on, in a canonical
    order (by state), not the file's: the author does not choose which runs first."""
    picked = [(i, r) for i, r in enumerate(rows) if (key(r["source"]), key(r["target"])) in used]
    return sorted(picked, key=lambda ir: repr((key(ir[1]["source"]), key(ir[1]["target"]))))


# ------------------------------------------------------------ files
def pair_certificate(name: str) -> tuple[int, int] | None:
    """(pair, K) of a refuted pair's unsat certificate ``unsat/pair-<i>/k<K>.json``."""
    m = _PAIR_CERT.fullmatch(name)
    return (int(m[1]), int(m[2])) if m else None


_PAIR_CERT = re.compile(r"unsat/pair-(0|[1-9][0-9]{0,8})/k(0|[1-9][0-9]{0,8})\.json")


def needed_files(claims: Iterable[Claim], fixed: Iterable[str]) -> set[str]:
    """The files the claims need (each claim's own, which its facts give), and the
    ``fixed`` ones every bundle of the spec has (spec copy, README, refutation...)."""
    out = set(fixed)
    for c in claims:
        out |= set(c.to_json().get("files") or ())
    return out


def could_need(missing_ids: Iterable[str]) -> tuple[set[str], tuple[str, ...]]:
    """(names, folder prefixes) of the files the claims in ``missing_ids`` (expected but
    missing or refused, already failures) might need: not reported a second time."""
    names: set[str] = set()
    prefixes: list[str] = []
    for cid in missing_ids:
        if cid.startswith("problem "):
            names.add(f"plans/{cid.removeprefix('problem ')}.json")
            prefixes.append(f"unsat/{cid.removeprefix('problem ')}/")   # its "no" certificates
        elif cid == "mission":
            names |= {"strategy.json", "counter_strategy.json", REFUTED_FILE}
            prefixes.append("unsat/pair-")          # the refuted pairs' certificates
        else:
            prefixes.append("lemmas/")
    return names, tuple(prefixes)


def unneeded(listed: Iterable[str], needed: set[str], missing_ids: Iterable[str] = ()
             ) -> list[AuditFailure]:
    """A failure for every listed file no claim needs (the audit cannot check it)."""
    maybe, prefixes = could_need(missing_ids)
    return [failure(name, "listed in the manifest, but no claim needs this file (the audit "
                          "cannot check it)") for name in sorted(listed)
            if name not in needed and name not in maybe and not name.startswith(prefixes)]


__all__ = ["REFUTED_FILE", "file_hashes", "spec_name", "mission_shape", "manifest_head",
           "duplicate_rows", "expected_ids", "claim_table", "problem_bound", "problem_record",
           "refuted_record", "MissionCheck", "mission_record", "used_pairs", "needed_files",
           "could_need", "unneeded", "key", "show_state"]
