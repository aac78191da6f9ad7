"""The backend registry: names, capabilities, missing packages, crashes and timeouts as 'unknown'."""
from __future__ import annotations

import pytest

from rimmp_fm import BMCSession, RimmpError, SolverNotAvailable, bounded_check
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import IntType
from rimmp_fm.solvers import (CAPABILITIES, BackendError, BackendInfo, BaseSession, Capabilities,
                              Requirements,
                              SolverResult, available_backends, backend_names, explain,
                              register_backend, select_backend, unregister_backend)


def test_available_backends_are_registered_names():
    names = available_backends()
    assert set(names) <= set(backend_names())
    assert "smtlib" in names and "z3" in names


def test_unknown_backend_lists_the_available_ones():
    with pytest.raises(RimmpError, match=r"unknown backend 'mathsat'.*z3.*installed: .*z3") as e:
        bounded_check("a", 0, backend="mathsat")
    assert isinstance(e.value, ValueError)


def test_explain_says_what_each_backend_lacks():
    table = explain(Requirements(logic="QF_NRA", unsat_cores=True))
    lines = dict(line.split(None, 1) for line in table.splitlines())
    assert "logic QF_NRA" in lines["z3"]
    assert "solving" in lines["smtlib"] and "unsat cores" in lines["smtlib"]
    with pytest.raises(RimmpError, match="no backend can do this"):
        select_backend(Requirements(logic="QF_NRA"))
    assert select_backend(Requirements(logic="QF_LIA", unsat_cores=True)) in ("z3", "cvc5", "yices")


# ------------------------------------------------------------ fake backends
def _missing():
    raise SolverNotAvailable("backend 'ghost' needs the Python package 'ghost': pip install ghost")


class _Crashing(BaseSession):
    name = "crashing"
    capabilities = Capabilities()

    def _add(self, formula):
        pass

    def _check(self, assumptions, label):
        raise RuntimeError("segfault in the solver")


class _Unknown(BaseSession):
    name = "shrug"
    capabilities = Capabilities()

    def _add(self, formula):
        pass

    def _check(self, assumptions, label):
        return SolverResult("unknown", "shrug: resource limit")


class _BadLoader:
    """A loader that fails with something other than SolverNotAvailable."""

    def __call__(self):
        raise ImportError("broken install")


@pytest.fixture
def fakes():
    infos = [BackendInfo("ghost", "missing", Capabilities(), "pip install ghost", _missing),
             BackendInfo("crashing", "crashes", Capabilities(), "-", lambda: _Crashing),
             BackendInfo("shrug", "unknown", Capabilities(), "-", lambda: _Unknown)]
    for i in infos:
        register_backend(i)
    yield
    for i in infos:
        unregister_backend(i.name)


def test_a_missing_backend_says_what_to_install(fakes):
    with pytest.raises(SolverNotAvailable, match="pip install ghost"):
        BMCSession("a", backend="ghost")
    assert "ghost" not in available_backends()
    assert "not installed (pip install ghost)" in explain(Requirements())


def test_the_registry_catches_only_solver_not_available():
    register_backend(BackendInfo("broken", "bad loader", Capabilities(), "-", _BadLoader()))
    try:
        with pytest.raises(ImportError, match="broken install"):
            available_backends()
    finally:
        unregister_backend("broken")


def test_a_crash_is_unknown_with_a_reason_never_unsat(fakes):
    r = bounded_check("a & !a", 0, backend="crashing")
    assert r.status == "unknown" and "segfault" in r.reason
    with BMCSession("a & !a", backend="crashing") as s:  # the next bound starts over
        assert [s.check(k).status for k in range(3)] == ["unknown"] * 3


def test_a_solver_unknown_is_reported(fakes):
    r = bounded_check("a", 2, backend="shrug")
    assert r.status == "unknown" and r.reason == "shrug: resource limit" and r.trace is None


def test_capabilities_are_data():
    assert CAPABILITIES["smtlib"].decides is False and CAPABILITIES["z3"].unsat_cores
    with pytest.raises(AttributeError):
        CAPABILITIES["z3"].models = False


