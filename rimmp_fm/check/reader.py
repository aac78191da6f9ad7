"""The strict reader of certificate-bundle files (DESIGN.md "Trust").

Every byte the audit looks at comes through here, and anything ambiguous or
oversized is refused before it is interpreted:

- files: plain files only (a symbolic link, device or FIFO anywhere in the
  bundle is refused), at most :data:`MAX_FILE_BYTES` each and
  :data:`MAX_BUNDLE_BYTES` together, hashed in chunks (never read whole);
- JSON: UTF-8, no duplicate keys (``object_pairs_hook``), no floats, no
  ``NaN``/``Infinity``, integers of at most :data:`MAX_DIGITS` digits;
- rationals (:func:`rational`): a JSON integer or a string ``"p/q"`` or a
  decimal ``"-1.25e3"`` with at most :data:`MAX_DIGITS` digits and an
  exponent of at most :data:`MAX_EXPONENT`, checked on the text *before* any
  arithmetic, so ``"1e1000000000"`` is refused at once.

Violations raise :class:`BundleFormatError` (file and reason): the bundle is
*malformed* (exit 2), which is different from a well-formed bundle whose
claims fail.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import stat
from fractions import Fraction
from pathlib import Path, PurePosixPath
from typing import Any, NoReturn

from ..errors import RimmpError

FORMAT = "rimmp-fm certificate bundle"
FORMAT_VERSION = 2
MANIFEST = "manifest.json"
UNSIGNED = ("timings.json",)   # the only file a bundle may hold unsigned (wall-clock times)

MAX_FILE_BYTES = 16 * 1024 * 1024
MAX_BUNDLE_BYTES = 64 * 1024 * 1024
MAX_FILES = 10_000
MAX_DIGITS = 1000   # the spec language's own cap on a number literal (lang.source)
MAX_EXPONENT = 400
_CHUNK = 1 << 16

_RATIONAL = re.compile(r"[+-]?(\d+)/(\d+)")
_DECIMAL = re.compile(r"[+-]?(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?")


class BundleFormatError(RimmpError):
    """A bundle file that cannot be read unambiguously (the bundle is malformed)."""

    def __init__(self, file: str, reason: str):
        super().__init__(f"{file}: {reason}")
        self.file, self.reason = file, reason


# ------------------------------------------------------------ numbers
class BadNumber(ValueError):
    """A number a bundle writes in a form this reader refuses (the bundle is malformed)."""


def rational(x: object, where: str = "value") -> Fraction:
    """The exact rational a bundle writes as a JSON integer or a capped string."""
    if isinstance(x, bool) or not isinstance(x, (int, str)):
        raise BadNumber(f"{where}: {x!r} is not an integer or a rational string")
    if isinstance(x, int):
        return Fraction(x)
    text = x.strip()
    m = _RATIONAL.fullmatch(text)
    if m:
        if len(m.group(1)) > MAX_DIGITS or len(m.group(2)) > MAX_DIGITS:
            raise BadNumber(f"{where}: {x[:40]!r} has more than {MAX_DIGITS} digits")
        if int(m.group(2)) == 0:
            raise BadNumber(f"{where}: {x!r} divides by zero")
        return Fraction(text)
    m = _DECIMAL.fullmatch(text)
    if not m or not (m.group(1) or m.group(2)):
        raise BadNumber(f"{where}: {x[:40]!r} is not a rational number")
    digits = len(m.group(1) or "") + len(m.group(2) or "")
    if digits > MAX_DIGITS:
        raise BadNumber(f"{where}: {x[:40]!r} has more than {MAX_DIGITS} digits")
    exp = m.group(3)
    if exp is not None and (len(exp.lstrip("+-")) > 4 or abs(int(exp)) > MAX_EXPONENT):
        raise BadNumber(f"{where}: the exponent of {x[:40]!r} exceeds {MAX_EXPONENT}")
    return Fraction(text)


# ------------------------------------------------------------ JSON
def _pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise ValueError(f"duplicate key {k!r}")
        out[k] = v
    return out


def _no_float(text: str) -> NoReturn:
    raise ValueError(f"the number {text[:40]} is not an integer (write rationals as \"p/q\")")


def _capped_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_DIGITS:
        raise ValueError(f"an integer with more than {MAX_DIGITS} digits")
    return int(text)


def _no_constant(text: str) -> NoReturn:
    raise ValueError(f"{text} is not a JSON number")


def loads(data: bytes, file: str) -> Any:
    """Strict JSON from bytes (BundleFormatError naming ``file``)."""
    try:
        text = data.decode("utf-8")
        return json.loads(text, object_pairs_hook=_pairs, parse_float=_no_float,
                          parse_int=_capped_int, parse_constant=_no_constant)
    except (UnicodeDecodeError, ValueError, RecursionError) as e:
        raise BundleFormatError(file, f"not strict JSON: {e}") from None


# ------------------------------------------------------------ files
def safe_name(name: object) -> bool:
    """A relative '/'-separated name that stays inside the bundle."""
    if not isinstance(name, str) or not name or "\\" in name or "\x00" in name:
        return False
    p = PurePosixPath(name)
    return not p.is_absolute() and ".." not in p.parts and "." not in p.parts \
        and p.as_posix() == name


def _regular(path: Path, file: str) -> os.stat_result:
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        raise BundleFormatError(file, "missing") from None
    except OSError as e:
        raise BundleFormatError(file, f"unreadable: {e.strerror}") from None
    if stat.S_ISLNK(st.st_mode):
        raise BundleFormatError(file, "a symbolic link: bundle files must be plain files")
    if not stat.S_ISREG(st.st_mode):
        raise BundleFormatError(file, "not a plain file")
    if st.st_size > MAX_FILE_BYTES:
        raise BundleFormatError(file, f"{st.st_size} bytes, more than the {MAX_FILE_BYTES} "
                                      "a bundle file may have")
    return st


def read_bytes(root: Path, name: str) -> bytes:
    """The bytes of bundle file ``name`` (a plain file within the size cap)."""
    path = Path(root) / name
    _regular(path, name)
    with open(path, "rb") as fh:
        data = fh.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise BundleFormatError(name, "grew beyond the size cap while being read")
    return data


def read_json(root: Path, name: str) -> Any:
    return loads(read_bytes(root, name), name)


def read_text(root: Path, name: str) -> str:
    try:
        return read_bytes(root, name).decode("utf-8")
    except UnicodeDecodeError as e:
        raise BundleFormatError(name, f"not UTF-8: {e}") from None


def read_reviewer_file(path: Path, cap: int) -> bytes:
    """The bytes of a file the reviewer names (``audit --spec FILE``), at most ``cap``
    (OSError if unreadable; a longer file is returned cut at ``cap + 1`` bytes, so it
    can only compare unequal)."""
    with open(path, "rb") as fh:
        return fh.read(cap + 1)


def spec_text(data: bytes) -> str | None:
    """Spec bytes as the spec loader reads them: UTF-8, a leading byte-order mark
    dropped, CRLF and CR line endings made LF (None if not UTF-8).  A bundle's copy
    and the reviewer's file are compared in this form, so a spec saved with CRLF or a
    BOM matches the normalised text its bundle stores."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return None
    return text.replace("\r\n", "\n").replace("\r", "\n")


