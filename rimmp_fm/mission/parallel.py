"""Running the ITMP calls of the mission graph: serially, in processes, on dask.

What crosses a process boundary is plain data: the spec as its text and file
name (each worker re-loads it once and caches it), the planner (a picklable
callable, e.g. :class:`~.planners.ItmpPlanner`) and the two states as dicts.
What comes back is a plan record ``{"status", "plan"}``
(:func:`~.planners.plan_record`).  A runner returns the records in the order
of the pairs it was given, whatever order they completed in, so the mission
graph does not depend on the parallelism.  A "target" may also be a batch
(:class:`~.planners.Targets`: every candidate of one source in one ITMP
session) or answers to carry to other pairs of their problem class
(:class:`~.planners.Carry`: the independent checks of the carried plans).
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
        from .. import cancel
        out = []
        for src, dst in pairs:
            cancel.check()
            rec = plan_record(self.planner(self.spec, src, dst))
            on_done(rec)
            out.append(rec)
        return out


_WORKER: dict = {}


def _init_worker(payload, planner) -> None:
    _quiet_worker()
    _WORKER["payload"], _WORKER["planner"] = payload, planner


def _quiet_worker() -> None:
    """Ctrl-C reaches the whole process group: the parent stops the workers, so they
    ignore SIGINT (no worker tracebacks), and die with their parent (no orphans)."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:  # Linux: SIGTERM when the parent dies, even if it is killed with SIGKILL
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        pass


def _worker_pair(src: dict, dst: dict) -> dict:
    return run_pair(_WORKER["payload"], _WORKER["planner"], src, dst)


def _ready() -> bool:
    return True


def unknown_record(reason: str) -> dict:
    """The record of an ITMP call that gave no answer (a lost worker): adds no move."""
    return {"status": "unknown", "plan": {"status": "unknown", "reason": reason}}


class ProcessRunner:
    """At most ``jobs`` local worker processes (concurrent.futures, the platform's start
    method), never more than the calls waiting to run.

    The pool is started by the first :meth:`run` with ``min(jobs, pairs)``
    workers and restarted larger when a later layer has more pairs waiting
    than it has workers (``--jobs 1000`` for 108 calls starts at most 108).
    Workers ignore SIGINT; an interrupt (:mod:`rimmp_fm.cancel`) terminates
    them, and leaving the runner always reaps them.  With
    ``spawn``/``forkserver`` (macOS, Windows, Python >= 3.14) a script using
    ``jobs > 1`` needs the usual ``if __name__ == "__main__":`` guard.
    """

    def __init__(self, spec, planner, jobs: int):
        import concurrent.futures as cf
        from .. import cancel
        self._cf = cf
        self.jobs = max(1, int(jobs))
        self._initargs = (spec_payload(spec), planner)
        self._pool = None
        self.size = 0
        self._remove = cancel.on_cancel(self._terminate)

    def _ensure(self, waiting: int) -> None:
        want = min(self.jobs, max(1, waiting))
        if self._pool is not None and self.size >= want:
            return
        if self._pool is not None:
            self._pool.shutdown(wait=True)
        self._pool = self._cf.ProcessPoolExecutor(max_workers=want, initializer=_init_worker,
                                                  initargs=self._initargs)
        self.size = want
        for f in [self._pool.submit(_ready) for _ in range(want)]:
            f.result()

    def _terminate(self) -> None:
        pool = self._pool
        if pool is None:
            return
        for proc in list(getattr(pool, "_processes", {}).values()):
            try:
                proc.terminate()
            except Exception:
                pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._remove()
        if self._pool is None:
            return None
        if exc and exc[0] is not None:  # interrupted or failed: stop the workers now
            self._terminate()
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._pool = None
        return None

    def run(self, pairs: Sequence[Pair], on_done: OnDone) -> list[dict]:
        from .. import cancel
        if not pairs:
            return []
        cancel.check()
        self._ensure(len(pairs))
        futures = [self._pool.submit(_worker_pair, src, dst) for src, dst in pairs]
        for f in self._cf.as_completed(futures):
            cancel.check()
            on_done(f.result())
        return [f.result() for f in futures]


