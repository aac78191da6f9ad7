"""The ``smtlib`` backend and ``smt2_dir``: scripts that z3 and yices-smt2 answer like the natives."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from rimmp_fm import BMCSession, bounded_check
from rimmp_fm.solvers import open_session
from logic_cases import EXAMPLES


def _binary(name):
    here = os.path.join(os.path.dirname(sys.executable), name)
    return here if os.path.exists(here) else shutil.which(name)


BINARIES = {n: p for n in ("z3", "yices-smt2") if (p := _binary(n))}


def _run(binary, path):
    out = subprocess.run([binary, path], capture_output=True, text=True, timeout=60)
    return out.stdout.split()[0] if out.stdout.split() else out.stderr


@pytest.mark.skipif(not BINARIES, reason="no z3 or yices-smt2 executable")
@pytest.mark.parametrize("semantics", ["finite", "lasso"])
def test_scripts_get_the_native_answers(tmp_path, semantics):
    for i, ex in enumerate(EXAMPLES):
        d = tmp_path / f"{semantics}{i}"
        r = bounded_check(ex.formula, ex.k, semantics=semantics, backend="smtlib",
                          types=ex.types, smt2_dir=d)
        assert r.status == "unknown" and "written to" in r.reason
        (path,) = list(d.iterdir())
        assert path.name == f"{semantics}_k{ex.k:03d}.smt2"
        native = bounded_check(ex.formula, ex.k, semantics=semantics, types=ex.types).status
        for name, binary in BINARIES.items():
            assert _run(binary, str(path)) == native, (name, ex.name, path.read_text())


@pytest.mark.skipif(not BINARIES, reason="no z3 or yices-smt2 executable")
def test_an_incremental_session_dumps_every_query(tmp_path):
    groups = [("init", "x = 0 & c"), ("step", "G (last | (x' = x + 1 & (c' <-> !c)))"),
              ("goal", "F (x >= 3 & !c)")]
    with BMCSession(groups, backend="z3", smt2_dir=tmp_path) as s:
        statuses = [s.check(k).status for k in range(5)]
        files = [r.stats["smt2_file"] for r in s.history]
    assert statuses == ["unsat", "unsat", "unsat", "sat", "sat"]
    assert [os.path.basename(f) for f in files] == [f"finite_k{k:03d}.smt2" for k in range(5)]
    for f, want in zip(files, statuses):
        for binary in BINARIES.values():
            assert _run(binary, f) == want


def test_file_names_per_query(tmp_path):
    from pysmt.environment import Environment
    env = Environment()
    m = env.formula_manager
    s = open_session("smtlib", env, "QF_LRA", directory=tmp_path,
                     file_name=lambda index, label: f"q{index}-{label}.smt2", comment="unit test")
    s.add(m.Symbol("a"))
    s.check([], label="first")
    s.check([m.Not(m.Symbol("a"))])
    assert [os.path.basename(p) for p in s.files] == ["q1-first.smt2", "q2-None.smt2"]
    text = open(s.files[1]).read()
    assert "(set-info :source |unit test|)" in text and "(not a)" in text
    t = open_session("smtlib", env, "QF_LIA", directory=tmp_path, file_name="{logic}_{index}.smt2")
    t.check()
    assert os.path.basename(t.files[0]) == "QF_LIA_1.smt2"
