"""Variable types of LTL_K formulas and task languages (frozen values: :mod:`rimmp_fm._values`)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Union

from .._values import Value


@dataclass(frozen=True, eq=False, repr=False)
class BoolType(Value):
    """The booleans."""

    def __str__(self) -> str:
        return "bool"


@dataclass(frozen=True, eq=False, repr=False)
class IntType(Value):
    """An integer, optionally bounded (``lo..hi``, both inclusive)."""

    lo: int | None = None
    hi: int | None = None

    def __str__(self) -> str:
        if self.lo is None and self.hi is None:
            return "int"
        return f"{'' if self.lo is None else self.lo}..{'' if self.hi is None else self.hi}"


@dataclass(frozen=True, eq=False, repr=False)
class RealType(Value):
    """The reals (exact rationals in every check)."""

    def __str__(self) -> str:
        return "real"


@dataclass(frozen=True, eq=False, repr=False)
class EnumType(Value):
    """An enumeration over the elements of a declared set (in declaration order)."""

    set_name: str
    values: tuple[str, ...]

    def __str__(self) -> str:
        return self.set_name or "{" + ", ".join(self.values) + "}"

    def index(self, value: str) -> int:
        return self.values.index(value)


Type = Union[BoolType, IntType, RealType, EnumType]
BOOL, INT, REAL = BoolType(), IntType(), RealType()

_BY_NAME: dict[str, Type] = {"bool": BOOL, "int": INT, "real": REAL}


def as_type(t: "Type | str") -> Type:
    """Accept a type object or one of the names ``bool``, ``int``, ``real``."""
    if isinstance(t, str):
        try:
            return _BY_NAME[t]
        except KeyError:
            raise ValueError(f"unknown type name {t!r} (expected bool, int or real)") from None
    return t


def as_types(types: "Mapping[str, Type | str] | None") -> dict[str, Type]:
    return {k: as_type(v) for k, v in (types or {}).items()}


def domain_size(t: Type) -> int | None:
    """Number of values of a finite type, None for int without bounds and real."""
    if isinstance(t, BoolType):
        return 2
    if isinstance(t, EnumType):
        return len(t.values)
    if isinstance(t, IntType) and t.lo is not None and t.hi is not None:
        return t.hi - t.lo + 1
    return None
