"""The Python API: ``load_spec(path_or_text)`` and the ``SpecError`` it raises."""
from __future__ import annotations

import pickle
from pathlib import Path

import pytest

import rimmp_fm
from rimmp_fm import RimmpError, SpecError, load_spec, parse_formula
from rimmp_fm.lang.model import Spec
from lang_cases import BAD, HEAD, R1, SPECS, spec

RELAY = SPECS / "relay.rimmp"


def test_spec_error_is_a_rimmp_error_and_a_value_error():
    assert issubclass(SpecError, RimmpError) and issubclass(SpecError, ValueError)
    assert rimmp_fm.SpecError is SpecError and "load_spec" in rimmp_fm.__all__


@pytest.mark.parametrize("source", [RELAY, str(RELAY), RELAY.read_text()],
                         ids=["Path", "str path", "text"])
def test_load_spec_takes_a_path_or_the_text(source):
    s = load_spec(source)
    assert isinstance(s, Spec) and s.name == "relay" and s.mission.valuation_count() == 4
    assert s.file == (None if isinstance(source, str) and "\n" in source else str(RELAY))
    assert s.text == RELAY.read_text()


def test_one_line_spec_text_is_text():
    assert load_spec("spec empty").name == "empty"
    assert load_spec("  spec empty # nothing else").name == "empty"


def test_file_name_can_be_given_for_text():
    with pytest.raises(SpecError) as info:
        load_spec("spec t\nworkspace box(0, 0, 0, 1)\n", file="mine.rimmp")
    assert str(info.value) == "mine.rimmp:2:21: error: box: x1 (0) must be greater than x0 (0)"


def test_spec_error_attributes_and_context():
    text = spec(*HEAD, R1, "set objs = {o1, o2, o1}")
    with pytest.raises(SpecError) as info:
        load_spec(text)
    e = info.value
    assert (e.file, e.line, e.column) == (None, 4, 21)
    assert e.message == "duplicate element 'o1' in set 'objs'"
    assert e.context() == "set objs = {o1, o2, o1}\n                    ^"
    assert str(e) == "<string>:4:21: error: duplicate element 'o1' in set 'objs'"
    assert e.location() == "<string>:4:21"


def test_spec_error_from_a_file_names_it(tmp_path):
    path = tmp_path / "t.rimmp"
    path.write_text("spec t\nworkspace box(0, 0, 1 1)\n")
    with pytest.raises(SpecError) as info:
        load_spec(path)
    e = info.value
    assert (e.file, e.line, e.column) == (str(path), 2, 23)
    assert str(e).startswith(f"{path}:2:23: error: unexpected '1'")


def test_missing_file_has_no_position(tmp_path):
    for source in (tmp_path / "gone.rimmp", str(tmp_path / "gone.rimmp"), "specs/gone.rimmp"):
        with pytest.raises(SpecError) as info:
            load_spec(source)
        e = info.value
        assert e.message == "no such file" and e.line is None and e.column is None
        assert e.context() == "" and str(e) == f"{source}: error: no such file"


def test_spec_error_survives_pickling():
    with pytest.raises(SpecError) as info:
        load_spec(BAD[0].text, file="x.rimmp")
    e = pickle.loads(pickle.dumps(info.value))
    assert (e.file, e.line, e.column, e.message) == ("x.rimmp", BAD[0].line, BAD[0].column,
                                                     info.value.message)
    assert e.context() == info.value.context()


def test_byte_order_mark_and_crlf_line_ends(tmp_path):
    path = tmp_path / "bom.rimmp"
    path.write_bytes(b"\xef\xbb\xbf" + RELAY.read_bytes().replace(b"\n", b"\r\n"))
    assert load_spec(path).mission.valuation_count() == 4
    path.write_bytes(b"\xef\xbb\xbfspec t\r\nworkspace box(0, 0, 0, 1)\r\n")
    with pytest.raises(SpecError) as info:
        load_spec(path)
    assert (info.value.line, info.value.column) == (2, 21)
    assert info.value.context() == "workspace box(0, 0, 0, 1)\n" + " " * 20 + "^"


