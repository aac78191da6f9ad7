"""``certify``: run the pipeline on a spec and write its certificate bundle.

Plans for every ``problem`` (ITMP, seed Alg. 2), the mission strategy or
counter-strategy (seed Sec. V), the braking-invariant lemmas (DESIGN.md
"Braking invariant") certified by the trusted core (confirmed by two
solvers on request, beside the mission work), then the bundle of
:mod:`.bundle` with a manifest of claims (:mod:`rimmp_fm.check.claims`).  An UNSAT
claim ("no plan within K_max", "no shorter plan") is first *certified*: each K gets
an unsat certificate of the core's own query from the certifying producer, accepted
by the trusted core before it is written (:mod:`.unsatcerts`; the audit certifies
those again).  Only a claim that got no certificate (none found within the
producer's budget, beyond the audit's limits, rejected by the core, a spec the
core cannot encode) is *confirmed* instead: re-derived by a second SMT backend
(``confirm``) when one is given; a certificate accepted by the core makes that run
redundant.  The claim says which was done, and why a certificate is missing.
Signed files hold no wall-clock time (``timings.json`` is unsigned), so certifying
the same spec twice gives the same bundle.
"""
from __future__ import annotations

import os
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..._version import __version__
from . import bundle as B
from ...check.claims import REFUTED_FILE, lemma_claims, mission_claim, problem_claim
from ..braking.discharge import SOLVERS
from ..braking.obligations import (check_certificates, lemma_rows, lemma_set, lemma_texts,
                                   results_json, write_lemmas, write_texts)
from .readme import readme_text
from .serialize import move_plan_json, plan_json, write_json

if TYPE_CHECKING:
    from ...lang.model import Spec

EXIT_OK, EXIT_FAILS, EXIT_UNKNOWN = 0, 1, 3


@dataclass
class CertifyResult:
    """What :func:`certify` returns: the bundle's path and manifest, and the answers."""

    path: Path
    manifest: dict
    plans: dict[str, Any] = field(default_factory=dict)      # problem name -> PlanResult
    synthesis: Any = None                                     # SynthesisResult | None
    lemmas: dict = field(default_factory=dict)                # lemmas/results.json
    timings: dict = field(default_factory=dict)

    @property
    def claims(self) -> list[dict]:
        return self.manifest["claims"]

    @property
    def exit_code(self) -> int:
        """1 if a property fails (no plan, unrealizable, a refuted lemma), else 3 if
        something is undecided (unknown, disputed, a lemma not discharged), else 0."""
        kinds = {c["kind"] for c in self.claims}
        statuses = {c.get("status") for c in self.claims if c["kind"] == "lemmas"
                    and not c.get("certified")}        # certified lemmas need no solver
        refuted = any(c["kind"] == "lemmas" and c.get("status") == "refuted"
                      for c in self.claims)            # a refuted margin stays a failure
        mission = {c["status"] for c in self.claims if c["kind"] == "mission"}
        if "no-plan" in kinds or "unrealizable" in mission or refuted:
            return EXIT_FAILS
        if "unknown" in kinds or "unknown" in mission or statuses - {"discharged"} \
                or any("disputed" in (c.get("evidence"), c.get("shorter_evidence"))
                       for c in self.claims):
            return EXIT_UNKNOWN
        return EXIT_OK

    def lines(self) -> list[str]:
        """What was certified, one line per claim (for the CLI)."""
        from .serialize import sha256
        digest = sha256(self.path / B.MANIFEST)
        out = [f"certificate bundle: {self.path} (manifest sha256 {digest})"]
        for c in self.claims:
            out.append(f"  {c['id']}: {c['claim']} -- {_tag(c)}")
        return out


def _tag(c: dict) -> str:
    """How a claim is backed, in words: a plan's "no shorter plan" part is said apart
    (certified by unsat certificates, or only confirmed), never folded into the plan's
    "certified"."""
    if c["kind"] == "plan" and c.get("shorter_evidence"):
        return "plan certified; no shorter plan " + (
            c.get("statement_by") or f"not certified ({c['shorter_evidence']})")
    if c["kind"] in ("lemmas", "no-plan") and c.get("statement_by"):
        return c["statement_by"]
    return ("certified" if c.get("certified") else
            c.get("statement_by") or f"not certified ({c.get('evidence')})")


