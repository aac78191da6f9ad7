"""PEP 562 lazy names for a package's ``__init__`` (a leaf: imports nothing of rimmp-fm).

``__getattr__ = lazy_names(__name__, {"plan": ".itmp", ...}, globals())`` makes
``package.plan`` import ``package.itmp`` on first use, so importing one layer
does not drag in what it re-exports.
"""
from __future__ import annotations

from importlib import import_module
from typing import Any, Callable, Mapping


def lazy_names(package: str, table: Mapping[str, str],
               namespace: dict[str, Any]) -> Callable[[str], Any]:
    """A module ``__getattr__``: ``table`` maps a public name to the module (relative
    to ``package``) that defines it; a loaded name is cached in ``namespace``."""
    def __getattr__(name: str) -> Any:
        module = table.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(import_module(module, package), name)
        namespace[name] = value          # later look-ups skip __getattr__
        return value
    return __getattr__


__all__ = ["lazy_names"]
