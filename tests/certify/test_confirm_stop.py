"""A bundle run that fails while its lemmas are being confirmed leaves no solver behind."""
from __future__ import annotations

import pytest

from rimmp_fm.certify.braking import confirm as C
from rimmp_fm.certify.braking import discharge as D
from rimmp_fm.errors import RimmpError


def test_a_failing_certify_stops_the_confirmation_it_started(tmp_path, monkeypatch):
    from rimmp_fm.certify.bundle import build
    started: list[C.Confirmation] = []
    real_start = C.start

    def start(*a, **k):
        started.append(real_start(*a, **k))
        return started[-1]
    monkeypatch.setattr(C, "start", start)

    def fail(*a, **k):
        raise RimmpError("the planner failed")
    import rimmp_fm.tmp as tmp_pkg
    monkeypatch.setattr(tmp_pkg, "plan", fail)
    spec = (build.Path(__file__).resolve().parents[2] / "specs" / "zigzag.rimmp").read_text()
    with pytest.raises(RimmpError, match="the planner failed"):
        build.certify(spec, str(tmp_path / "b"), confirm_lemmas=True)
    assert len(started) == 1
    assert not started[0]._thread.is_alive()       # stopped and joined, not left running
    for by in started[0]._runs or []:
        assert all(r.error in (None, D.STOPPED) or r.answers for r in by.values())
