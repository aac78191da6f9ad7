"""Reading a spec: a path or the text itself, decoded as UTF-8 with positioned errors."""
from __future__ import annotations

import os
import re
import unicodedata
from pathlib import Path

from ..errors import SpecError


_TEXT_START = re.compile(r"\s*(spec\b|#|$)")


def looks_like_path(source: str) -> bool:
    """Whether the string ``source`` names a file rather than being spec text.

    An existing file always is.  Otherwise a one-line string is taken as a path
    unless it is blank or starts like a spec (``spec``, a comment): so
    ``load_spec("specs/missing.rimmp")`` reports "no such file", not a syntax
    error, and ``load_spec("")`` reports the empty spec.
    """
    if "\n" in source or len(source) >= 4096 or "\0" in source:
        return False
    try:
        if os.path.isfile(source):
            return True
    except (OSError, ValueError):
        return False
    return _TEXT_START.match(source) is None


def read_source(source: "str | bytes | os.PathLike[str]", file: str | None
                ) -> tuple[str, str | None]:
    """(text, file name) of a spec given as text, UTF-8 bytes or a path; SpecError if
    unreadable."""
    if isinstance(source, (bytes, bytearray)):
        return screen(decode(bytes(source), file), file), file
    if not isinstance(source, (str, os.PathLike)):
        raise TypeError(f"load_spec() takes spec text, bytes or a path, not "
                        f"{type(source).__name__}")
    if isinstance(source, str) and not looks_like_path(source):
        return screen(source, file), file
    name = file or os.fspath(source)
    try:
        data = Path(source).read_bytes()
    except FileNotFoundError:
        raise SpecError("no such file", file=name) from None
    except IsADirectoryError:
        raise SpecError("is a directory, not a spec file", file=name) from None
    except OSError as e:
        raise SpecError(f"cannot read the file: {e.strerror or e}", file=name) from None
    return screen(decode(data, name), name), name


def decode(data: bytes, name: str | None) -> str:
    """UTF-8 text (a leading byte-order mark is dropped); SpecError at the first bad byte."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        text = data.decode("utf-8-sig", errors="replace")
        start = data.rfind(b"\n", 0, e.start) + 1
        line = data.count(b"\n", 0, e.start) + 1
        bom = 3 if data.startswith(b"\xef\xbb\xbf") and line == 1 else 0
        col = len(data[start + bom:e.start].decode("utf-8", errors="replace")) + 1
        raise SpecError(f"the file is not UTF-8 text (byte 0x{data[e.start]:02x} cannot be "
                        "decoded); save it as UTF-8", line, col, file=name, text=text) from None


#: the longest number literal (digits); Python refuses int conversions past 4,300
MAX_DIGITS = 1000
_DIGITS = re.compile(r"[0-9]{%d,}" % (MAX_DIGITS + 1))


def screen(text: str, name: str | None) -> str:
    """``text`` with line endings made ``\\n``; SpecError at the first character the
    grammar cannot mean (outside comments): a non-ASCII digit or letter, or a number
    literal of more than :data:`MAX_DIGITS` digits.

    CR-only (old Mac) and CRLF line endings are read as LF, so positions and
    excerpts count lines as an editor does.
    """
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    if text.isascii() and not _DIGITS.search(text):
        return text
    for i, line in enumerate(text.split("\n"), 1):
        code = line.split("#", 1)[0]
        if not code.isascii():
            for col, ch in enumerate(code, 1):
                if not ch.isascii():
                    raise SpecError(_non_ascii(ch), i, col, file=name, text=text)
        m = _DIGITS.search(code)
        if m:
            n = len(m.group())
            raise SpecError(f"number literal too long ({n} digits; at most {MAX_DIGITS})",
                            i, m.start() + 1, file=name, text=text)
    return text


def _non_ascii(ch: str) -> str:
    what = unicodedata.name(ch, f"U+{ord(ch):04X}")
    if unicodedata.decimal(ch, None) is not None or unicodedata.category(ch) == "Nd":
        return (f"non-ASCII digit {ch!r} ({what}): numbers are written with the ASCII "
                "digits 0-9")
    if ch.isalpha():
        return (f"non-ASCII letter {ch!r} ({what}): names are ASCII (letters A-Z and a-z, "
                "digits, _)")
    return (f"unexpected character {ch!r} ({what}): a spec is ASCII outside comments")
