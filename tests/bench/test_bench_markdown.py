"""``bench --suite ... --markdown FILE``: the tables as Markdown, spliced between markers."""
from pathlib import Path

import pytest

from rimmp_fm.bench import families
from rimmp_fm.bench.markdown import begin_marker, end_marker, render, splice
from rimmp_fm.bench.suite import Cell, Limits, SuiteResult
from rimmp_fm.cli.main import main


def _result():
    cells = [Cell("zz", "zigzag", 2, "plan", "z3", "incremental", "sat", 6, [0.2]),
             Cell("zz", "zigzag", 2, "plan", "z3", "fresh", "sat", 6, [0.5]),
             Cell("g", "game", 4, "game", "spot", "synth", "realizable", None, [0.03])]
    lims = [Limits("zz", "plan", {"fresh/incremental z3": 2.5, "deciding_s z3": 0.1,
                                  "binary_final_s z3": 0.06, "deepening/deciding z3": 1.25}),
            Limits("g", "game", {"synth/direct spot game": 1.5})]
    return SuiteResult(cells, lims, [], seconds=3.0)


def test_the_tables_carry_every_cell_and_figure():
    md = render(_result(), "quick", load=(0.5, 0.4, 0.3))
    assert "`rimmp-check bench --suite quick`" in md and "load average 0.5" in md
    assert "| zz | z3 | fresh | sat | 6 | 0.5000 | 2.50 |" in md
    # per-backend plan figures pivot into one row; the raw binary times stay in the CSV
    assert "| zz | z3 | 2.500 | 0.100 | — | 1.250 | — | — |" in md
    assert "binary_final_s" not in md
    assert "| g | synth/direct spot game 1.500 |" in md


def test_splicing_replaces_only_the_text_between_the_markers():
    doc = f"# Title\n\nbefore\n{begin_marker('quick')}\nold table\n{end_marker('quick')}\nafter\n"
    new = splice(doc, "quick", "new table\n")
    assert new == doc.replace("old table", "new table")
    assert splice(new, "quick", "new table\n") == new   # regenerating is idempotent
    assert splice(None, "quick", "t\n") == f"{begin_marker('quick')}\nt\n{end_marker('quick')}\n"


@pytest.mark.parametrize("doc", ["no markers\n",
                                 f"{end_marker('quick')}\n{begin_marker('quick')}\n",
                                 f"{begin_marker('quick')}\n{begin_marker('quick')}\n"
                                 f"{end_marker('quick')}\n"])
def test_a_document_without_one_pair_of_markers_is_refused(doc):
    with pytest.raises(ValueError):
        splice(doc, "quick", "x\n")


def _one_spec_suite(tmp_path):
    d = tmp_path / "suite"
    d.mkdir()
    (d / "zz.rimmp").write_text(families.zigzag(2).text)
    return d


def test_the_command_regenerates_a_readme_section_in_place(tmp_path, capsys):
    d = _one_spec_suite(tmp_path)
    readme = tmp_path / "README.md"
    readme.write_text(f"# Doc\n{begin_marker(str(d))}\nstale\n{end_marker(str(d))}\ntail\n")
    assert main(["bench", "--suite", str(d), "--backends", "z3", "--timeout", "300",
                 "--markdown", str(readme)]) == 0
    text = readme.read_text()
    assert text.startswith("# Doc\n") and text.endswith(f"{end_marker(str(d))}\ntail\n")
    assert "stale" not in text and "| zz | z3 | incremental | sat |" in text


def test_a_markdown_file_without_markers_fails_before_any_cell_runs(tmp_path, capsys,
                                                                    monkeypatch):
    import rimmp_fm.bench.suite as suite_mod

    def no_run(*a, **k):
        raise AssertionError("a cell ran")
    monkeypatch.setattr(suite_mod, "run_suite", no_run)
    d = _one_spec_suite(tmp_path)
    doc = tmp_path / "notes.md"
    doc.write_text("my notes\n")
    assert main(["bench", "--suite", str(d), "--markdown", str(doc)]) == 2
    assert "needs exactly one" in capsys.readouterr().err
    assert doc.read_text() == "my notes\n"