def _other_backend(backend: str) -> str:
    return "cvc5" if backend != "cvc5" else "z3"


def certify(spec: Spec | str | os.PathLike[str], out_dir, *, backend: str = "z3",
            game: str = "spot", jobs: int = 1, confirm: str | None = "auto",
            k_max: int | None = None, timeout: float | None = None,
            lemma_timeout: float | None = 60.0, solvers=SOLVERS, progress: bool = False,
            kmax: int | None = None, confirm_lemmas: bool = False) -> CertifyResult:
    """Run the pipeline on ``spec`` (a Spec, a path or spec text) and write its
    certificate bundle to ``out_dir`` (replacing a previous bundle there).

    ``backend``: SMT backend of ITMP; ``confirm``: the second backend that
    re-derives the unsat claims that got no unsat certificate ("auto": cvc5, or z3
    when ``backend`` is cvc5; None: no confirmation); ``game``: spot or tulip; ``jobs``: worker
    processes for the mission's ITMP calls and the lemma solvers (1 keeps
    the plans reproducible); ``k_max``/``timeout``: as for :func:`rimmp_fm.plan`
    (``kmax=`` is the old spelling of ``k_max``: deprecated);
    ``lemma_timeout``: seconds per lemma and solver; ``solvers``: the two (or
    more) solvers that confirm the lemmas when ``confirm_lemmas`` (then in parallel
    with the plans and the mission; otherwise the lemmas are certified by the trusted
    core alone, and the universal ones carry the release's confirmation,
    :mod:`..braking.confirm`).
    """
    from ...lang.session import as_spec
    from ...tmp import plan
    t0 = time.perf_counter()
    if kmax is not None:
        warnings.warn("certify(kmax=) is deprecated: use k_max=", DeprecationWarning, stacklevel=2)
        if k_max is not None and k_max != kmax:
            raise TypeError("certify() got both k_max and its deprecated spelling kmax")
        k_max = kmax
    kmax = k_max
    spec = as_spec(spec)
    if not spec.text:
        from ...errors import RimmpError
        raise RimmpError("certify needs the spec text (load it with rimmp_fm.load_spec)")
    confirm = _other_backend(backend) if confirm == "auto" else confirm
    _auditable(spec, kmax)
    out = B.prepare(Path(out_dir))
    (out / B.SPEC_FILE).write_text(spec.text, encoding="utf-8")
    timings: dict[str, Any] = {"problems": {}, "lemmas": {}}
    claims: list[dict] = []
    result = CertifyResult(out, {}, timings=timings)

    t1 = time.perf_counter()        # the lemmas first: their work runs beside the rest
    confirming = None
    if confirm_lemmas:              # the solvers read the files: written before they start
        from ..braking.confirm import start as start_confirmation
        entries, robots = lemma_set(spec)
        written = write_lemmas(out, entries)
        confirming = start_confirmation(out, [rel for rel, _ in entries], solvers,
                                        lemma_timeout,
                                        jobs if jobs and jobs > 0 else (os.cpu_count() or 1))
        lemma_work = _Beside(_lemma_work, spec, out, entries, robots, written, fork=False)
    else:
        lemma_work = _Beside(_lemma_work, spec, out)
    timings["lemmas"] = {"seconds": round(time.perf_counter() - t1, 3)}

    try:   # the confirmation's solvers must not outlive a run that fails here
        for p in spec.problems:
            t1 = time.perf_counter()
            res = plan(spec, problem=p.name, backend=backend, k_max=kmax, timeout=timeout,
                       minimize=True)
            result.plans[p.name] = res
            write_json(out / "plans" / f"{p.name}.json", plan_json(res))
            upto = problem_claim(p.name, res).unsat_upto
            from .unsatcerts import certify_no_plan    # the core's unsat encoder, only here
            t2 = time.perf_counter()
            got = certify_no_plan(out, spec, upto, p.name, problem=p.name)
            t3 = time.perf_counter()
            second = None
            if confirm and upto and not got.certified:   # certified: a second run adds nothing
                second = plan(spec, problem=p.name, backend=confirm, k_max=upto - 1,
                              timeout=timeout)
            claim = problem_claim(p.name, res, second, confirm, got.files,
                                  None if got.missing is None else (got.k, got.missing))
            claims.append(claim.to_json())
            timings["problems"][p.name] = {
                "seconds": round(time.perf_counter() - t1, 3),
                "per_k": [round(h.seconds, 4) for h in res.horizons],
                "unsat_certificates_seconds": round(t3 - t2, 3),
                "confirmation_seconds": round(time.perf_counter() - t3, 3)}

        if spec.mission is not None:
            t1 = time.perf_counter()
            result.synthesis = syn = _synthesize(spec, game, backend, jobs, timeout, progress)
            _write_strategy(out, syn, spec)
            claim = mission_claim(syn)
            if claim.rests_on_refuted:
                refuted = refuted_json(spec, syn, backend)
                write_json(out / REFUTED_FILE, refuted)
                from .unsatcerts import write_unsat_certificates
                for i, r in enumerate(refuted["pairs"]):
                    write_unsat_certificates(out, spec, r["k_max"] + 1, f"pair-{i}",
                                             source=r["source"], target=r["target"],
                                             task=spec.mission.task)
            claims.append(claim.to_json())
            timings["mission"] = {"seconds": round(time.perf_counter() - t1, 3)}
    except BaseException:
        if confirming is not None:
            confirming.stop()
        raise

    t1 = time.perf_counter()
    runs = confirming.result() if confirming is not None else None
    entries, robots, written, checked, refutation = lemma_work.result()
    t_wait = time.perf_counter() - t1
    if confirming is None:
        write_texts(out, written)
    rows, versions, seconds = lemma_rows(out, entries, runs, checked, written)
    result.lemmas = results_json(rows, versions, robots, solvers, refutation["status"])
    write_json(out / B.RESULTS, result.lemmas)
    claims += [c.to_json() for c in lemma_claims(result.lemmas)]
    timings["lemmas"] = {"seconds": round(timings["lemmas"]["seconds"]
                                          + time.perf_counter() - t1 - t_wait, 3),
                         "confirmation": "z3 and cvc5 now, beside the mission"
                         if confirming is not None else "at release (universal) / none",
                         "waited_for_confirmation_seconds": round(t_wait, 3),
                         "beside_the_mission_seconds": round(lemma_work.seconds, 3),
                         "per_file": seconds}

    head = {"tool": "rimmp-fm", "tool_version": __version__, "spec": spec.name,
            "spec_file": B.SPEC_FILE,
            "options": {"backend": backend, "confirm": confirm, "game": game, "kmax": kmax},
            "versions": _versions(versions), "claims": claims}
    (out / B.README).write_text(readme_text(head, result.lemmas), encoding="utf-8")
    timings["total_seconds"] = round(time.perf_counter() - t0, 3)
    write_json(out / "timings.json", timings)
    result.manifest = B.write_manifest(out, head, _readable(out))
    return result


