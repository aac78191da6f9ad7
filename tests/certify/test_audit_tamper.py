"""Property: any single edit of a JSON value or list element in any bundle file,
followed by re-hashing the manifest, is either rejected by the audit or leaves
a bundle that makes exactly the same claims.  Run without solver runs over the
committed bundles (115 mutations each) and, for a "no plan within K_max" with its
unsat certificates, over crowded cut to horizon 7 (60 mutations; 520 in all, at
least 500 as issue 8 asks): every audit re-checks every unsat certificate, and the
committed crowded's 13 (a megabyte, most of it K = 10..12) would make each example
the dearest; one case tampers with the committed crowded's largest certificate.
Each example first draws the kind of file (the manifest, a plan, the strategy,
results.json, a lemma certificate, an unsat certificate, ...) and then one file of
that kind, so the few files that carry the claims get as many mutations as the
many certificates.  A second property reorders the manifest's claims or files (no
verdict changes) and adds a listed file that no claim needs (refused).

Each bundle's property and its tally run in one process (tests/conftest.py puts
them in one ``xdist_group``), so the tally counts what that process ran."""
from __future__ import annotations

import copy
import functools
import json
import pickle
import shutil
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import MANIFEST, rehash

from bundle_cases import BUNDLES, CERTS

PER_BUNDLE = 115
#: the property over unsat certificates runs on crowded cut to this horizon (8
#: certificates, a tenth of the committed 13's bytes; those have a mutation property
#: of their own, tests/check/test_unsat.py, and one case here)
SMALL_HORIZON = 7
FEWER = {"crowded": 60}
#: issue 8: the tamper property runs at least this many mutations over the bundles
AT_LEAST = 500


def examples(name: str) -> int:
    """The mutations the property runs on bundle ``name``."""
    return FEWER.get(name, PER_BUNDLE)


def kind(file: str) -> str:
    """The kind of a bundle file the property draws first: a plan, a lemma certificate,
    an unsat certificate, or the file itself (the manifest, the strategy, ...)."""
    if file.endswith(".cert.json"):
        return "lemma certificate"
    if file.startswith("unsat/"):
        return "unsat certificate"
    if file.startswith("plans/"):
        return "plan"
    return file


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


#: bundle name -> the (kind, file, path, op) of every mutation the property ran here
_tally: dict[str, list[tuple[str, str, tuple, str]]] = {}


def _claims(bundle: Path):
    return json.loads((bundle / "manifest.json").read_text())["claims"]


@functools.lru_cache(maxsize=None)
def _source(name: str | Path, file: str) -> tuple[bytes, object, tuple, tuple[str, ...]]:
    """The bytes of ``file`` in bundle ``name`` (committed, or a directory), its document,
    every location in it and its strings, read once per process (every example draws
    from them)."""
    raw = (CERTS / name / file).read_bytes()
    doc = json.loads(raw)
    return raw, doc, tuple(_locations(doc)), tuple(sorted(set(_strings(doc))))


@pytest.fixture
def work_copy(tmp_path):
    """``copy(name)``: one private copy of bundle ``name`` (committed, or a directory)
    for all the examples of a test (each example edits one file and the manifest, and
    puts both back)."""
    def copy(name: str | Path) -> Path:
        b = tmp_path / Path(name).name
        if not b.exists():
            shutil.copytree(CERTS / name, b)
        return b
    return copy


@pytest.fixture(scope="session")
def small_crowded(tmp_path_factory) -> Path:
    """crowded with horizon SMALL_HORIZON, certified once per session: "no plan within
    K_max" with one unsat certificate per K, as the committed crowded, but small."""
    text = (CERTS / "crowded" / "spec.rimmp").read_text(encoding="utf-8")
    assert "horizon 12" in text
    out = tmp_path_factory.mktemp("small-crowded") / "crowded"
    res = rimmp_fm.certify(text.replace("horizon 12", f"horizon {SMALL_HORIZON}"), out, jobs=1)
    fill = next(c for c in res.claims if c["id"] == "problem fill")
    assert fill["kind"] == "no-plan" and len(fill["unsat_certificates"]) == SMALL_HORIZON + 1
    return out


#: the trusted core's pure derivations that every example of one bundle repeats on the
#: same input (the spec is never mutated, and a mutation edits one file), as (module,
#: function): the braking lemmas of a robot's constants, each lemma certificate's verdict
#: and each plan's check (a strategy's computed moves: most of a warehouse audit)
MEMOIZED = (("rimmp_fm.check.brakingaudit", "braking_lemmas"),
            ("rimmp_fm.check.brakingaudit", "certificate_verdict"),
            ("rimmp_fm.check.plan", "check_plan"))