# ------------------------------------------------------------ timeouts
def _pigeons(n: int):
    ps = [A.Var(f"p{i}") for i in range(n + 1)]
    f = A.conj(*[A.Cmp("!=", ps[i], ps[j]) for i in range(n + 1) for j in range(i)])
    return f, {f"p{i}": IntType(0, n - 1) for i in range(n + 1)}


@pytest.mark.parametrize("backend", [b for b in ("z3", "cvc5", "yices")
                                     if b in available_backends()])
def test_a_timeout_is_unknown(backend):
    f, types = _pigeons(10)  # pigeonhole: far beyond the time limit for every solver
    r = bounded_check(f, 0, backend=backend, types=types, timeout=0.05)
    assert r.status == "unknown" and r.reason
    with pytest.raises(RimmpError, match="timeout"):
        bounded_check("a", 0, backend=backend, timeout=0)


def test_a_hanging_solver_process_is_killed_and_reported(tmp_path, monkeypatch):
    """The yices watchdog: a fake yices-smt2 that never answers check-sat."""
    import sys
    from pysmt.environment import Environment
    from rimmp_fm.solvers.yices import YicesSession
    fake = tmp_path / "fake-yices"
    fake.write_text(f"#!{sys.executable}\n"
                    "import sys, time\n"
                    "for line in sys.stdin:\n"
                    "    if 'check-sat' in line:\n"
                    "        time.sleep(60)\n"
                    "    print('success', flush=True)\n")
    fake.chmod(0o755)
    monkeypatch.setattr(YicesSession, "GRACE", 0.1)
    env = Environment()
    s = YicesSession(env, "QF_LRA", timeout=0.1, binary=str(fake))
    try:
        s.add(env.formula_manager.Symbol("a"))
        r = s.check()
        assert r.status == "unknown" and "stopped answering" in r.reason
        assert not s.alive and s.check().status == "unknown"
    finally:
        s.close()


class _NoStart(BaseSession):
    name = "nostart"
    capabilities = Capabilities()

    def __init__(self, env, logic, timeout=None):
        raise OSError("exec format error")


def test_a_solver_that_does_not_start_is_unknown():
    register_backend(BackendInfo("nostart", "-", Capabilities(), "-", lambda: _NoStart))
    try:
        r = bounded_check("a", 0, backend="nostart")
        assert r.status == "unknown" and "did not start" in r.reason
    finally:
        unregister_backend("nostart")


def test_yices_leaves_no_file_in_the_working_directory(tmp_path, monkeypatch):
    # pySMT asks for :diagnostic-output-channel "stdout", which yices-smt2 used to
    # create as a file in the current directory
    pytest.importorskip("pysmt")
    from rimmp_fm import available_backends, bounded_check
    if "yices" not in available_backends():
        pytest.skip("yices-smt2 not installed")
    monkeypatch.chdir(tmp_path)
    assert bounded_check("F (x > 1)", 1, backend="yices").status == "sat"
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------ certifying producers
def test_proves_unsat_is_a_declared_capability_that_selects_the_producer():
    from rimmp_fm.solvers import PROVERS, select_prover
    assert not any(CAPABILITIES[b].proves_unsat for b in ("z3", "cvc5", "yices", "smtlib"))
    name = select_prover()
    assert PROVERS[name].capabilities.proves_unsat
    assert PROVERS[name].capabilities is CAPABILITIES[name]      # declared once, as data
    assert "proves unsat" in Capabilities().lacks(Requirements(proves_unsat=True))
    assert not CAPABILITIES[name].lacks(Requirements(proves_unsat=True))


def test_no_producer_fits_a_requirement_it_lacks():
    from rimmp_fm.solvers import select_prover
    with pytest.raises(BackendError, match="no certifying producer .*needs .*models"):
        select_prover(Requirements(proves_unsat=True, models=True))
    from rimmp_fm.solvers import open_prover
    with pytest.raises(BackendError, match="unknown certifying producer"):
        open_prover("nonesuch")