def _lemma_work(spec, out: Path, entries=None, robots=None, written=None):
    """The lemmas' share of the main job, none of it on disk: the set the core derives,
    the text of each file (unless given: already written) and the core's verdict on
    every certificate, checked on that very text."""
    if entries is None:
        entries, robots = lemma_set(spec)
        written = lemma_texts(entries)
    checked, refutation = check_certificates(out, entries, written)
    return entries, robots, written, checked, refutation


class _Beside:
    """``fn(*args)`` beside the plans and the mission, in a forked child process where
    the platform forks and ``fork`` is true (else a thread): the lemma work is pure
    Python, so a thread shares the interpreter lock with the main thread's own Python
    work (planning, re-checking every plan) and runs mostly in series with it, while a
    child runs on the other core.  The child hands back its pickled value, read at once
    by a thread of this process, so that the child never waits on a full pipe and
    ends as soon as its work is done.  :meth:`result` waits for it; a child that failed
    or died is not trusted for anything: the work is then done again in this process,
    which returns its value or raises its error.  A run that fails elsewhere just
    leaves it (the command ends and reaps every child).

    ``fork`` must be false while another thread of this process may start a
    subprocess (the lemma solvers of ``--confirm-lemmas``): the child would inherit
    that subprocess's exec-status pipe, and ``subprocess.Popen`` waits until every
    copy of it is closed."""

    def __init__(self, fn, *args, fork: bool = True):
        import threading
        self._fn, self._args = fn, args
        self._value: Any = None
        self._error: BaseException | None = None
        self._got: Any = None
        self.seconds = 0.0
        self._t0 = time.perf_counter()
        self._proc = None
        if fork and hasattr(os, "fork"):
            import multiprocessing
            ctx = multiprocessing.get_context("fork")
            conn, child = ctx.Pipe(duplex=False)
            self._proc = ctx.Process(target=_beside_child, args=(child, fn, args), daemon=True,
                                     name="rimmp-lemma-work")
            self._proc.start()
            child.close()
            self._thread = threading.Thread(target=self._read, args=(conn,), daemon=True,
                                            name="rimmp-lemma-work-reader")
        else:
            self._thread = threading.Thread(target=self._run, daemon=True,
                                            name="rimmp-lemma-work")
        self._thread.start()

    def _read(self, conn) -> None:
        try:
            self._got = conn.recv()
        except (EOFError, OSError):
            pass                        # the child died: no value from it
        finally:
            conn.close()

    def _run(self) -> None:
        try:
            self._value = self._fn(*self._args)
        except BaseException as e:      # handed to the main thread by result()
            self._error = e
        self.seconds = time.perf_counter() - self._t0

    def result(self):
        self._thread.join()
        if self._proc is not None:
            self._proc.join()
            got = self._got
            if isinstance(got, tuple) and len(got) == 3 and got[0] == "ok":
                self.seconds = got[2]
                return got[1]
            self._run()                 # again here: its own value, or its own error
        if self._error is not None:
            raise self._error
        return self._value