def _memoize(monkeypatch) -> None:
    import importlib
    for module, fn in MEMOIZED:
        mod = importlib.import_module(module)
        monkeypatch.setattr(mod, fn, _once(getattr(mod, fn)))


def _once(fn):
    """``fn`` computed once per argument value: the key is the pickled arguments (equal
    bytes, equal values; ``True`` and ``1`` pickle apart), and each call gets a fresh
    copy of the result, so no caller can edit what a later call is given."""
    done: dict[bytes, bytes] = {}

    @functools.wraps(fn)
    def once(*args, **kwargs):
        key = pickle.dumps((args, sorted(kwargs.items())), pickle.HIGHEST_PROTOCOL)
        if key not in done:
            done[key] = pickle.dumps(fn(*args, **kwargs), pickle.HIGHEST_PROTOCOL)
        return pickle.loads(done[key])
    return once


@pytest.fixture
def core_once(monkeypatch):
    """:data:`MEMOIZED` computed once per input for the examples of one test (the audit
    still runs every step of every example; tests/certify/test_audit_tamper.py's
    test_the_memo_changes_no_audit_result pins that the results are the same)."""
    _memoize(monkeypatch)


def _outcome(res) -> tuple:
    return (res.exit_code, sorted(map(str, res.failures)), sorted(map(str, res.verdicts)))


def test_the_memo_changes_no_audit_result(tmp_path, monkeypatch):
    """The audit with :data:`MEMOIZED` computed once per input says what the plain
    audit says, on the committed bundle and on copies whose lemma certificate or one
    computed move's plan is edited (a memo that handed the edited file the original's
    verdict would accept it), each seen before and after the others."""
    src = CERTS / "warehouse"
    cert = "lemmas/universal-L1_margin.cert.json"
    raw, doc, where, _ = _source("warehouse", cert)
    numbers = [p for p in where if _at(doc, p).__class__ is int]
    copies = [src]
    for i, path in enumerate(numbers[:1]):
        b = tmp_path / f"edited-{i}"
        shutil.copytree(src, b)
        edited = json.loads(raw)
        _at(edited, path[:-1])[path[-1]] += 1
        (b / cert).write_text(json.dumps(edited, indent=1) + "\n")
        rehash(b)
        copies.append(b)
    b = tmp_path / "edited-move"                 # a computed move's waypoint shifted
    shutil.copytree(src, b)
    strategy = json.loads((src / "strategy.json").read_text())
    strategy["moves"][0]["plan"]["waypoints"][1][0] = "9/2"
    (b / "strategy.json").write_text(json.dumps(strategy, indent=1) + "\n")
    rehash(b)
    copies.append(b)
    plain = [_outcome(rimmp_fm.audit(b, use_solvers=False)) for b in copies]
    assert plain[0][0] == 0 and all(o[0] == 1 for o in plain[1:]), plain
    _memoize(monkeypatch)
    for b in copies + copies[::-1]:      # each input seen before and after the others
        assert _outcome(rimmp_fm.audit(b, use_solvers=False)) == plain[copies.index(b)], b


def _at(doc, path):
    for p in path:
        doc = doc[p]
    return doc


