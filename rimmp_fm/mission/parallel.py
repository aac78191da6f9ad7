"""Running the ITMP calls of the mission graph: serially, in processes, on dask.

What crosses a process boundary is plain data: the spec as its text and file
name (each worker re-loads it once and caches it), the planner (a picklable
callable, e.g. :class:`~.planners.ItmpPlanner`) and the two states as dicts.
What comes back is a plan record ``{"status", "plan"}``
(:func:`~.planners.plan_record`).  A runner returns the records in the order
of the pairs it was given, whatever order they completed in, so the mission
graph does not depend on the parallelism.
"""
from __future__ import annotations

import hashlib
import pickle
from typing import Callable, Sequence

from .planners import plan_record

Pair = tuple[dict, dict]
OnDone = Callable[[dict], None]

_SPECS: dict[str, object] = {}      # worker-side cache: payload digest -> Spec


def spec_payload(spec) -> tuple:
    """What a worker needs to rebuild ``spec``: its text if known, else the pickled model."""
    if getattr(spec, "text", None):
        return ("text", spec.text, spec.file)
    return ("pickle", pickle.dumps(spec), None)


def _spec_from(payload: tuple):
    kind, data, file = payload
    raw = data.encode() if isinstance(data, str) else data
    key = hashlib.sha256(raw).hexdigest()
    if key not in _SPECS:
        if kind == "text":
            from ..lang.load import load_spec
            _SPECS[key] = load_spec(data, file=file)
        else:
            _SPECS[key] = pickle.loads(data)
    return _SPECS[key]


def run_pair(payload: tuple, planner, source: dict, target: dict) -> dict:
    """One ITMP call in a worker (module-level, so it pickles by reference)."""
    return plan_record(planner(_spec_from(payload), source, target))


class SerialRunner:
    """Calls the planner in this process (the spec object is used directly)."""

    def __init__(self, spec, planner):
        self.spec, self.planner = spec, planner

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return None

    def run(self, pairs: Sequence[Pair], on_done: OnDone) -> list[dict]:
        out = []
        for src, dst in pairs:
            rec = plan_record(self.planner(self.spec, src, dst))
            on_done(rec)
            out.append(rec)
        return out


_WORKER: dict = {}


def _init_worker(payload, planner) -> None:
    _WORKER["payload"], _WORKER["planner"] = payload, planner


def _worker_pair(src: dict, dst: dict) -> dict:
    return run_pair(_WORKER["payload"], _WORKER["planner"], src, dst)


def _ready() -> bool:
    return True


class ProcessRunner:
    """``jobs`` local worker processes (concurrent.futures, the platform's start method).

    All workers are started here, before any progress-bar thread exists (with
    the ``fork`` start method a thread must not be running while forking).
    With ``spawn``/``forkserver`` (macOS, Windows, Python >= 3.14) a script
    using ``jobs > 1`` needs the usual ``if __name__ == "__main__":`` guard.
    """

    def __init__(self, spec, planner, jobs: int):
        import concurrent.futures as cf
        self._cf = cf
        self._pool = cf.ProcessPoolExecutor(max_workers=jobs, initializer=_init_worker,
                                            initargs=(spec_payload(spec), planner))
        for f in [self._pool.submit(_ready) for _ in range(jobs)]:
            f.result()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._pool.shutdown(wait=True, cancel_futures=True)

    def run(self, pairs: Sequence[Pair], on_done: OnDone) -> list[dict]:
        futures = [self._pool.submit(_worker_pair, src, dst) for src, dst in pairs]
        for f in self._cf.as_completed(futures):
            on_done(f.result())
        return [f.result() for f in futures]


class DaskRunner:
    """The ITMP calls as tasks on a dask.distributed cluster at ``address``."""

    def __init__(self, spec, planner, address):
        try:
            from dask.distributed import Client
        except ImportError:
            from ..errors import SolverNotAvailable
            raise SolverNotAvailable("--scheduler needs dask.distributed: "
                                     "pip install 'dask[distributed]'") from None
        from ..errors import restore_pickling
        restore_pickling()  # importing distributed registered our exceptions with tblib
        self._client = Client(address)
        self._payload = self._client.scatter(spec_payload(spec), broadcast=True)
        self._planner = planner

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._client.close()

    def run(self, pairs: Sequence[Pair], on_done: OnDone) -> list[dict]:
        from dask.distributed import as_completed
        if not pairs:
            return []
        futures = self._client.map(run_pair, [self._payload] * len(pairs),
                                   [self._planner] * len(pairs),
                                   [p[0] for p in pairs], [p[1] for p in pairs], pure=False)
        for f in as_completed(futures):
            on_done(f.result())
        return self._client.gather(futures)


def make_runner(spec, planner, jobs: int = 1, scheduler=None):
    """The runner for the requested parallelism (dask wins over ``jobs``)."""
    if scheduler is not None:
        return DaskRunner(spec, planner, scheduler)
    if jobs is not None and jobs > 1:
        return ProcessRunner(spec, planner, jobs)
    return SerialRunner(spec, planner)