def _beside_child(conn, fn, args) -> None:
    """The forked child of :class:`_Beside`: ``fn(*args)``'s value, pickled, or word
    that it failed (the parent then does the work itself)."""
    t0 = time.perf_counter()
    try:
        conn.send(("ok", fn(*args), time.perf_counter() - t0))
    except BaseException:
        try:
            conn.send(("failed", None, 0.0))
        except BaseException:
            pass
    finally:
        conn.close()


def _auditable(spec, kmax) -> None:
    """Refuse up front (RimmpError: exit 2, the limit named) a spec whose bundle its own
    audit would call malformed: the audit's limits on the spec (horizons, problems,
    robots, mission size) are the pipeline's too."""
    from ...check.limits import LIMITS, check_spec
    from ...check.reader import BundleFormatError
    from ...errors import RimmpError
    try:
        check_spec(spec, {"kmax": kmax}, LIMITS)
    except BundleFormatError as e:
        raise RimmpError(f"{spec.file or e.file}: its audit would refuse this spec's bundle "
                         f"as malformed: {e.reason}") from None


def _readable(out: Path) -> dict[str, str]:
    """Every file of the written bundle through the audit's strict reader (numbers
    within its caps, strict JSON): a bundle the audit would call malformed is refused
    (RimmpError, exit 2, the file and the cap named), never left as an answer.  Returns
    each file's sha256 for the manifest, from the same bytes (each file read once)."""
    import hashlib
    from ...check import reader as R
    from ...errors import RimmpError
    digests: dict[str, str] = {}
    try:
        for name in B.bundle_files(out):
            data = R.read_bytes(out, name)
            digests[name] = hashlib.sha256(data).hexdigest()
            if name.endswith(".json"):
                _numbers(R.loads(data, name), name)
    except (R.BundleFormatError, R.BadNumber) as e:
        raise RimmpError(f"the bundle exceeds what its audit reads ({e}); numbers in a "
                         f"bundle have at most {R.MAX_DIGITS} digits") from None
    return digests


