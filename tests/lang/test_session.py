"""One spec coercion (rimmp_fm.lang.session.as_spec), with caches owned by a Session."""
from __future__ import annotations

import os

import pytest

from rimmp_fm.lang.model import Spec
from rimmp_fm.lang.session import Session, as_spec, default_session

TEXT = """spec tiny
mission {
  var b : bool
  init !b
  system { go: true -> b' }
  environment { idle: true -> true }
  guarantee F b
}
"""


def test_a_spec_passes_through_unchanged():
    spec = as_spec(TEXT, Session())
    assert as_spec(spec) is spec


def test_a_session_loads_the_same_text_once():
    s = Session()
    assert s.spec(TEXT) is s.spec(TEXT)


def test_two_sessions_do_not_share_their_caches():
    a, b = Session(), Session()
    assert a.spec(TEXT) is not b.spec(TEXT)
    assert a.spec(TEXT) == b.spec(TEXT)


def test_an_edited_file_is_read_again(tmp_path):
    f = tmp_path / "tiny.rimmp"
    f.write_text(TEXT)
    s = Session()
    first = s.spec(f)
    assert s.spec(str(f)) is first
    f.write_text(TEXT.replace("spec tiny", "spec tinier"))
    os.utime(f, ns=(1, 10**18))  # a new mtime even on a coarse-grained file system
    assert s.spec(f).name == "tinier"


def test_the_spec_cache_is_bounded():
    s = Session(max_specs=2)
    texts = [TEXT.replace("spec tiny", f"spec t{i}") for i in range(3)]
    first = s.spec(texts[0])
    s.spec(texts[1])
    s.spec(texts[2])
    assert s.spec(texts[0]) is not first   # evicted, loaded again


def test_a_bare_mission_becomes_a_spec_that_holds_only_it():
    mission = as_spec(TEXT, Session()).mission
    spec = as_spec(mission)
    assert isinstance(spec, Spec) and spec.mission is mission
    assert spec.tasks == () and spec.problems == () and spec.name == "mission"


def test_something_else_is_a_type_error():
    with pytest.raises(TypeError, match="a Spec, a path or spec text"):
        as_spec(42)  # type: ignore[arg-type]


def test_derived_data_is_built_once_per_spec_object_and_key():
    s = Session()
    spec = s.spec(TEXT)
    other = Session().spec(TEXT)       # equal, but another object
    calls = []
    build = lambda: calls.append(1) or len(calls)  # noqa: E731
    assert s.derived(spec, "k", build) == 1
    assert s.derived(spec, "k", build) == 1
    assert s.derived(spec, "j", build) == 2
    assert s.derived(other, "k", build) == 3


def test_callers_without_a_session_share_the_default_one():
    assert as_spec(TEXT) is default_session().spec(TEXT)