def sha256_file(root: Path, name: str) -> str:
    """sha256 of bundle file ``name``, streamed in chunks."""
    path = Path(root) / name
    _regular(path, name)
    h = hashlib.sha256()
    total = 0
    with open(path, "rb") as fh:
        while chunk := fh.read(_CHUNK):
            total += len(chunk)
            if total > MAX_FILE_BYTES:
                raise BundleFormatError(name, "grew beyond the size cap while being hashed")
            h.update(chunk)
    return h.hexdigest()


def list_files(root: Path) -> list[str]:
    """Every file below ``root`` ('/'-separated, sorted), refusing symbolic links,
    special files and bundles beyond :data:`MAX_FILES` files or
    :data:`MAX_BUNDLE_BYTES` bytes."""
    root = Path(root)
    out: list[str] = []
    total = 0
    stack = [""]
    while stack:
        rel = stack.pop()
        with os.scandir(root / rel if rel else root) as it:
            for e in it:
                name = f"{rel}/{e.name}" if rel else e.name
                if e.is_symlink():
                    raise BundleFormatError(name, "a symbolic link: bundle files must be "
                                                  "plain files")
                if e.is_dir(follow_symlinks=False):
                    stack.append(name)
                elif e.is_file(follow_symlinks=False):
                    total += e.stat(follow_symlinks=False).st_size
                    out.append(name)
                else:
                    raise BundleFormatError(name, "not a plain file")
                if len(out) > MAX_FILES or total > MAX_BUNDLE_BYTES:
                    raise BundleFormatError(".", f"more than {MAX_FILES} files or "
                                                 f"{MAX_BUNDLE_BYTES} bytes")
    return sorted(out)


def read_manifest(root: Path) -> tuple[dict[str, Any], str]:
    """(manifest, its sha256) if it is a manifest this version reads; else
    BundleFormatError: unreadable, another format, or a ``format_version``
    other than :data:`FORMAT_VERSION` (never trusted on its own word)."""
    data = read_bytes(root, MANIFEST)
    digest = hashlib.sha256(data).hexdigest()
    m = loads(data, MANIFEST)
    if not isinstance(m, dict) or m.get("format") != FORMAT:
        raise BundleFormatError(MANIFEST, f"not a {FORMAT!r} manifest")
    version = m.get("format_version")
    if type(version) is not int or version != FORMAT_VERSION:
        raise BundleFormatError(MANIFEST, f"format_version {version!r}: this auditor reads "
                                          f"only format_version {FORMAT_VERSION}")
    files, claims = m.get("files"), m.get("claims")
    if not isinstance(files, dict) or not isinstance(claims, list) \
            or not all(isinstance(c, dict) for c in claims) or not isinstance(m.get("spec"), str):
        raise BundleFormatError(MANIFEST, "needs 'spec', a 'files' object and a 'claims' list")
    for name, h in files.items():
        if not safe_name(name):
            raise BundleFormatError(MANIFEST, f"file name {name!r} leaves the bundle")
        if not (isinstance(h, str) and re.fullmatch(r"[0-9a-f]{64}", h)):
            raise BundleFormatError(MANIFEST, f"the sha256 of {name} is not 64 hex digits")
    if m.get("unsigned", list(UNSIGNED)) != list(UNSIGNED):
        raise BundleFormatError(MANIFEST, f"'unsigned' must be {list(UNSIGNED)}: a bundle "
                                          "cannot exempt its own files from signing")
    return m, digest


__all__ = ["FORMAT", "FORMAT_VERSION", "MANIFEST", "UNSIGNED", "MAX_FILE_BYTES",
           "MAX_BUNDLE_BYTES", "MAX_DIGITS", "MAX_EXPONENT", "BundleFormatError", "BadNumber",
           "rational", "loads", "safe_name", "read_bytes", "read_json", "read_text",
           "read_reviewer_file", "spec_text",
           "sha256_file", "list_files", "read_manifest"]
