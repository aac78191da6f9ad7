"""Spot's limit of 32 acceptance sets: another translation, or "unknown" (exit 3), never a crash."""
import pytest

import rimmp_fm
from rimmp_fm.cli.main import main
from rimmp_fm.mission import synthesize

from mission_cases import SPECS

spot = pytest.importorskip("spot")
LIMIT = RuntimeError("Too many acceptance sets used.  The limit is 32.")


def _refuse_colored_parity(real):
    def translate(text, *options):
        if "colored" in options:
            raise LIMIT
        return real(text, *options)
    return translate


def test_a_mission_over_the_limit_is_solved_through_another_translation(monkeypatch):
    want = synthesize(rimmp_fm.load_spec(SPECS / "relay.rimmp"), game="spot")
    monkeypatch.setattr(spot, "translate", _refuse_colored_parity(spot.translate))
    got = synthesize(rimmp_fm.load_spec(SPECS / "relay.rimmp"), game="spot")
    assert got.status == want.status == "realizable" and got.check.ok


def test_a_mission_no_translation_can_hold_is_unknown_with_the_reason(monkeypatch, capsys):
    def translate(*a, **k):
        raise LIMIT
    monkeypatch.setattr(spot, "translate", translate)
    res = synthesize(rimmp_fm.load_spec(SPECS / "relay.rimmp"), game="spot")
    assert res.status == "unknown" and "acceptance sets" in res.explanation
    code = main(["synth", str(SPECS / "relay.rimmp"), "--quiet"])
    out = capsys.readouterr()
    assert code == 3 and "acceptance sets" in out.out + out.err


def test_other_spot_errors_are_not_taken_for_the_limit(monkeypatch):
    def translate(*a, **k):
        raise RuntimeError("something else")
    monkeypatch.setattr(spot, "translate", translate)
    with pytest.raises(RuntimeError, match="something else"):
        synthesize(rimmp_fm.load_spec(SPECS / "relay.rimmp"), game="spot")


def test_a_check_over_the_limit_is_unknown_not_an_answer(monkeypatch):
    import rimmp_fm.mission.synth as synth

    def check(*a, **k):
        raise LIMIT
    monkeypatch.setattr(synth, "check_outcome", check)
    res = synthesize(rimmp_fm.load_spec(SPECS / "relay.rimmp"), game="spot")
    assert res.status == "unknown" and "independent check" in res.explanation
