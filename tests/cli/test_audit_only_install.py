"""The audit needs only the trusted core: ``audit-dist/`` packages the same tree with
lark and Spot as its only dependencies, and ``rimmp-check audit --no-solvers`` passes
every committed bundle in a fresh virtual environment that has nothing else (no pySMT,
z3, cvc5, yices, TuLiP, dask, numpy)."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CERTS = ROOT / "certificates"
BUNDLES = sorted(p.name for p in CERTS.iterdir() if (p / "manifest.json").is_file())
ABSENT = ("pysmt", "z3", "cvc5", "yices", "tulip", "omega", "dd", "dask", "numpy", "scipy",
          "matplotlib", "rich", "yaml")


@pytest.fixture(scope="module")
def audit_env(tmp_path_factory):
    home = tmp_path_factory.mktemp("audit-env")
    env_dir = home / "venv"
    venv.create(env_dir, with_pip=True, system_site_packages=False)
    py = env_dir / "bin" / "python"
    src = home / "src"              # a copy: the build must not write into the repository
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(
        ".venv", ".git", "build", "*.egg-info", "__pycache__", ".pytest_cache", ".hypothesis",
        ".mypy_cache", "out", "tests", "certificates"))
    env = dict(os.environ, PIP_CONSTRAINT=str(ROOT / "constraints.txt"),
               PIP_BUILD_CONSTRAINT=str(ROOT / "constraints.txt"))
    env.pop("PYTHONPATH", None)
    r = subprocess.run([str(py), "-m", "pip", "install", "-q", str(src / "audit-dist")],
                       capture_output=True, text=True, env=env, timeout=1800)
    if r.returncode != 0 and ("No matching distribution" in r.stderr
                              or "Could not find a version" in r.stderr):
        pytest.skip(f"lark or spottl cannot be installed here: {r.stderr.strip()[-300:]}")
    assert r.returncode == 0, r.stderr
    return env_dir


def test_the_audit_environment_has_only_the_cores_dependencies(audit_env):
    py = audit_env / "bin" / "python"
    code = ("import importlib.util, sys; "
            f"print(','.join(m for m in {ABSENT!r} if importlib.util.find_spec(m)))")
    r = subprocess.run([str(py), "-c", code], capture_output=True, text=True, cwd="/")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == ""
    r = subprocess.run([str(py), "-c", "import lark, spot, rimmp_fm"], capture_output=True,
                       text=True, cwd="/")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("name", BUNDLES)
def test_every_committed_bundle_passes_the_audit_with_only_the_core(audit_env, name):
    cli = audit_env / "bin" / "rimmp-check"
    r = subprocess.run([str(cli), "audit", str(CERTS / name), "--no-solvers"],
                       capture_output=True, text=True, cwd="/", timeout=600)
    assert "Traceback" not in r.stderr and "internal error" not in r.stderr, r.stderr
    assert r.returncode in (0, 3), r.stdout + r.stderr    # 3: not re-checked (no solvers)
    assert f"audit of {CERTS / name}: " in r.stdout
    assert "FAIL" not in r.stdout, r.stdout


def test_a_tampered_bundle_still_fails_there(audit_env, tmp_path):
    b = tmp_path / "relay"
    shutil.copytree(CERTS / "relay", b)
    (b / "strategy.json").write_text((b / "strategy.json").read_text() + " ")
    r = subprocess.run([str(audit_env / "bin" / "rimmp-check"), "audit", str(b),
                        "--no-solvers"], capture_output=True, text=True, cwd="/", timeout=600)
    assert r.returncode == 1 and "strategy.json" in r.stdout, r.stdout + r.stderr


def test_the_audit_distribution_ships_the_same_packages_as_the_full_one():
    import tomllib
    full = tomllib.loads((ROOT / "pyproject.toml").read_text())
    small = tomllib.loads((ROOT / "audit-dist" / "pyproject.toml").read_text())
    assert small["tool"]["setuptools"]["packages"] == full["tool"]["setuptools"]["packages"]
    assert small["tool"]["setuptools"]["package-data"] == \
        full["tool"]["setuptools"]["package-data"]
    assert small["project"]["scripts"] == full["project"]["scripts"]
    core = {d.split(">")[0].split("=")[0].split("<")[0] for d in small["project"]["dependencies"]}
    assert core == {"lark", "spottl"}
