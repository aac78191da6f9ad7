"""KeYmaera X export: the archive parses with the .kyx grammar, its constants are the
spec's, its guard is the robot's margin, and the bundle carries it."""

import pytest
from lark.exceptions import LarkError

import rimmp_fm
from rimmp_fm.certify.bundle.kyx import archive, definitions, parse_kyx
from rimmp_fm.check.braking import robot_params
from rimmp_fm.certify.braking.obligations import lemma_set
from rimmp_fm.cli.main import main

from bundle_cases import CERTS, SPECS


@pytest.mark.parametrize("name", ["warehouse", "zigzag"])
def test_the_archive_parses_and_its_constants_are_the_specs(name):
    spec = rimmp_fm.load_spec(SPECS / f"{name}.rimmp")
    text = archive(spec.name, lemma_set(spec)[0])
    defs = definitions(parse_kyx(text))
    robots = [r for r in spec.robots if r.controllable]
    assert len(defs) == len(robots)
    for r in robots:
        params, _ = robot_params(spec, r)
        assert defs[f"rimmp-fm {name}: passive safety of robot {r.name}"] == params
    assert "}*@invariant(v >= 0 & dx^2 + dy^2 = 1 & (v = 0 | abs(x-xo) > " in text
    assert "] (v > 0 -> (x - xo)^2 + (y - yo)^2 > Ds^2)" in text


def test_the_grammar_rejects_a_broken_archive():
    spec = rimmp_fm.load_spec(SPECS / "zigzag.rimmp")
    text = archive(spec.name, lemma_set(spec)[0])
    for broken in (text.replace("End.", "End", 1), text.replace(":=*;", ":=;", 1),
                   text.replace("t' = 1", "t' 1", 1)):
        with pytest.raises(LarkError):
            parse_kyx(broken)


def test_a_custom_margin_is_the_guard_of_the_archive():
    text = (SPECS / "zigzag.rimmp").read_text().replace(
        "delay 0.1", "delay 0.1\n  supervisor margin 2*v*v + D_s + 1", 1)
    spec = rimmp_fm.load_spec(text)
    out = archive(spec.name, lemma_set(spec)[0])
    ds = spec.robot("R1").radius
    assert f"?abs(x-xo) > {ds + 1} + 2*v^2 | abs(y-yo) > {ds + 1} + 2*v^2;" in out
    parse_kyx(out)


def test_rimmp_check_kyx_writes_the_file_and_every_bundle_with_a_robot_has_one(tmp_path):
    kyx = tmp_path / "z.kyx"
    assert main([str(SPECS / "zigzag.rimmp"), "--out", str(tmp_path / "b"), "--kyx", str(kyx),
                 "--quiet", "--jobs", "2"]) == 0
    assert kyx.read_text() == archive("zigzag", lemma_set(
        rimmp_fm.load_spec(SPECS / "zigzag.rimmp"))[0])
    for name in ("warehouse", "zigzag"):
        committed = (CERTS / name / "lemmas/passive-safety.kyx").read_text()
        assert definitions(parse_kyx(committed))
    assert main([str(SPECS / "relay.rimmp"), "--kyx", str(tmp_path / "r.kyx")]) == 2
    assert not (tmp_path / "r.kyx").exists()


def test_the_archive_has_the_stopped_branch():
    spec = rimmp_fm.load_spec(SPECS / "zigzag.rimmp")
    text = archive(spec.name, lemma_set(spec)[0])
    assert "{ ?v = 0; a := 0; w := 0; }" in text
    parse_kyx(text)


@pytest.mark.parametrize("tamper", [
    lambda t: t.replace("Real B = ", "Real B = 1000; /* was ", 1).replace(
        ";  /* braking", " */  /* braking", 1),
    lambda t: t.replace("> Ds^2)", "> 0)", 1),
])
def test_a_tampered_archive_is_rejected_naming_the_file(tmp_path, tamper):
    from bundle_cases import copy_bundle, reasons
    from rimmp_fm.certify.bundle.bundle import rehash
    out = copy_bundle("warehouse", tmp_path)
    kyx = out / "lemmas/passive-safety.kyx"
    text = kyx.read_text()
    bad = tamper(text)
    assert bad != text
    kyx.write_text(bad)
    rehash(out)
    res = rimmp_fm.audit(out, lemmas=False, solvers=())
    assert not res.ok
    assert any("byte for byte" in r for r in reasons(res, "lemmas/passive-safety.kyx"))
    assert main(["audit", str(out), "--no-solvers", "--quiet"]) == 1
