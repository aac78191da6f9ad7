"""The trusted core imports no encoder, ITMP, arena, game or solver module:
statically (the ast import graph of rimmp_fm/check/, lazy imports included)
and at run time (a fresh interpreter that imports the core and audits the
committed bundles without solvers)."""
from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PKG = ROOT / "rimmp_fm"
CORE = PKG / "check"

FORBIDDEN = ("rimmp_fm.logic.encode", "rimmp_fm.logic.bmc", "rimmp_fm.logic.groups",
             "rimmp_fm.logic.intern", "rimmp_fm.solvers", "rimmp_fm.tmp.itmp",
             "rimmp_fm.tmp.formulas", "rimmp_fm.mission", "rimmp_fm.certify", "pysmt", "z3",
             "cvc5")
# what the core may import directly (PLAN: errors, status, version, lang, logic.ast /
# types / semantics, geometry, and itself)
ALLOWED = ("rimmp_fm.errors", "rimmp_fm.status", "rimmp_fm._version", "rimmp_fm.lang",
           "rimmp_fm.logic.ast", "rimmp_fm.logic.types", "rimmp_fm.logic.semantics",
           "rimmp_fm.geometry", "rimmp_fm.check", "rimmp_fm")


def _forbidden(name: str) -> bool:
    return any(name == f or name.startswith(f + ".") for f in FORBIDDEN)


def _module_of(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, at any depth of the file (lazy imports count)."""
    mod = _module_of(path)
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            out.add(target)
            # ``from . import x`` / ``from .pkg import mod`` may name submodules
            out |= {f"{target}.{a.name}" for a in node.names
                    if _source(f"{target}.{a.name}") is not None}
    return out


def _source(module: str) -> Path | None:
    if not module.startswith("rimmp_fm"):
        return None
    p = ROOT.joinpath(*module.split("."))
    if (p / "__init__.py").is_file():
        return p / "__init__.py"
    if p.with_suffix(".py").is_file():
        return p.with_suffix(".py")
    return None


def _closure(start: list[Path]) -> dict[str, str]:
    """module -> the module that first imported it, over rimmp_fm's own files
    (a module's parent packages are imported too)."""
    seen: dict[str, str] = {}
    todo = [(_module_of(p), "(start)") for p in start]
    while todo:
        mod, via = todo.pop()
        if mod in seen:
            continue
        seen[mod] = via
        parts = mod.split(".")
        for i in range(1, len(parts)):
            todo.append((".".join(parts[:i]), mod))
        src = _source(mod)
        if src is not None:
            todo += [(m, mod) for m in _imports(src)]
    return seen


def test_the_core_imports_only_what_it_may_directly():
    for path in sorted(CORE.glob("*.py")):
        for mod in _imports(path):
            if mod.startswith("rimmp_fm"):
                assert any(mod == a or mod.startswith(a + ".") for a in ALLOWED), \
                    f"{path.name} imports {mod}"


def test_the_static_import_closure_of_the_core_has_no_encoder_solver_or_game():
    closure = _closure(sorted(CORE.glob("*.py")))
    bad = {m: via for m, via in closure.items() if _forbidden(m)}
    assert not bad, f"reached from the trusted core: {bad}"
    # and the closure is not vacuous: it does reach the loader and the semantics
    assert "rimmp_fm.lang.load" in closure and "rimmp_fm.logic.semantics" in closure


def test_the_closure_walker_sees_a_lazy_import(tmp_path):
    """The static test can fail: the walker finds an import inside a function."""
    src = tmp_path / "m.py"
    src.write_text("def f():\n    from rimmp_fm.logic import encode\n    import z3\n")
    found = _imports_of_text(src)
    assert "z3" in found and "rimmp_fm.logic.encode" in found


def _imports_of_text(path: Path) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            out |= {f"{node.module}.{a.name}" for a in node.names} | {node.module}
    return out


_PROBE = r"""
import json, sys
from pathlib import Path
import rimmp_fm.check.plan, rimmp_fm.check.strategy, rimmp_fm.check.reader
import rimmp_fm.check.decode, rimmp_fm.check.lemmatext, rimmp_fm.check.spot_text
from rimmp_fm.certify.auditing.auditor import audit
after_import = sorted(sys.modules)
results = {}
for name in sys.argv[1:]:
    res = audit(Path(name), use_solvers=False)
    results[name] = res.status
print(json.dumps({"import": after_import, "audit": sorted(sys.modules), "results": results}))
"""


def test_a_fresh_interpreter_importing_the_core_and_auditing_loads_no_encoder():
    bundles = sorted(str(p) for p in (ROOT / "certificates").iterdir()
                     if (p / "manifest.json").is_file())
    assert len(bundles) >= 4
    out = subprocess.run([sys.executable, "-c", _PROBE, *bundles], capture_output=True,
                         text=True, cwd=ROOT, timeout=600)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data["results"].values()) == {"passed"}, data["results"]
    for phase in ("import", "audit"):
        bad = [m for m in data[phase] if _forbidden(m) and not m.startswith("rimmp_fm.certify")]
        assert not bad, f"loaded after {phase}: {bad}"
    assert "rimmp_fm.check.plan" in data["import"]
