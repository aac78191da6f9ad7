"""Where Lark keeps the built parser of the spec grammar between runs.

Building the LALR tables of ``grammar/rimmp.lark`` takes about a tenth of a
second; Lark can pickle the built parser and load it on the next run
(``Lark(..., cache=PATH)``), checking on load that the file was made from the
same grammar text, options, Lark version and Python version.  The file is
unpickled, so it must not live where another user could plant one (Lark's own
default, ``cache=True``, is a fixed name in the shared temporary directory):
it goes to the user's cache directory (``$XDG_CACHE_HOME/rimmp-fm``, else
``~/.cache/rimmp-fm``), which is used only if it is a directory owned by this
user that no one else can write to.  Otherwise, or when the directory cannot
be made, there is no cache and the parser is built each run (slower, never
wrong).  The file name carries a digest of the grammar text and the versions,
so an edited grammar or an upgraded Lark gets a file of its own instead of
rewriting the old one on every run.
"""
from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path


def cache_dir() -> Path | None:
    """The user's own cache directory for rimmp-fm, made if missing; None when
    there is none that is safe to load a pickle from."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    try:
        root = Path(base) if os.path.isabs(base) else Path.home() / ".cache"
        d = root / "rimmp-fm"
        d.mkdir(mode=0o700, parents=True, exist_ok=True)
        st = d.stat()
    except (OSError, RuntimeError):   # no home directory, a read-only one, …
        return None
    getuid = getattr(os, "getuid", None)
    if getuid is not None and st.st_uid != getuid():
        return None
    if st.st_mode & 0o022:   # writable by the group or by others: a planted file would run
        return None
    return d


def cache_file(grammar: bytes, lark_version: str) -> str | None:
    """The cache file for ``grammar`` under ``lark_version`` (None: no cache)."""
    d = cache_dir()
    if d is None:
        return None
    python = "%d.%d" % sys.version_info[:2]
    key = hashlib.sha256(b"\0".join([grammar, lark_version.encode(), python.encode()]))
    return str(d / f"grammar-{key.hexdigest()[:24]}.lark-cache")


__all__ = ["cache_dir", "cache_file"]