def _numbers(doc, name: str) -> None:
    """No string in ``doc`` holds a run of more digits than the reader's cap (BadNumber);
    the reader's own checks of every number the audit uses come with the audit."""
    import re
    from ...check.reader import MAX_DIGITS, BadNumber
    long_run = re.compile(r"\d{%d,}" % (MAX_DIGITS + 1))
    stack = [doc]
    while stack:
        x = stack.pop()
        if isinstance(x, dict):
            stack += x.values()
        elif isinstance(x, list):
            stack += x
        elif isinstance(x, str) and long_run.search(x):
            raise BadNumber(f"{name}: a number of more than {MAX_DIGITS} digits")


def _synthesize(spec, game, backend, jobs, timeout, progress):
    """The mission through synth's own planner (batched sessions, symmetry reuse, carried
    plans re-checked): the arena keeps each plan's states (``Arena.witnesses``), which is
    all the bundle needs, so no move is planned twice."""
    from ...mission import synthesize
    from ...mission.planners import ItmpPlanner
    planner = None
    if spec.mission.system is None:
        planner = ItmpPlanner(backend, spec.mission.horizon, timeout=timeout)
    return synthesize(spec, game=game, backend=backend, jobs=jobs if jobs and jobs > 0 else None,
                      planner=planner, progress=progress)


def _write_strategy(out: Path, syn, spec) -> str | None:
    """strategy.json / counter_strategy.json: the outcome graph and the plan of every
    computed system move on it (once per source/target pair)."""
    g = syn.graph
    if g is None:
        return None
    data = g.to_json(syn.arena)
    name = "strategy.json" if g.owner == "sys" else "counter_strategy.json"
    task, k_max = spec.mission.task, spec.mission.horizon
    doc = {"owner": data["owner"], "game": syn.counter_strategy_game or syn.game,
           "computed_moves": bool(syn.arena.computed), **data, "moves": []}
    if syn.arena.computed:
        by_id = {n.id: n for n in g.nodes}
        seen = set()
        for a, b, mv in g.edges:
            na, nb = by_id[a], by_id[b]
            if na.turn != "sys" or (na.state, nb.state) in seen:
                continue
            seen.add((na.state, nb.state))
            rec = syn.arena.plans.get((na.state, nb.state))
            if rec is not None and rec.get("actions"):
                states = syn.arena.witnesses.get((na.state, nb.state))
                doc["moves"].append({"source": syn.arena.space.as_dict(syn.arena.states[na.state]),
                                     "target": syn.arena.space.as_dict(syn.arena.states[nb.state]),
                                     "plan": move_plan_json(rec, states, task, k_max)})
    write_json(out / name, doc)
    return name


def refuted_json(spec, syn, backend: str) -> dict:
    """refuted.json: every (source, target) pair ITMP answered UNSAT while building the
    mission graph, with its K_max and each K's answer (an ITMP unsat is unsat at every
    K <= K_max), so that the audit can re-run them and check that the
    counter-strategy misses no system move."""
    arena, k_max = syn.arena, spec.mission.horizon
    space = arena.space
    pairs = sorted(arena.refuted, key=lambda p: (space.key(p[0]), space.key(p[1])))
    rows = [{"source": space.as_dict(a), "target": space.as_dict(b),
             "k_max": k_max, "answers": {backend: ["unsat"] * (k_max + 1)}}
            for a, b in pairs]
    return {"task": spec.mission.task, "k_max": k_max, "backend": backend, "pairs": rows}


def _versions(lemma_versions: dict) -> dict:
    out = dict(lemma_versions)
    try:
        import spot
        out["spot"] = spot.version()
    except ImportError:  # pragma: no cover - spot is a dependency
        pass
    return out


__all__ = ["certify", "CertifyResult"]
