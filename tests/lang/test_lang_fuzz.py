"""The loader never crashes: any text, any bytes, any mutation of the examples either
loads or raises ``SpecError`` with a position inside the text."""
from __future__ import annotations

import os
import re
import tempfile

import pytest

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from rimmp_fm import SpecError, load_spec, parse_formula
from lang_cases import EXAMPLES, SPECS

TEXTS = {name: (SPECS / f"{name}.rimmp").read_text() for name in EXAMPLES}
TOKEN = re.compile(r"\s+|[A-Za-z_][A-Za-z0-9_]*|\d+(?:\.\d+)?|\.\.|->|<->|<=|>=|!=|.", re.S)
SNIPPETS = ["'", "-", "(", ")", "{", "}", "[", "]", ",", ":", "..", "x", "0", "-1", "1.5",
            " X ", " U ", "&", "|", "!", "->", "inside", "stay", "all o in objects:", "W1",
            "R1", "s", "spec", "var", "\n", "#", "\t", "\x00", "é", "\u2028", "\x0c"]


def _check_error(e: SpecError, text: str) -> None:
    assert isinstance(e.message, str) and e.message
    assert e.line is not None and e.column is not None, f"no position: {e.message}"
    lines = text.split("\n")
    assert 1 <= e.line <= len(lines), (e.line, e.message)
    assert 1 <= e.column <= len(lines[e.line - 1]) + 1, (e.line, e.column, e.message)
    assert e.context().endswith("^")


@pytest.fixture(autouse=True, scope="module")
def _in_an_empty_folder(tmp_path_factory):
    """One-line strings may name files: let them name none of the repo's."""
    old = os.getcwd()
    os.chdir(tmp_path_factory.mktemp("fuzz"))
    yield
    os.chdir(old)


def _load_text(text: str) -> None:
    try:
        load_spec(text)
    except SpecError as e:
        if e.file is not None:  # a one-line string that is not spec text is a path
            assert "\n" not in text and e.file == text
            if e.line is None:
                assert e.message in ("no such file", "is a directory, not a spec file") \
                    or e.message.startswith("cannot read the file")
                return
        _check_error(e, e.text)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=200))
@example("")
@example("spec")
@example("spec t\n\n\n")
@example("spec t\nrobot R1 controllable {")
def test_random_text(text):
    _load_text(text)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(SNIPPETS + ["spec t\n", "workspace box(0,0,9,9)\n", "region",
                                            "task", "mission", "{ var s : 0..3 }", "box(",
                                            " polygon[(0,0),(1,0),(0,1)]", "robot", "set",
                                            "controllable", "problem", "for", "using", "goal",
                                            " true ", "system", "environment", "guarantee"]),
                max_size=40).map("".join))
def test_random_spec_like_text(text):
    _load_text(text)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=200), st.sampled_from([b"", b"spec t\n", b"\xef\xbb\xbf"]))
def test_random_bytes_in_a_file(data, prefix):
    fd, path = tempfile.mkstemp(suffix=".rimmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(prefix + data)
        try:
            load_spec(path)
        except SpecError as e:
            assert e.file == path
            _check_error(e, e.text)
    finally:
        os.unlink(path)


@st.composite
def mutated_examples(draw):
    text = TEXTS[draw(st.sampled_from(EXAMPLES))]
    if draw(st.booleans()):  # whole lines: reaches the semantic checks more often
        lines = text.split("\n")
        for _ in range(draw(st.integers(1, 3))):
            i = draw(st.integers(0, len(lines) - 1))
            j = draw(st.integers(0, len(lines) - 1))
            op = draw(st.sampled_from(["delete", "duplicate", "swap"]))
            if op == "delete" and len(lines) > 1:
                del lines[i]
            elif op == "duplicate":
                lines.insert(i, lines[j])
            else:
                lines[i], lines[j] = lines[j], lines[i]
        text = "\n".join(lines)
    toks = TOKEN.findall(text)
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(toks) - 1))
        j = draw(st.integers(0, len(toks) - 1))
        op = draw(st.sampled_from(["delete", "duplicate", "swap", "insert", "char"]))
        if op == "delete":
            del toks[i]
        elif op == "duplicate":
            toks.insert(i, toks[j])
        elif op == "swap":
            toks[i], toks[j] = toks[j], toks[i]
        elif op == "insert":
            toks.insert(i, draw(st.sampled_from(SNIPPETS)))
        else:  # change one character of a token
            t = toks[i]
            k = draw(st.integers(0, max(0, len(t) - 1)))
            toks[i] = t[:k] + draw(st.characters(codec="utf-8")) + t[k + 1:]
        if not toks:
            toks = [""]
    return "".join(toks)


@settings(max_examples=1000, deadline=None)
@given(mutated_examples())
def test_mutated_examples(text):
    _load_text(text)


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet="pqxs01'()!&|-+*/<=>XFGURW [],.:{}", max_size=60))
def test_random_formula_text(text):
    try:
        parse_formula(text)
    except SpecError as e:
        _check_error(e, text)
