"""The package is layered: imports only go down (README "Layout").

Built on the ``ast`` of every module, so a lazy import inside a function
counts as much as one at the top.  ``if TYPE_CHECKING:`` imports are skipped
(they never run).
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "rimmp_fm"

# lowest first; a module may import its own layer and any layer to its left
LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors", "_version", "status", "_exact", "cancel", "_lazy", "_values"),
    ("solvers",),
    ("logic",),
    ("geometry",),
    ("lang", "grammar"),
    ("check",),
    ("tmp",),
    ("mission",),
    ("certify",),
    ("report",),
    ("motion",),
    ("viz",),
    ("bench",),
    ("cli",),
)
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}
TOP = len(LAYERS)  # the package root rimmp_fm/__init__.py re-exports every layer

# Upward edges allowed for a stated reason (none today): (importing module,
# imported module): why it is still here
ALLOWED_UPWARD: dict[tuple[str, str], str] = {
}

# Import cycles between modules of one layer that are still allowed, each with the
# edit that removes it (none today)
ALLOWED_CYCLES: dict[frozenset[str], str] = {
}

# the trusted checking core imports only these (PLAN: "check" sits right after lang):
# these packages and what is below them ...
CHECK_MAY_IMPORT = ("rimmp_fm.errors", "rimmp_fm.status", "rimmp_fm._version", "rimmp_fm._exact",
                    "rimmp_fm.logic.ast", "rimmp_fm.logic.types", "rimmp_fm.logic.semantics",
                    "rimmp_fm.geometry", "rimmp_fm.check")
# ... and of lang the loader (with its grounding limits) and the model only (not
# lang.text_api, which reaches logic.bmc); lang.margin is the model's supervisor-margin
# tree (it imports only the error types)
CHECK_MAY_IMPORT_EXACTLY = ("rimmp_fm.lang", "rimmp_fm.lang.load", "rimmp_fm.lang.model",
                            "rimmp_fm.lang.source", "rimmp_fm.lang.formula", "rimmp_fm.lang.margin",
                            "rimmp_fm.lang.limits")


def check_may_import(mod: str) -> bool:
    return mod in CHECK_MAY_IMPORT_EXACTLY or any(mod == m or mod.startswith(m + ".")
                                                  for m in CHECK_MAY_IMPORT)


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _is_package(mod: str) -> bool:
    return (ROOT.parent / mod.replace(".", "/") / "__init__.py").is_file()


def _exists(mod: str) -> bool:
    p = ROOT.parent / mod.replace(".", "/")
    return p.with_suffix(".py").is_file() or (p / "__init__.py").is_file()


def _type_checking_only(tree: ast.AST) -> set[int]:
    """ids of import nodes under ``if TYPE_CHECKING:``."""
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If):
            t = node.test
            name = (t.id if isinstance(t, ast.Name)
                    else t.attr if isinstance(t, ast.Attribute) else "")
            if name == "TYPE_CHECKING":
                out.update(id(n) for b in node.body for n in ast.walk(b))
    return out


def imports_of(path: Path) -> set[str]:
    """Every rimmp_fm module ``path`` imports (top-level or lazy)."""
    mod = module_name(path)
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    skip = _type_checking_only(tree)
    out: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.split(".")[0] == "rimmp_fm")
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "rimmp_fm":
                continue
            # ``from pkg import sub`` imports the submodule pkg.sub
            subs = [f"{target}.{a.name}" for a in node.names if _is_package(target)
                    and _exists(f"{target}.{a.name}")]
            out.update(subs or [target])
    return out


def graph() -> dict[str, set[str]]:
    return {module_name(p): imports_of(p) for p in sorted(ROOT.rglob("*.py"))}


def layer_of(mod: str) -> str | None:
    parts = mod.split(".")
    return parts[1] if len(parts) > 1 else None   # None: the package root


def rank(mod: str) -> int:
    layer = layer_of(mod)
    if layer is None:
        return TOP
    if layer not in RANK:
        raise AssertionError(f"{mod}: package {layer!r} is in no layer of tests/test_layers.py")
    return RANK[layer]


def upward_edges(g: dict[str, set[str]]) -> list[tuple[str, str]]:
    return sorted((a, b) for a, targets in g.items() for b in targets if rank(b) > rank(a))


def layer_cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected sets of two or more layers."""
    edges: dict[str, set[str]] = {}
    for a, targets in g.items():
        for b in targets:
            la, lb = layer_of(a) or "<root>", layer_of(b) or "<root>"
            if la != lb:
                edges.setdefault(la, set()).add(lb)
            edges.setdefault(lb, set())
    return strongly_connected(edges)


