"""``rimmp_fm._values.Value``: the frozen dataclasses declared on it compare, hash and
print exactly as ``@dataclass(frozen=True)`` would make them.

Each class is checked against its twin: a class with the same fields (names,
defaults, ``compare``/``hash``/``repr`` flags) made by ``dataclass(frozen=True)``
itself, on instances that differ in one field at a time."""
from __future__ import annotations

import dataclasses
import inspect
from dataclasses import MISSING, FrozenInstanceError, dataclass, field, fields

import pytest

from rimmp_fm._values import Value
from rimmp_fm.lang import model, syntax
from rimmp_fm.logic import ast, types

CLASSES = sorted((c for m in (ast, types, syntax, model) for c in vars(m).values()
                  if inspect.isclass(c) and issubclass(c, Value) and dataclasses.is_dataclass(c)
                  and c.__module__ == m.__name__), key=lambda c: (c.__module__, c.__name__))


def _twin(cls: type) -> type:
    ns: dict = {"__annotations__": {}, "__module__": cls.__module__, "__qualname__": cls.__qualname__}
    for f in fields(cls):
        ns["__annotations__"][f.name] = f.type
        kw = {"compare": f.compare, "hash": f.hash, "repr": f.repr}
        if f.default is not MISSING:
            kw["default"] = f.default
        elif f.default_factory is not MISSING:
            kw["default_factory"] = f.default_factory
        ns[f.name] = field(**kw)
    return dataclass(frozen=True)(type(cls.__name__, (), ns))


def _args(cls: type, changed: str | None = None) -> dict:
    """A hashable value for every field, a different one for ``changed``."""
    return {f.name: (f.name, 2 if f.name == changed else 1) for f in fields(cls)}


def test_the_formula_ast_the_parse_tree_and_the_model_are_values():
    assert len(CLASSES) >= 59
    assert {ast.Add, ast.Quant, types.EnumType, syntax.RawSpec, model.Spec, model.Mission} <= set(CLASSES)


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_a_value_compares_hashes_and_prints_as_its_dataclass_twin(cls):
    twin = _twin(cls)
    a, ta = cls(**_args(cls)), twin(**_args(cls))
    assert repr(a) == repr(ta)
    assert hash(a) == hash(ta)
    assert a == cls(**_args(cls)) and not (a != cls(**_args(cls)))
    for f in fields(cls):
        b, tb = cls(**_args(cls, f.name)), twin(**_args(cls, f.name))
        assert (a == b) == (ta == tb), f.name
        assert (a != b) == (ta != tb), f.name
        assert (hash(a) == hash(b)) == (hash(ta) == hash(tb)), f.name
        assert repr(b) == repr(tb)


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_a_value_is_frozen_and_unequal_to_another_class(cls):
    a = cls(**_args(cls))
    name = fields(cls)[0].name if fields(cls) else "x"
    with pytest.raises(FrozenInstanceError):
        setattr(a, name, 0)
    with pytest.raises(FrozenInstanceError):
        delattr(a, name)
    assert a != _twin(cls)(**_args(cls))
    assert a != object() and a.__eq__(object()) is NotImplemented


def test_equal_formulas_are_one_dictionary_key_whatever_their_positions():
    from rimmp_fm.errors import SourcePos
    x = ast.Add(ast.Var("x", 1), ast.Num(1), pos=SourcePos(1, 2))
    y = ast.Add(ast.Var("x", 1), ast.Num(1), pos=SourcePos(3, 4))
    assert x == y and len({x: 0, y: 1}) == 1
    assert x != ast.Sub(ast.Var("x", 1), ast.Num(1))
    assert repr(x) == "Add(left=Var(name='x', primes=1, index=None), right=Num(value=1))"
    assert dataclasses.replace(x, right=ast.Num(2)) == ast.Add(ast.Var("x", 1), ast.Num(2))
