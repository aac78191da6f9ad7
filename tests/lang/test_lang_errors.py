"""Every malformed spec of the shared table is rejected at the right place, and the
CLI reports it as ``FILE:LINE:COL: error: …`` with a caret, exit 2, no traceback."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from rimmp_fm import SpecError, load_spec
from rimmp_fm.cli.main import main
from lang_cases import BAD, HEAD, spec

CLI = Path(sys.executable).with_name("rimmp-check")
CLASSES = {c.name.split("_")[0] for c in BAD}


def test_the_table_is_large_and_names_are_unique():
    assert len(BAD) >= 45
    assert len({c.name for c in BAD}) == len(BAD)
    assert {"syntax", "undefined", "duplicate", "polygon", "box", "start", "prime",
            "temporal", "mission", "horizon"} <= CLASSES


def _caret_points_at(e: SpecError, text: str) -> None:
    """context() shows the source line with a caret under the error's column."""
    src_line = text.split("\n")[e.line - 1]
    shown, caret = e.context().split("\n")
    assert caret.strip() == "^"
    i = len(caret) - 1
    assert shown in src_line
    assert src_line[src_line.index(shown) + i: src_line.index(shown) + i + 1] == \
        src_line[e.column - 1:e.column]


@pytest.mark.parametrize("case", BAD, ids=lambda c: c.name)
def test_load_spec_rejects_at_the_offending_token(case):
    with pytest.raises(SpecError) as info:
        load_spec(case.text)
    e = info.value
    assert (e.line, e.column) == (case.line, case.column), e.message
    assert case.message in e.message
    assert e.file is None and e.text == case.text
    _caret_points_at(e, case.text)


@pytest.mark.parametrize("case", BAD, ids=lambda c: c.name)
def test_cli_reports_file_line_column_and_exits_2(case, tmp_path, capsys):
    path = tmp_path / f"{case.name}.rimmp"
    path.write_text(case.text, encoding="utf-8")
    assert main(["parse", str(path)]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.splitlines()
    assert lines[0].startswith(f"{path}:{case.line}:{case.column}: error: ")
    assert case.message in lines[0]
    assert lines[-1].strip() == "^" and len(lines) == 3
    assert "Traceback" not in err


@pytest.mark.parametrize("name", ["syntax_missing_brace_at_end", "duplicate_set_element",
                                  "start_inside_c_obstacle", "prime_in_guard"])
def test_installed_cli_reports_errors(name, tmp_path):
    case = next(c for c in BAD if c.name == name)
    path = tmp_path / "bad.rimmp"
    path.write_text(case.text, encoding="utf-8")
    for argv in (["parse", str(path)], [str(path)]):  # `rimmp-check SPEC` checks first
        r = subprocess.run([str(CLI), *argv], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2
        assert r.stderr.startswith(f"{path}:{case.line}:{case.column}: error: {case.message}"[:60])
        assert r.stderr.splitlines()[-1].strip() == "^"
        assert "Traceback" not in r.stderr and r.stdout == ""


# ------------------------------------------------------------------ file-level errors
def test_missing_file(tmp_path, capsys):
    path = tmp_path / "nope.rimmp"
    assert main(["parse", str(path)]) == 2
    assert capsys.readouterr().err == f"{path}: error: no such file\n"


def test_directory(tmp_path, capsys):
    assert main(["parse", str(tmp_path)]) == 2
    assert capsys.readouterr().err == f"{tmp_path}: error: is a directory, not a spec file\n"


def test_non_utf8_bytes_point_at_the_bad_byte(tmp_path, capsys):
    path = tmp_path / "latin1.rimmp"
    path.write_bytes(b"spec t\n# caf\xe9 au lait\n")
    assert main(["parse", str(path)]) == 2
    err = capsys.readouterr().err
    first, shown, caret = err.splitlines()
    assert first == (f"{path}:2:6: error: the file is not UTF-8 text (byte 0xe9 cannot be "
                     "decoded); save it as UTF-8")
    assert shown == "# caf\ufffd au lait" and caret == "     ^"


def test_unreadable_file(tmp_path, capsys, monkeypatch):
    import os
    path = tmp_path / "secret.rimmp"
    path.write_text("spec t\n")
    path.chmod(0)
    try:
        if os.access(path, os.R_OK):  # root reads any file: deny the read as the OS would
            real = Path.read_bytes

            def denied(self):
                if Path(self) == path:
                    raise PermissionError(13, "Permission denied", str(self))
                return real(self)
            monkeypatch.setattr(Path, "read_bytes", denied)
        assert main(["parse", str(path)]) == 2
        assert "error: cannot read the file" in capsys.readouterr().err
    finally:
        path.chmod(0o644)


def test_usage_errors_exit_2(capsys):
    assert main([]) == 2
    with pytest.raises(SystemExit) as info:
        main(["parse"])
    assert info.value.code == 2


# ------------------------------------------------------------------ warnings
WARN = spec(*HEAD, "obstacle o box(4, 4, 6, 6)", "region r box(5, 5, 7, 7)")


def test_region_meeting_an_obstacle_is_a_warning(tmp_path, capsys):
    s = load_spec(WARN)
    assert [(w.message, w.pos.line, w.pos.column) for w in s.warnings] == [
        ("region 'r' intersects obstacle 'o' (its blocked part is unreachable)", 4, 8)]
    path = tmp_path / "warn.rimmp"
    path.write_text(WARN)
    assert main(["parse", str(path)]) == 0
    out, err = capsys.readouterr()
    assert err == f"{path}:4:8: warning: region 'r' intersects obstacle 'o' " \
                  "(its blocked part is unreachable)\n"
    assert out.startswith("spec t")


def test_region_touching_an_obstacle_is_no_warning():
    assert load_spec(spec(*HEAD, "obstacle o box(4, 4, 6, 6)", "region r box(6, 4, 7, 5)")
                     ).warnings == ()


def test_environment_robot_faster_than_moving_obstacles_is_a_warning():
    s = load_spec(spec(*HEAD, "robot R2 environment { radius 0.3 speed 0 .. 1.2 }",
                       "moving_obstacles speed 0.8"))
    [w] = s.warnings
    assert (w.pos.line, w.pos.column) == (3, 46)
    assert w.message.startswith("robot 'R2' may move at 1.2, faster than moving_obstacles "
                                "speed 0.8")
