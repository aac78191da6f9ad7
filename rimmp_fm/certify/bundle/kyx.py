"""KeYmaera X export: ``rimmp-check SPEC --kyx FILE`` and a reader of the archive.

The archive's text is derived by the trusted core (:mod:`rimmp_fm.check.brakingkyx`,
which the audit uses to regenerate a bundle's copy); :func:`parse_kyx` reads the
subset of the archive format written there (``data/kyx.lark``), for the tests and
for a reader of a bundle.
"""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path
from ...check.brakingkyx import archive, entry

GRAMMAR = Path(__file__).with_name("data") / "kyx.lark"


def write_kyx(spec, path: Path) -> None:
    """``rimmp-check SPEC --kyx FILE``: the archive of every instantiated robot."""
    from ...errors import RimmpError
    from ..braking.obligations import lemma_set
    text = archive(spec.name, lemma_set(spec)[0])
    if not text:
        raise RimmpError("--kyx: no controllable robot declares accel and delay, so there is "
                         "no passive-safety conjecture to write")
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as e:
        raise RimmpError(f"--kyx: cannot write {path}: {e.strerror}") from None


def parse_kyx(text: str):
    """The parse tree of a .kyx archive (lark raises on text outside the grammar)."""
    from lark import Lark
    return Lark(GRAMMAR.read_text(encoding="utf-8"), parser="earley").parse(text)


def definitions(tree) -> dict[str, dict[str, Fraction]]:
    """ArchiveEntry name -> its constant definitions, evaluated exactly."""
    out = {}
    for e in tree.find_data("entry"):
        name = str(e.children[0]).strip('"')
        vals = {}
        for d in e.find_data("decl"):
            if len(d.children) == 2:
                vals[str(d.children[0])] = _value(d.children[1])
        out[name] = vals
    return out


def _value(t) -> Fraction:
    from lark import Token
    if isinstance(t, Token):
        return Fraction(str(t))
    xs = [_value(c) for c in t.children]
    op = t.data
    if op == "number":
        return xs[0]
    if op == "neg":
        return -xs[0]
    if op == "add":
        return xs[0] + xs[1]
    if op == "sub":
        return xs[0] - xs[1]
    if op == "mul":
        return xs[0] * xs[1]
    if op == "div":
        return xs[0] / xs[1]
    raise ValueError(f"not a constant: {op}")


# entry and archive are the core's, re-exported for the CLI and the tests
__all__ = ["entry", "archive", "write_kyx", "parse_kyx", "definitions"]
