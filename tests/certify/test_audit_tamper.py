"""Property: any single edit of a JSON value or list element in any bundle file,
followed by re-hashing the manifest, is either rejected by the audit or leaves
a bundle that makes exactly the same claims.  Run over the four committed
bundles (130 mutations each, 520 in all) without solver runs.  A second property
reorders the manifest's claims or files (no verdict changes) and adds a listed file
that no claim needs (refused)."""
from __future__ import annotations

import copy
import json
import shutil
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import rehash

from bundle_cases import BUNDLES, CERTS

PER_BUNDLE = 115
#: crowded's 13 unsat certificates make each of its audits the dearest (about 1.5 s);
#: they have a mutation property of their own (tests/check/test_unsat.py)
FEWER = {"crowded": 60}


def _json_files(bundle: Path) -> list[str]:
    return sorted(p.relative_to(bundle).as_posix() for p in bundle.rglob("*.json")
                  if p.name != "timings.json")


def _locations(doc, path=()):
    """Every (path to a value) below the root, containers included."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out.append(path + (k,))
            out += _locations(v, path + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out.append(path + (i,))
            out += _locations(v, path + (i,))
    return out


def _strings(doc) -> list[str]:
    if isinstance(doc, dict):
        return [s for k, v in doc.items() for s in [k, *_strings(v)]]
    if isinstance(doc, list):
        return [s for v in doc for s in _strings(v)]
    return [doc] if isinstance(doc, str) else []


def _ops(value, parent) -> list[str]:
    ops = ["retype"]
    if isinstance(value, bool):
        ops.append("flip")
    elif isinstance(value, int):
        ops.append("number")
    elif isinstance(value, str):
        ops += ["rename", "other-name"]
    elif value is None:
        ops.append("fill")
    ops.append("drop")
    if isinstance(parent, list):
        ops.append("duplicate")
    return ops


def _mutate(doc, path, op: str, data, names: list[str]):
    parent = doc
    for p in path[:-1]:
        parent = parent[p]
    key = path[-1]
    value = parent[key]
    if op == "flip":
        parent[key] = not value
    elif op == "number":
        parent[key] = value + data.draw(st.sampled_from([-3, -2, -1, 1, 2, 3, 10 ** 6]))
    elif op == "rename":
        parent[key] = value + data.draw(st.sampled_from(["x", "'", " ", "0"]))
    elif op == "other-name":
        parent[key] = data.draw(st.sampled_from(names + [""]))
    elif op == "fill":
        parent[key] = data.draw(st.sampled_from([0, "", False, []]))
    elif op == "retype":
        parent[key] = data.draw(st.sampled_from([None, 0, "1/2", True, [], {}]))
    elif op == "drop":
        del parent[key]
    elif op == "duplicate":
        parent.insert(key, copy.deepcopy(value))
    return doc


_tally: dict[str, int] = {}


def _claims(bundle: Path):
    return json.loads((bundle / "manifest.json").read_text())["claims"]


@pytest.mark.parametrize("name", [b for b in BUNDLES if b not in FEWER])
@settings(max_examples=PER_BUNDLE, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_tampered_bundle_is_rejected_or_makes_the_same_claims(name, data):
    _tamper(name, data)


@pytest.mark.parametrize("name", sorted(FEWER))
@settings(max_examples=min(FEWER.values()), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_tampered_bundle_with_unsat_certificates_is_rejected_or_makes_the_same_claims(
        name, data):
    _tamper(name, data)


def _tamper(name, data):
    src = CERTS / name
    files = _json_files(src)
    file = data.draw(st.sampled_from(files), label="file")
    doc = json.loads((src / file).read_text())
    where = _locations(doc)
    path = data.draw(st.sampled_from(where), label="path")
    parent = doc
    for p in path[:-1]:
        parent = parent[p]
    op = data.draw(st.sampled_from(_ops(parent[path[-1]], parent)), label="op")
    mutated = _mutate(copy.deepcopy(doc), path, op, data, sorted(set(_strings(doc))))
    assume(mutated != doc)          # an edit that changes nothing is not a mutation
    _tally[name] = _tally.get(name, 0) + 1
    with tempfile.TemporaryDirectory() as tmp:
        b = Path(tmp) / name
        shutil.copytree(src, b)
        (b / file).write_text(json.dumps(mutated, indent=1, ensure_ascii=False) + "\n")
        rehash(b)
        res = rimmp_fm.audit(b, use_solvers=False)
        assert not any(f.file == "(bundle)" for f in res.failures), \
            f"{file} {path} {op}: the audit broke: {res.failures}"
        if res.ok:
            assert _claims(b) == _claims(src), f"{file} {path} {op}: accepted, other claims"
        else:
            assert res.exit_code in (1, 2) and res.failures


def test_the_tamper_property_ran_at_least_500_mutations():
    """Runs after the property (file order): it saw >= 500 real mutations in all."""
    if len(_tally) < len(BUNDLES):
        pytest.skip("the property test did not run in this session")
    assert sum(_tally.values()) >= 500, _tally


# ------------------------------------------------------------ order and extra files
SHAPE_PER_BUNDLE = 15
EXTRA_FILES = ["NOTES.txt", "plans/proof.json", "plans/reach2.json", "strategy.json",
               "counter_strategy.json", "refuted.json", "lemmas/universal-L9_extra.smt2",
               "lemmas/universal-L9_extra.cert.json", "lemmas/passive-safety.kyx",
               "lemmas/notes/readme.txt"]
EXTRA_CONTENT = ["{}\n", '{"owner": "sys", "nodes": [], "initial": [], "edges": []}\n',
                 "certified by hand\n", '{"pairs": [], "k_max": 0, "task": null}\n', ""]


_BASE: dict = {}


def _regenerate_readme(b: Path) -> None:
    from rimmp_fm.certify.bundle.readme import readme_text
    m = json.loads((b / "manifest.json").read_text())
    head = {k: v for k, v in m.items() if k not in ("format", "format_version", "unsigned",
                                                     "files")}
    results = json.loads((b / "lemmas/results.json").read_text())
    (b / "README.txt").write_text(readme_text(head, results))


def _rewrite_manifest(b: Path, edit) -> None:
    m = json.loads((b / "manifest.json").read_text())
    edit(m)
    (b / "manifest.json").write_text(json.dumps(m, indent=1, ensure_ascii=False) + "\n")


@pytest.mark.parametrize("name", BUNDLES)
@settings(max_examples=SHAPE_PER_BUNDLE, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_reordered_claims_or_files_change_nothing_and_an_added_file_is_refused(name, data):
    """Reordering the manifest's claims (README regenerated, as a forger would) or its
    files changes no verdict; a file added and listed that no claim needs is refused."""
    src = CERTS / name
    op = data.draw(st.sampled_from(["claims", "files", "add"]), label="op")
    with tempfile.TemporaryDirectory() as tmp:
        b = Path(tmp) / name
        shutil.copytree(src, b)
        if op == "claims":
            order = data.draw(st.permutations(range(len(_claims(src)))), label="order")
            _rewrite_manifest(b, lambda m: m.update(claims=[m["claims"][i] for i in order]))
            _regenerate_readme(b)
            rehash(b)
        elif op == "files":
            names = list(json.loads((src / "manifest.json").read_text())["files"])
            order = data.draw(st.permutations(names), label="order")
            _rewrite_manifest(b, lambda m: m.update(files={k: m["files"][k] for k in order}))
        else:
            extra = data.draw(st.sampled_from(EXTRA_FILES), label="file")
            assume(not (b / extra).exists())
            (b / extra).parent.mkdir(parents=True, exist_ok=True)
            (b / extra).write_text(data.draw(st.sampled_from(EXTRA_CONTENT), label="content"))
            rehash(b)
        res = rimmp_fm.audit(b, use_solvers=False)
        base = _BASE.get(name) or _BASE.setdefault(name, rimmp_fm.audit(src, use_solvers=False))
        assert not any(f.file == "(bundle)" for f in res.failures), res.failures
        if op == "add":
            assert res.exit_code in (1, 2) and any(f.file == extra for f in res.failures), \
                res.lines()
        else:
            assert res.exit_code == base.exit_code, res.lines()
            assert sorted(map(str, res.verdicts)) == sorted(map(str, base.verdicts))
