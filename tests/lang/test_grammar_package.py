"""The grammar ships in the wheel and loads from it (no copy of the repo to fall back on)."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """A wheel built from a copy of the sources (the worktree gets no build/ folder)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    for tree in ("rimmp_fm", "grammar"):
        shutil.copytree(ROOT / tree, src / tree,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    out = tmp / "dist"
    run = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                          "-q", str(src), "-w", str(out)], capture_output=True, text=True,
                         timeout=600)
    if run.returncode != 0 and "No module named pip" in run.stderr:
        pytest.skip("pip is not available to build the wheel")
    assert run.returncode == 0, run.stderr
    (whl,) = out.glob("rimmp_fm-*.whl")
    return whl


def test_the_wheel_holds_the_grammar_and_the_typing_marker(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "rimmp_fm/grammar/rimmp.lark" in names
    assert "rimmp_fm/py.typed" in names
    # the braking lemmas' stored certificates and the .kyx grammar are package data too
    assert "rimmp_fm/certify/braking/data/braking_certificates.json" in names
    assert "rimmp_fm/certify/bundle/data/kyx.lark" in names


def test_the_grammar_in_the_wheel_is_the_one_in_the_sources(wheel):
    shipped = zipfile.ZipFile(wheel).read("rimmp_fm/grammar/rimmp.lark")
    assert shipped == (ROOT / "grammar" / "rimmp.lark").read_bytes()


def test_the_wheel_holds_every_subpackage_of_the_sources(wheel):
    """pyproject lists the packages (the grammar is a mapped one): a new subpackage
    missing from that list would silently not ship."""
    names = set(zipfile.ZipFile(wheel).namelist())
    packages = sorted(p.parent.relative_to(ROOT).as_posix()
                      for p in (ROOT / "rimmp_fm").rglob("__init__.py"))
    assert packages and all(f"{p}/__init__.py" in names for p in packages), \
        [p for p in packages if f"{p}/__init__.py" not in names]


def test_the_unpacked_wheel_parses_a_spec_with_its_own_grammar(wheel, tmp_path):
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    code = ("import rimmp_fm, sys\n"
            f"assert rimmp_fm.__file__.startswith({str(site)!r}), rimmp_fm.__file__\n"
            "print(rimmp_fm.parse_formula('G F s = 3', {'s': 'int'}))\n")
    env = dict(os.environ, PYTHONPATH=str(site))
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path, env=env, timeout=300)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("Always(arg=Eventually(")
