"""``rimmp-check plan --certify-unsat DIR``: every unsat K certified by the core, said in --json."""
import json
import sys
from pathlib import Path

from rimmp_fm.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "check"))
from unsat_specs import CORRIDOR  # noqa: E402


def test_plan_json_says_which_answers_are_certified(tmp_path, capsys):
    spec = tmp_path / "corridor.rimmp"
    spec.write_text(CORRIDOR)
    assert main(["plan", str(spec), "--json"]) == 0
    plain = json.loads(capsys.readouterr().out)
    assert [h["certified"] for h in plain["horizons"]] == [False] * 4 + [True]
    out = tmp_path / "certs"
    assert main(["plan", str(spec), "--json", "--certify-unsat", str(out)]) == 0
    got = json.loads(capsys.readouterr().out)
    assert [h["certified"] for h in got["horizons"]] == [True] * 5
    assert [h.get("certificate") for h in got["horizons"]][:4] == [f"k{k}.json" for k in range(4)]
    assert sorted(p.name for p in out.iterdir()) == [f"k{k}.json" for k in range(4)]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".certs.tmp-")]


def test_a_certificate_beyond_the_audits_limits_is_not_called_certified(tmp_path, capsys,
                                                                         monkeypatch):
    # plan --certify-unsat accepts a certificate exactly as a bundle's: its text
    # through the audit's strict reader and limits, then the core
    import rimmp_fm.check.unsat as U
    from rimmp_fm.check.reader import BundleFormatError

    def too_large(doc, name):
        raise BundleFormatError(name, "over the size limit")
    monkeypatch.setattr(U, "check_size", too_large)
    spec = tmp_path / "corridor.rimmp"
    spec.write_text(CORRIDOR)
    out = tmp_path / "certs"
    assert main(["plan", str(spec), "--json", "--certify-unsat", str(out)]) == 0
    got = json.loads(capsys.readouterr().out)
    assert [h["certified"] for h in got["horizons"]] == [False] * 4 + [True]
    assert not out.exists() or not list(out.iterdir())