class DaskRunner:
    """The ITMP calls as tasks on a dask.distributed cluster at ``address``.

    An unreachable scheduler is a :class:`~rimmp_fm.errors.RimmpError` after
    ``connect_timeout`` seconds.  A task whose worker died is retried once on
    another worker by the scheduler (``allowed_failures``); if that one dies
    too, the call is recorded as unknown (it adds no move, so nothing is
    claimed from it).
    """

    no_workers_timeout = 30.0  # seconds without any worker before the rest is unknown

    def __init__(self, spec, planner, address, connect_timeout: float = 5.0):
        try:
            from dask.distributed import Client
        except ImportError:
            from ..errors import SolverNotAvailable
            raise SolverNotAvailable("--scheduler needs dask.distributed: "
                                     "pip install 'dask[distributed]'") from None
        import dask
        from ..errors import RimmpError, restore_pickling
        restore_pickling()  # importing distributed registered our exceptions with tblib
        _probe_scheduler(address, connect_timeout)
        try:
            with dask.config.set({"distributed.comm.timeouts.connect": f"{connect_timeout}s"}):
                self._client = Client(address, timeout=f"{connect_timeout}s")
        except (OSError, TimeoutError, ValueError) as e:
            raise RimmpError(f"cannot reach the dask scheduler at {address}: "
                             f"{type(e).__name__}: {e}") from None
        try:  # one retry on another worker after a worker died running a task
            self._client.run_on_scheduler(_allow_one_retry)
        except Exception:
            pass
        # the spec travels inside each task (a few kB of text), not scattered: scattered
        # data dies with its worker, and the calls on it could not be retried
        self._payload = spec_payload(spec)
        self._address = address
        self._planner = planner
        self._futures: list = []
        from .. import cancel
        self._remove = cancel.on_cancel(self._cancel)

    def _cancel(self) -> None:
        if self._futures:
            self._client.cancel(self._futures)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._remove()
        try:
            if self._futures:
                self._client.cancel(self._futures)
        finally:
            self._client.close(timeout=2)
        return None

    def run(self, pairs: Sequence[Pair], on_done: OnDone) -> list[dict]:
        from .. import cancel
        if not pairs:
            return []
        cancel.check()
        from distributed.comm.core import CommClosedError
        from ..errors import RimmpError
        try:
            futures = self._client.map(run_pair, [self._payload] * len(pairs),
                                       [self._planner] * len(pairs),
                                       [p[0] for p in pairs], [p[1] for p in pairs],
                                       pure=False)
            self._futures = futures
            out = self._collect(futures, on_done)
        except (CommClosedError, OSError) as e:
            cancel.check()
            raise RimmpError(f"lost the dask scheduler at {self._address}: {e}") from None
        self._futures = []
        return [out[f.key] for f in futures]

    def _collect(self, futures, on_done: OnDone) -> dict:
        """The records by key, as they complete; if the cluster has had no worker for
        :attr:`no_workers_timeout` seconds, the calls still waiting are unknown."""
        import time

        from dask.distributed import wait
        from .. import cancel
        out: dict = {}
        pending = set(futures)
        idle_since = None
        while pending:
            cancel.check()
            try:
                done, pending = wait(list(pending), timeout=2.0, return_when="FIRST_COMPLETED")
                pending = set(pending)
            except TimeoutError:
                done = set()
            for f in done:
                out[f.key] = rec = self._result(f)
                on_done(rec)
            if done or self._client.scheduler_info().get("workers"):
                idle_since = None
                continue
            idle_since = idle_since or time.monotonic()
            if time.monotonic() - idle_since > self.no_workers_timeout:
                self._client.cancel(list(pending))
                for f in pending:
                    out[f.key] = rec = unknown_record("no dask worker was left to run this call")
                    on_done(rec)
                pending = set()
        return out

    @staticmethod
    def _result(f) -> dict:
        try:
            return f.result()
        except Exception as e:
            from distributed.scheduler import KilledWorker
            if isinstance(e, KilledWorker):
                return unknown_record("the dask workers running this call died twice")
            if isinstance(e, RuntimeError) and "deserializ" in str(e):
                from ..errors import RimmpError
                raise RimmpError("the dask cluster cannot run rimmp-fm's calls (install the "
                                 f"same rimmp-fm on the scheduler and workers): {e}") from None
            raise


def _probe_scheduler(address: str, timeout: float) -> None:
    """Fail at once, not after dask's connect retries, when nothing listens at a
    tcp:// address."""
    import socket
    from ..errors import RimmpError
    if not address.startswith("tcp://"):
        return
    host, _, port = address[len("tcp://"):].rpartition(":")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout).close()
    except (OSError, ValueError) as e:
        raise RimmpError(f"cannot reach the dask scheduler at {address}: "
                         f"{getattr(e, 'strerror', None) or e}") from None


def _allow_one_retry(dask_scheduler=None) -> None:
    """On the scheduler: a task is lost (KilledWorker) after two workers died running it."""
    if dask_scheduler is not None:
        dask_scheduler.allowed_failures = 1


def make_runner(spec, planner, jobs: int = 1, scheduler=None):
    """The runner for the requested parallelism (dask wins over ``jobs``)."""
    if scheduler is not None:
        return DaskRunner(spec, planner, scheduler)
    if jobs is not None and jobs > 1:
        return ProcessRunner(spec, planner, jobs)
    return SerialRunner(spec, planner)
