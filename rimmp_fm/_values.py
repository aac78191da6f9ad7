"""Value semantics for frozen dataclasses, written once (a leaf: imports nothing of rimmp-fm).

``@dataclass(frozen=True)`` writes six methods for each class and compiles each
one from source (``exec``) when the module is imported: about 0.4 ms a class
on a quiet machine, and the formula AST, the parse tree and the spec model are
58 classes on the path of every command that reads a spec.  Their classes are
declared ``@dataclass(frozen=True, eq=False, repr=False)`` on :class:`Value`,
which gives what the generated ``__eq__``, ``__hash__`` and ``__repr__`` would
give: equal iff of the same class with equal compared fields (``compare=True``,
in order), the same hash values and the same text, so only the ``__init__`` and
the two frozen-attribute guards are still compiled per class.
"""
from __future__ import annotations

from dataclasses import fields
from operator import attrgetter
from typing import Any, Callable

_Getter = Callable[[Any], tuple[Any, ...]]
#: per class: (the compared fields' getter, the hashed fields' getter, the repr'd names)
_PLANS: dict[type, tuple[_Getter, _Getter, tuple[str, ...]]] = {}


def _getter(names: tuple[str, ...]) -> _Getter:
    """``obj -> (obj.a, obj.b, …)``, always a tuple (as the generated methods build it)."""
    if len(names) >= 2:
        return attrgetter(*names)
    if names:
        name = names[0]
        return lambda obj: (getattr(obj, name),)
    return lambda obj: ()


def _plan(cls: type) -> tuple[_Getter, _Getter, tuple[str, ...]]:
    fs = fields(cls)
    plan = (_getter(tuple(f.name for f in fs if f.compare)),
            # dataclasses hash the fields whose ``hash`` is true, or by default compared
            _getter(tuple(f.name for f in fs if (f.compare if f.hash is None else f.hash))),
            tuple(f.name for f in fs if f.repr))
    _PLANS[cls] = plan
    return plan


class Value:
    """Base of the frozen dataclasses declared with ``eq=False, repr=False``."""

    __slots__ = ()

    def __eq__(self, other: object) -> bool:
        cls = self.__class__
        if other.__class__ is not cls:
            return NotImplemented
        key = (_PLANS.get(cls) or _plan(cls))[0]
        return key(self) == key(other)

    def __hash__(self) -> int:
        cls = self.__class__
        return hash((_PLANS.get(cls) or _plan(cls))[1](self))

    def __repr__(self) -> str:
        cls = self.__class__
        names = (_PLANS.get(cls) or _plan(cls))[2]
        return f"{cls.__qualname__}({', '.join(f'{n}={getattr(self, n)!r}' for n in names)})"


__all__ = ["Value"]
