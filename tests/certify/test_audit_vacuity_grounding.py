"""The audit applies the core's vacuity rule and the loader's grounding limits to its
spec copy: a re-hashed bundle whose mission became vacuous is rejected (exit 1, the
spec file named); a spec copy that grounds beyond the limits is malformed (exit 2)."""
from __future__ import annotations

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import rehash
from rimmp_fm.cli.main import main

from bundle_cases import copy_bundle, reasons


def _forge_spec(b, old: str, new: str) -> None:
    spec = b / "spec.rimmp"
    text = spec.read_text(encoding="utf-8")
    assert old in text
    spec.write_text(text.replace(old, new), encoding="utf-8")
    rehash(b)


def test_a_bundle_whose_init_allows_no_state_is_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    _forge_spec(b, "init s = 0", "init s = 0 & s = 1")
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.status == "failed"
    assert any("no mission state satisfies init" in r for r in reasons(res, "spec.rimmp"))


def test_a_bundle_whose_assume_no_run_satisfies_is_rejected(tmp_path, capsys):
    b = copy_bundle("relay", tmp_path)
    _forge_spec(b, "guarantee G F s = 3", "assume G F s = 3 & G s = 0\n  guarantee G F s = 3")
    assert main(["audit", str(b), "--no-solvers"]) == 1
    assert "no run of the environment satisfies the assume" in capsys.readouterr().out


def test_a_spec_copy_that_grounds_beyond_the_limits_is_malformed(tmp_path, capsys):
    b = copy_bundle("relay", tmp_path)
    _forge_spec(b, "rest:  true -> true",
                "rest:  true -> true\n    w(a in {p, q, r, t}, b in {p, q, r, t}, "
                "c in {p, q, r, t}, d in {p, q, r, t}, e in {p, q, r, t}, "
                "f in {p, q, r, t}, g in {p, q, r, t}): true -> true")
    assert main(["audit", str(b), "--no-solvers"]) == 2
    out = capsys.readouterr()
    assert "grounding command 'w'" in out.out + out.err
    assert "grounded actions and commands" in out.out + out.err
