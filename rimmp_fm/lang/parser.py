"""Parse spec files and formulas with the Lark grammar ``grammar/rimmp.lark``
(shipped as the data package ``rimmp_fm.grammar``).

:func:`parse_spec_text` gives the raw syntax tree (:mod:`.syntax`);
:func:`parse_formula_text` a formula of :mod:`rimmp_fm.logic.ast`.  Syntax
errors become :class:`~rimmp_fm.SpecError` at the offending token (or, at the
end of the input, at the bracket that is never closed) with a message naming
what the grammar accepts there.
"""
from __future__ import annotations

import functools
from typing import Iterable, Iterator, Literal, cast, overload

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, VisitError

from ..errors import SpecError
from ..logic import ast as A
from . import syntax as S
from .build_formula import Expr, as_formula, check_nesting
from .build_spec import SpecBuilder

_GRAMMAR = "rimmp.lark"   # package data of rimmp_fm.grammar


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    """The LALR parser of ``grammar/rimmp.lark``.

    Loaded as package data (``open_from_package``: an installation without
    the grammar fails here, loudly, instead of finding a copy elsewhere), with
    Lark's table cache in the user's cache directory (:mod:`.grammar_cache`:
    keyed by the grammar text and the versions, and left out where that
    directory is missing or not safe), which takes building the parser from
    about 0.1 s to 0.01 s.
    """
    import pkgutil

    import lark

    from .grammar_cache import cache_file
    text = pkgutil.get_data("rimmp_fm.grammar", _GRAMMAR)
    cache = cache_file(text, lark.__version__) if text is not None else None
    return Lark.open_from_package("rimmp_fm.grammar", _GRAMMAR, parser="lalr",
                                  start=["start", "formula"], propagate_positions=True,
                                  maybe_placeholders=False, cache=cache or False)


@functools.lru_cache(maxsize=1)
def reserved_words() -> frozenset[str]:
    """Every keyword and operator word of the grammar (``spec``, ``goal``, ``X``, ``U``, …)."""
    return frozenset(t.pattern.value for t in _parser().terminals
                     if t.pattern.type == "str" and t.pattern.value.isidentifier())


# --------------------------------------------------------------- errors
_SPECIAL = {"NAME": "a name", "NUMBER": "a number", "CMPOP": "a comparison",
            "$END": "end of input"}
_CLOSE = {"(": ")", "[": "]", "{": "}"}


def _describe(names: Iterable[str]) -> str:
    terms = {t.name: t for t in _parser().terminals}
    out: set[str] = set()
    for n in names:
        t = terms.get(n)
        if n in _SPECIAL:
            out.add(_SPECIAL[n])
        elif t is not None and t.pattern.type == "str":
            out.add(repr(t.pattern.value) if t.pattern.value != "'" else '"\'"')
        else:
            out.add(n.lower())
    # "a name", "a number" first, then punctuation, then keywords
    ordered = sorted(out, key=lambda s: (s[0] != "a" or s[1] != " ", s[1:2].isalpha(), s))
    return ", ".join(ordered[:10]) + (", …" if len(ordered) > 10 else "")


def _open_brackets(text: str) -> list[tuple[str, int, int]]:
    """The brackets of ``text`` left open, innermost last, as (char, line, column)."""
    stack: list[tuple[str, int, int]] = []
    line, col, comment = 1, 1, False
    for ch in text:
        if ch == "\n":
            line, col, comment = line + 1, 1, False
            continue
        if ch == "#":
            comment = True
        elif not comment:
            if ch in _CLOSE:
                stack.append((ch, line, col))
            elif ch in ")]}" and stack and _CLOSE[stack[-1][0]] == ch:
                stack.pop()
        col += 1
    return stack


def _accepts(e: UnexpectedInput, fallback: Iterable[str] | None) -> set[str]:
    """The terminals acceptable at the error (exact, by trying each), else ``fallback``."""
    ip = getattr(e, "interactive_parser", None)
    if ip is not None:
        try:
            return set(ip.accepts())
        except Exception:  # noqa: BLE001 - the exact set is a nicety; lark's own set will do
            pass
    return set(fallback or ())