@pytest.mark.parametrize("name", [b for b in BUNDLES if b not in FEWER])
@settings(max_examples=PER_BUNDLE, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_tampered_bundle_is_rejected_or_makes_the_same_claims(name, data, work_copy,
                                                                core_once):
    _tamper(name, data, work_copy(name))


@pytest.mark.parametrize("name", sorted(FEWER))
@settings(max_examples=min(FEWER.values()), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_tampered_bundle_with_unsat_certificates_is_rejected_or_makes_the_same_claims(
        name, data, work_copy, core_once, small_crowded):
    _tamper(name, data, work_copy(small_crowded), small_crowded, favour="unsat certificate")


def test_the_committed_crowdeds_largest_unsat_certificate_tampered_is_rejected(tmp_path):
    """The one crowded case: a step of K = 12's certificate (the largest, beyond the
    property's horizon) cites another hint; re-hashed, the audit rejects it by name."""
    b = tmp_path / "crowded"
    shutil.copytree(CERTS / "crowded", b)
    cert = b / "unsat/fill/k12.json"
    doc = json.loads(cert.read_text())
    step = doc["steps"][len(doc["steps"]) // 2]
    step[2] = [h + 1 if isinstance(h, int) else h for h in step[2]]
    cert.write_text(json.dumps(doc))
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1, res.lines()
    assert any(f.file == "unsat/fill/k12.json" and f.claim == "problem fill"
               for f in res.failures), res.failures


def _tamper(name, data, b: Path, src: Path | None = None, favour: str | None = None):
    """One mutation of bundle ``name`` (its copy ``b``; ``src`` where it comes from);
    ``favour``: a kind drawn as often as all the others together (what the test is for)."""
    src = src or CERTS / name
    files = _json_files(src)
    kinds = sorted({kind(f) for f in files})
    if favour is not None:
        kinds += [favour] * (len(kinds) - 1)
    # kind, file and location from a seeded Random (replayable, and uniform): hypothesis's
    # own small draws favour the first indices, so sampled_from left one of crowded's six
    # kinds out in 60 examples and mutated many a file's first key again and again
    rnd = data.draw(st.randoms(use_true_random=False), label="where")
    which = rnd.choice(kinds)
    file = rnd.choice([f for f in files if kind(f) == which])
    raw, doc, where, names = _source(src, file)
    path = rnd.choice(where)
    parent = doc
    for p in path[:-1]:
        parent = parent[p]
    op = data.draw(st.sampled_from(_ops(parent[path[-1]], parent)), label="op")
    # a fresh document from the text: the cached one is never edited
    mutated = _mutate(json.loads(raw), path, op, data, list(names))
    assume(mutated != doc)          # an edit that changes nothing is not a mutation
    _tally.setdefault(name, []).append((which, file, path, op))
    manifest = (src / MANIFEST).read_bytes()
    try:
        (b / file).write_text(json.dumps(mutated, indent=1, ensure_ascii=False) + "\n")
        rehash(b)
        res = rimmp_fm.audit(b, use_solvers=False)
        assert not any(f.file == "(bundle)" for f in res.failures), \
            f"{file} {path} {op}: the audit broke: {res.failures}"
        if res.ok:
            assert _claims(b) == _claims(src), f"{file} {path} {op}: accepted, other claims"
        else:
            assert res.exit_code in (1, 2) and res.failures
    finally:    # the copy is the committed bundle again for the next example
        (b / file).write_bytes(raw)
        (b / MANIFEST).write_bytes(manifest)


def _configured(name: str) -> int:
    """The examples the property's own hypothesis settings give bundle ``name`` (what
    runs, whatever the constants above say)."""
    test = (test_a_tampered_bundle_with_unsat_certificates_is_rejected_or_makes_the_same_claims
            if name in FEWER else test_a_tampered_bundle_is_rejected_or_makes_the_same_claims)
    return test._hypothesis_internal_use_settings.max_examples


@pytest.mark.parametrize("name", BUNDLES)
def test_the_tamper_property_ran_every_mutation_of_the_bundle(name):
    """Runs after the property on ``name`` (file order, same process): it ran every
    example its settings give (AT_LEAST in all over the bundles), each a real mutation,
    at least two in three distinct, and it mutated every kind of file the bundle has."""
    assert sum(_configured(b) for b in BUNDLES) >= AT_LEAST
    if name not in _tally:
        pytest.skip("the property test did not run on this bundle in this process")
    ran = _tally[name]
    assert len(ran) >= _configured(name), len(ran)
    # hypothesis favours the simplest draws (a file's first key), so some repeat; most
    # must not, or the count above would overstate what was tried
    assert len(set(ran)) >= 2 / 3 * len(ran), "the property repeated its mutations"
    files = _json_files(CERTS / name)
    assert {k for k, *_ in ran} == {kind(f) for f in files}, sorted({k for k, *_ in ran})


# ------------------------------------------------------------ order and extra files
SHAPE_PER_BUNDLE = 15
#: crowded's audit costs three of the others' (its 13 unsat certificates): the three
#: reorderings and additions twice each
SHAPE_FEWER = {"crowded": 6}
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


@pytest.mark.parametrize("name", [b for b in BUNDLES if b not in SHAPE_FEWER])
@settings(max_examples=SHAPE_PER_BUNDLE, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_reordered_claims_or_files_change_nothing_and_an_added_file_is_refused(name, data,
                                                                              core_once):
    """Reordering the manifest's claims (README regenerated, as a forger would) or its
    files changes no verdict; a file added and listed that no claim needs is refused."""
    _reorder(name, data)


@pytest.mark.parametrize("name", sorted(SHAPE_FEWER))
@settings(max_examples=min(SHAPE_FEWER.values()), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_reordered_claims_or_files_of_a_bundle_with_unsat_certificates_change_nothing(
        name, data, core_once):
    _reorder(name, data)


def _reorder(name, data):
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


# found by the tamper property under another seed: the word was round-tripped as any text
@pytest.mark.parametrize("word", ["1/2", "now", "at release", ""])
def test_a_lemma_claims_confirmed_word_changed_to_another_string_is_refused(tmp_path, word):
    b = tmp_path / "warehouse"
    shutil.copytree(CERTS / "warehouse", b)
    claims = _claims(b)
    i = next(i for i, c in enumerate(claims) if c.get("confirmed") == "not confirmed")
    _rewrite_manifest(b, lambda m: m["claims"][i].update(confirmed=word))
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert not res.ok and res.exit_code == 1 and res.failures
