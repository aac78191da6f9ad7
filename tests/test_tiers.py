"""The test tiers of tests/conftest.py: every slow pattern names a test that exists,
the fast tier is what ``-m "not slow"`` asks for, and it caps hypothesis."""
import fnmatch
import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# by path: in a whole-suite run the module name "conftest" may be another directory's
_spec = importlib.util.spec_from_file_location("_tiers_conftest", ROOT / "tests" / "conftest.py")
conftest = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(conftest)


@pytest.mark.parametrize("pattern", conftest.SLOW)
def test_every_slow_pattern_names_a_test_function_that_exists(pattern):
    file, _, name = pattern.partition("::")
    path = ROOT / file
    assert path.is_file(), pattern
    defs = re.findall(r"^def (test_\w+)", path.read_text(), flags=re.M)
    func = name.split("[")[0]
    assert any(fnmatch.fnmatchcase(d, func) for d in defs), pattern


class _Config:
    def __init__(self, expr):
        self.expr = expr

    def getoption(self, name):
        assert name == "markexpr"
        return self.expr


@pytest.mark.parametrize("expr, fast", [("not slow", True), ("not  slow and not x", True),
                                        ("", False), ("slow", False), (None, False)])
def test_the_fast_tier_is_the_one_that_deselects_the_slow_tests(expr, fast):
    assert conftest._fast_tier(_Config(expr)) is fast


def test_the_fast_tier_caps_an_explicit_max_examples():
    from hypothesis import given, settings, strategies as st
    seen = []

    @settings(max_examples=500, database=None)
    @given(st.integers())
    def prop(x):
        seen.append(x)

    class Item:
        pass
    item = Item()
    item.obj = prop
    conftest._cap_examples([item])
    prop()
    assert 0 < len(seen) <= conftest.FAST_EXAMPLES


def _sh_blocks(text: str) -> list[str]:
    return re.findall(r"```sh\n(.*?)```", text, flags=re.S)


def test_ci_runs_the_readmes_test_command_and_the_readme_names_the_fast_tier():
    readme = (ROOT / "README.md").read_text()
    tests = next(b.strip() for b in _sh_blocks(readme) if "pytest" in b and "[test]" in b)
    assert (ROOT / ".ci" / "run").read_text().rstrip("\n").splitlines()[-1] == tests
    assert "-n 2 --dist loadgroup" in tests     # the groups of tests/conftest.py need it
    assert any(b.strip() == '.venv/bin/python -m pytest -q -n 2 --dist loadgroup -m "not slow"'
               for b in _sh_blocks(readme))


def test_every_first_group_is_a_group_of_the_suite():
    """A group in FIRST that no test has would silently stop ordering anything."""
    files = {str(p.relative_to(ROOT)) for p in (ROOT / "tests").rglob("test_*.py")}
    for group in conftest.FIRST:
        file, _, bundle = group.partition("::")
        assert group == "built_bundle" or file in files, group
        if bundle:
            assert (ROOT / "certificates" / bundle / "manifest.json").is_file(), group