def module_cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected sets of two or more modules of one layer (lazy imports
    included, ``if TYPE_CHECKING:`` ones not)."""
    edges: dict[str, set[str]] = {}
    for a, targets in g.items():
        edges.setdefault(a, set())
        for b in targets:
            if b in g and b != a and layer_of(a) == layer_of(b):
                edges[a].add(b)
    return strongly_connected(edges)


def strongly_connected(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected sets of two or more nodes (Tarjan, iteratively)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on, stack, out = set(), [], []
    for start in sorted(edges):
        if start in index:
            continue
        work = [(start, iter(sorted(edges[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on.add(start)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(edges[w]))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


@pytest.fixture(scope="module")
def sources() -> dict[str, set[str]]:
    """The import graph of the sources, parsed once for the tests below (read only)."""
    return graph()


def test_no_module_imports_a_higher_layer(sources):
    found = [e for e in upward_edges(sources) if e not in ALLOWED_UPWARD]
    assert not found, "upward imports:\n" + "\n".join(f"  {a} -> {b}" for a, b in found)


def test_the_allow_list_holds_only_edges_that_still_exist(sources):
    stale = set(ALLOWED_UPWARD) - set(upward_edges(sources))
    assert not stale, f"remove from ALLOWED_UPWARD: {sorted(stale)}"


def test_no_cycle_across_layers_besides_the_allowed_edges(sources):
    g = {a: {b for b in targets if (a, b) not in ALLOWED_UPWARD} for a, targets in sources.items()}
    assert layer_cycles(g) == []


def test_no_cycle_inside_a_layer_besides_the_allowed_ones(sources):
    found = [c for c in module_cycles(sources) if frozenset(c) not in ALLOWED_CYCLES]
    assert not found, "import cycles inside a layer:\n" + "\n".join(
        "  " + " <-> ".join(c) for c in found)


def test_the_allowed_cycles_still_exist(sources):
    stale = set(ALLOWED_CYCLES) - {frozenset(c) for c in module_cycles(sources)}
    assert not stale, f"remove from ALLOWED_CYCLES: {sorted(sorted(c) for c in stale)}"


# certify/ is split by job in pipeline order (README "Layout"); inside the layer its
# subpackages also only import down this list
CERTIFY_ORDER = ("braking", "bundle", "auditing")


def certify_upward_edges(g: dict[str, set[str]]) -> list[tuple[str, str]]:
    """Edges from a certify subpackage to a later one (or to the package root's names)."""
    def sub(mod: str) -> int | None:
        parts = mod.split(".")
        if parts[:2] != ["rimmp_fm", "certify"]:
            return None
        if len(parts) == 2:
            return len(CERTIFY_ORDER)       # the package root re-exports the public names
        if parts[2] not in CERTIFY_ORDER:
            raise AssertionError(f"{mod}: certify/{parts[2]} is not in CERTIFY_ORDER")
        return CERTIFY_ORDER.index(parts[2])
    out = []
    for a, targets in g.items():
        for b in targets:
            ra, rb = sub(a), sub(b)
            if ra is not None and rb is not None and rb > ra:
                out.append((a, b))
    return sorted(out)


def test_the_certify_subpackages_import_only_down_the_pipeline(sources):
    found = certify_upward_edges(sources)
    assert not found, "upward imports in certify/:\n" + "\n".join(
        f"  {a} -> {b}" for a, b in found)


def test_an_upward_edge_inside_certify_is_found():
    g = {"rimmp_fm.certify.braking.certs": {"rimmp_fm.certify.bundle.serialize"},
         "rimmp_fm.certify.auditing.auditor": {"rimmp_fm.certify.braking.certs"},
         "rimmp_fm.certify.bundle.build": {"rimmp_fm.certify"}}
    assert certify_upward_edges(g) == [
        ("rimmp_fm.certify.braking.certs", "rimmp_fm.certify.bundle.serialize"),
        ("rimmp_fm.certify.bundle.build", "rimmp_fm.certify")]


def test_the_cycle_finder_finds_a_cycle_inside_a_layer():
    g = {"rimmp_fm.bench.a": {"rimmp_fm.bench.b"}, "rimmp_fm.bench.b": {"rimmp_fm.bench.a"},
         "rimmp_fm.bench.c": {"rimmp_fm.bench.a"}, "rimmp_fm.cli.x": {"rimmp_fm.bench.c"}}
    assert module_cycles(g) == [["rimmp_fm.bench.a", "rimmp_fm.bench.b"]]


def test_the_leaf_modules_import_nothing_of_the_package(sources):
    g = sources
    for leaf in ("rimmp_fm.errors", "rimmp_fm._version", "rimmp_fm.status", "rimmp_fm._exact",
                 "rimmp_fm._values"):
        assert g[leaf] == set(), leaf


@pytest.mark.skipif(not (ROOT / "check").is_dir(),
                    reason="the trusted core rimmp_fm/check is not built yet")
def test_the_trusted_core_imports_only_what_it_may_trust(sources):
    bad = sorted((a, b) for a, targets in sources.items() if a.startswith("rimmp_fm.check")
                 for b in targets if not check_may_import(b))
    assert not bad, bad


def test_the_trusted_core_rule_refuses_the_encoder_and_the_text_api():
    assert check_may_import("rimmp_fm.lang.model") and check_may_import("rimmp_fm.geometry.ops")
    assert not check_may_import("rimmp_fm.lang.text_api")
    assert not check_may_import("rimmp_fm.logic.encode")
    assert not check_may_import("rimmp_fm.tmp.itmp")


# ---- the checker itself can fail: its parts on made-up graphs
def test_an_upward_edge_is_found():
    g = {"rimmp_fm.geometry.x": {"rimmp_fm.logic.ast"},
         "rimmp_fm.logic.ast": {"rimmp_fm.lang.parser"}}
    assert upward_edges(g) == [("rimmp_fm.logic.ast", "rimmp_fm.lang.parser")]


def test_a_cycle_through_three_layers_is_found():
    g = {"rimmp_fm.lang.a": {"rimmp_fm.logic.b"}, "rimmp_fm.logic.b": {"rimmp_fm.geometry.c"},
         "rimmp_fm.geometry.c": {"rimmp_fm.lang.d"}, "rimmp_fm.tmp.e": {"rimmp_fm.lang.a"}}
    assert layer_cycles(g) == [["geometry", "lang", "logic"]]


def test_a_lazy_relative_import_inside_a_function_counts(tmp_path, monkeypatch):
    pkg = tmp_path / "rimmp_fm" / "logic"
    pkg.mkdir(parents=True)
    (tmp_path / "rimmp_fm" / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text("")
    (pkg / "m.py").write_text("def f():\n    from ..lang.parser import p\n    return p\n"
                              "from typing import TYPE_CHECKING\n"
                              "if TYPE_CHECKING:\n    from ..tmp import x\n")
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path / "rimmp_fm")
    assert imports_of(pkg / "m.py") == {"rimmp_fm.lang.parser"}