def _syntax_error(e: UnexpectedInput, text: str) -> SpecError:
    if isinstance(e, UnexpectedCharacters):
        # lark declares pos_in_stream None on the base class; this one has the lexer's index
        where = cast(int, e.pos_in_stream)
        ch = text[where] if 0 <= where < len(text) else "?"
        return SpecError(f"unexpected character {ch!r}", e.line, e.column)
    tok = getattr(e, "token", None)
    expected = _accepts(e, getattr(e, "expected", ()))
    if isinstance(e, UnexpectedEOF) or tok is None or tok.type == "$END":
        want = f"; expected {_describe(expected)}" if expected else ""
        opened = _open_brackets(text)
        if opened:
            ch, line, col = opened[-1]
            return SpecError(f"'{ch}' is never closed: unexpected end of input{want}", line, col)
        if tok is not None and tok.end_line is not None:
            return SpecError(f"unexpected end of input{want}", tok.end_line, tok.end_column)
        return SpecError(f"unexpected end of input{want}", 1, 1)
    msg = f"unexpected '{tok.value}'"
    if tok.value in reserved_words() and "NAME" in expected:
        msg = f"'{tok.value}' is a reserved word and cannot be used as a name"
    elif expected:
        msg += f"; expected {_describe(expected)}"
        opened = _open_brackets(text[:tok.start_pos])
        if "RBRACE" in expected and opened and opened[-1][0] == "{" \
                and tok.value in reserved_words():
            _, line, col = opened[-1]
            msg += f" (is a '}}' missing? the '{{' at line {line}, column {col} is not closed)"
    return SpecError(msg, tok.line, tok.column)


def _check_reserved(tree: Tree[Token]) -> None:
    """A name must not be a keyword (the contextual lexer lets ``region X`` through)."""
    words = reserved_words()
    bad: list[Token] = []
    stack = [tree]
    while stack:  # iteratively: lark's scan_values recurses
        for c in stack.pop().children:
            if isinstance(c, Token):
                if c.type == "NAME" and c.value in words:
                    bad.append(c)
            else:
                stack.append(c)
    if bad:
        t = min(bad, key=lambda t: (t.line, t.column))
        raise SpecError(f"'{t.value}' is a reserved word and cannot be used as a name",
                        t.line, t.column)


@overload
def _parse(text: str, start: Literal["start"]) -> S.RawSpec: ...
@overload
def _parse(text: str, start: Literal["formula"]) -> Expr: ...
def _parse(text: str, start: str) -> S.RawSpec | Expr:
    try:
        tree = _parser().parse(text, start=start)
    except UnexpectedInput as e:
        raise _syntax_error(e, text) from None
    _check_reserved(tree)
    try:
        return SpecBuilder().transform(tree)
    except VisitError as e:
        if isinstance(e.orig_exc, SpecError):
            raise e.orig_exc from None
        raise


def spec_formulas(raw: S.RawSpec) -> Iterator[A.Formula]:
    """Every formula written in a spec."""
    for item in raw.items:
        if isinstance(item, S.RawTask):
            for a in item.actions:
                yield from (f for f in (a.pre, a.eff) if f is not None)
        elif isinstance(item, (S.RawProblem, S.RawMission)):
            yield from (c.formula for c in item.clauses if c.formula is not None)
            for b in getattr(item, "blocks", ()):
                for c in b.commands:
                    yield c.guard
                    yield c.effect


def parse_spec_text(text: str, file: str | None = None) -> S.RawSpec:
    """The raw syntax tree of a spec file (raises SpecError on a syntax error)."""
    try:
        raw = _parse(text, "start")
        for f in spec_formulas(raw):
            check_nesting(f)
        return raw
    except SpecError as e:
        raise e.located(file, text)


def parse_formula_text(text: str, file: str | None = None) -> A.Formula:
    """A formula AST (not yet type checked); raises SpecError on syntax errors."""
    try:
        f = as_formula(_parse(text, "formula"))
        check_nesting(f)
        return f
    except SpecError as e:
        raise e.located(file, text)


__all__ = ["parse_spec_text", "parse_formula_text", "reserved_words", "spec_formulas"]
