"""One way to turn what a caller passes as ``spec`` into a :class:`Spec`, and its caches.

``plan``, ``synthesize``, ``simulate`` and ``certify`` take a spec as a
:class:`~rimmp_fm.lang.model.Spec`, a path, or spec text (``synthesize`` also
a bare :class:`~rimmp_fm.lang.model.Mission`).  :func:`as_spec` is the one
function that coerces it.  What is cached — loaded specs, and what later
stages derive from a spec (the task encoding of ITMP) — belongs to a
:class:`Session`, an object the caller may create and pass, rather than to
module globals, so that two callers (or two tests) never share a cache by
accident (as pySMT's global ``Environment`` makes them do).
Without one, calls share :func:`default_session`.
"""
from __future__ import annotations

import os
from collections import OrderedDict
from pathlib import Path
from typing import Any, Callable, Hashable, TypeVar

from .model import Mission, Spec

T = TypeVar("T")


class Session:
    """The caches of one user of the library: loaded specs and data derived from them.

    Both are bounded (least recently used first out).  Loaded specs are keyed
    by path, modification time and size (so an edited file is read again), or
    by their text; derived data by the identity of the spec object and a key.
    """

    def __init__(self, max_specs: int = 8, max_derived: int = 8) -> None:
        self.max_specs, self.max_derived = max_specs, max_derived
        self._specs: OrderedDict[tuple[Any, ...], Spec] = OrderedDict()
        # id(spec) -> (spec, {key: value}); the spec is kept so that its id stays its own
        self._derived: OrderedDict[int, tuple[Spec, dict[Hashable, Any]]] = OrderedDict()

    def spec(self, spec: Spec | Mission | str | os.PathLike[str]) -> Spec:
        """``spec`` as a :class:`Spec`: a Spec as is, a bare Mission wrapped in an
        otherwise empty spec, a path or spec text loaded (and cached)."""
        if isinstance(spec, Spec):
            return spec
        if isinstance(spec, Mission):
            return Spec.of_mission(spec)
        if not isinstance(spec, (str, os.PathLike)):
            raise TypeError(f"expected a Spec, a path or spec text, not {type(spec).__name__}")
        from .load import load_spec
        try:
            st = os.stat(spec) if "\n" not in str(spec) else None
        except (OSError, ValueError):
            st = None
        key = (str(spec), st.st_mtime_ns, st.st_size) if st else ("text", str(spec))
        if key in self._specs:
            self._specs.move_to_end(key)
            return self._specs[key]
        loaded = load_spec(Path(spec) if st else spec)
        self._specs[key] = loaded
        while len(self._specs) > self.max_specs:
            self._specs.popitem(last=False)
        return loaded

    def derived(self, spec: Spec, key: Hashable, build: Callable[[], T]) -> T:
        """``build()``, computed once per (spec object, ``key``) while the spec is cached."""
        entry = self._derived.get(id(spec))
        if entry is None or entry[0] is not spec:
            entry = (spec, {})
            self._derived[id(spec)] = entry
            while len(self._derived) > self.max_derived:
                self._derived.popitem(last=False)
        else:
            self._derived.move_to_end(id(spec))
        values = entry[1]
        if key not in values:
            values[key] = build()
        return values[key]  # type: ignore[no-any-return]

    def clear(self) -> None:
        self._specs.clear()
        self._derived.clear()


_DEFAULT = Session()


def default_session() -> Session:
    """The session of callers that pass none."""
    return _DEFAULT


def as_spec(spec: Spec | Mission | str | os.PathLike[str], session: Session | None = None) -> Spec:
    """The one spec coercion of the API (see the module docstring)."""
    return (session or _DEFAULT).spec(spec)


__all__ = ["Session", "as_spec", "default_session"]