def test_context_lines_are_counted_like_the_parser():
    # a form feed is whitespace to the parser, and does not end a line for it
    text = "spec t\n\x0c workspace box(0, 0, 0, 1)\n"
    with pytest.raises(SpecError) as info:
        load_spec(text)
    assert info.value.line == 2
    assert info.value.context().split("\n")[0].endswith("workspace box(0, 0, 0, 1)")


def test_context_of_a_long_line_keeps_the_caret_under_the_column():
    text = "spec t\nset objs = {" + ", ".join(f"e{i}" for i in range(60)) + ", e7}\n"
    with pytest.raises(SpecError) as info:
        load_spec(text)
    e = info.value
    shown, caret = e.context().split("\n")
    assert len(shown) <= 120 and shown[len(caret) - 1:len(caret) + 1] == "e7"


def test_deep_formulas_are_refused_cleanly_and_long_chains_are_fine():
    with pytest.raises(SpecError) as info:
        parse_formula("G " * 5000 + "p")
    assert "nested too deeply" in info.value.message and info.value.line == 1
    assert parse_formula("(" * 3000 + "p" + ")" * 3000) == parse_formula("p")
    assert len(parse_formula(" & ".join(f"p{i}" for i in range(5000))).args) == 5000
    assert parse_formula(" + ".join(["x"] * 150) + " > 0") is not None


def test_parse_formula_errors_have_positions_and_context():
    with pytest.raises(SpecError) as info:
        parse_formula("G (x > 0 &)")
    e = info.value
    assert (e.line, e.column) == (1, 11) and e.message.startswith("unexpected ')'")
    assert e.context() == "G (x > 0 &)\n          ^"
    with pytest.raises(SpecError) as info:
        parse_formula("b & b + 1 > 0", {"b": "bool"})
    assert (info.value.line, info.value.column) == (1, 5)
    assert info.value.context().endswith("    ^")


def test_reserved_words_cannot_be_names():
    for decl in ("region U box(1, 1, 2, 2)", "set F = {a}", "set objs = {a, spec}"):
        with pytest.raises(SpecError, match="reserved word"):
            load_spec(spec(*HEAD, decl))


def test_names_may_contain_reserved_words():
    s = load_spec(spec(*HEAD, "region Xa box(1, 1, 2, 2)", "set Fs = {Ga, Wb}"))
    assert s.sets == {"Fs": ("Ga", "Wb")} and s.region("Xa")


def test_stay_is_allowed_in_effects_and_require_constraints():
    s = load_spec(spec(*HEAD, R1, "task go for R1 { action wait { eff stay } }",
                       "problem p for R1 using go { goal true  require G stay }"))
    assert not s.task("go").actions[0].is_motion and len(s.problem("p").require) == 1


def test_load_spec_does_not_read_a_path_that_is_spec_text(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("spec").write_text("spec from_file\n")
    assert load_spec("spec").name == "from_file"  # an existing file wins
    assert load_spec("spec other").name == "other"


def test_load_spec_takes_utf8_bytes_and_refuses_other_types():
    assert load_spec(RELAY.read_bytes()).name == "relay"
    with pytest.raises(SpecError, match="not UTF-8"):
        load_spec(b"spec t\n\xff\n")
    with pytest.raises(TypeError, match="spec text, bytes or a path"):
        load_spec(42)


def test_spec_error_pickles_with_its_position_after_dask_distributed_is_imported():
    # distributed installs tblib pickling for every exception class, which fails
    # on our callers' frames; the DaskRunner restores our own reducers
    pytest.importorskip("dask.distributed")
    from rimmp_fm.errors import restore_pickling
    restore_pickling()
    with pytest.raises(SpecError) as info:
        load_spec(BAD[0].text, file="x.rimmp")
    e = pickle.loads(pickle.dumps(info.value))
    assert (e.file, e.line, e.column) == ("x.rimmp", BAD[0].line, BAD[0].column)
