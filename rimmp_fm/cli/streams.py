"""Standard output that never turns a reader's choice into an error.

- A broken pipe (``rimmp-check plan Z | head -1``): the rest of the output is
  dropped quietly and the command still ends with its real exit status.
- A stream that cannot encode the output (``PYTHONIOENCODING=ascii``, a C
  locale): the text is transliterated (``≤`` -> ``<=``, ``⟨`` -> ``<``, …) instead
  of raising ``UnicodeEncodeError``.
- A write error on standard output (``> /dev/full``): one message naming it,
  exit 2.
"""
from __future__ import annotations

import codecs
import errno
import io
import os
import sys

from ..status import ExitCode

ASCII = {"≤": "<=", "≥": ">=", "≠": "!=", "≈": "~", "⟨": "<", "⟩": ">", "—": "-", "–": "-",
         "−": "-", "ξ": "xi", "∞": "inf", "→": "->", "↔": "<->", "…": "...", "×": "x",
         "∧": "&", "∨": "|", "¬": "!", "‖": "||", "²": "^2", "·": "*", "ε": "eps", "δ": "delta"}


def _translit(err: UnicodeError):
    if not isinstance(err, UnicodeEncodeError):
        raise err
    bad = err.object[err.start:err.end]
    return "".join(ASCII.get(c, "?") for c in bad), err.end


codecs.register_error("rimmp-ascii", _translit)


def _can_encode(stream, sample: str = "≤⟨ξ") -> bool:
    enc = getattr(stream, "encoding", None) or "utf-8"
    try:
        sample.encode(enc)
        return True
    except (UnicodeEncodeError, LookupError):
        return False


class SafeOut(io.TextIOBase):
    """A text stream over ``inner`` that survives a closed pipe and narrow encodings."""

    def __init__(self, inner):
        self.inner = inner
        self.broken = False
        self.failed: OSError | None = None
        self.narrow = not _can_encode(inner)

    # what rich and print look at
    @property
    def encoding(self):
        return getattr(self.inner, "encoding", "utf-8")

    @property
    def errors(self):
        return getattr(self.inner, "errors", "strict")

    def isatty(self) -> bool:
        try:
            return self.inner.isatty()
        except (OSError, ValueError):
            return False

    def fileno(self) -> int:
        return self.inner.fileno()

    def writable(self) -> bool:
        return True

    def write(self, s: str) -> int:
        if self.broken or self.failed is not None:
            return len(s)
        if self.narrow:
            s = s.encode(self.encoding, "rimmp-ascii").decode(self.encoding)
        try:
            self.inner.write(s)
        except BrokenPipeError:
            self._drop()
        except OSError as e:
            self.failed = e
        return len(s)

    def flush(self) -> None:
        if self.broken or self.failed is not None:
            return
        try:
            self.inner.flush()
        except BrokenPipeError:
            self._drop()
        except OSError as e:
            self.failed = e

    def _drop(self) -> None:
        """The reader left: send what is still buffered (and everything after) nowhere."""
        self.broken = True
        try:
            fd = self.inner.fileno()
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, fd)
            os.close(null)
        except (OSError, ValueError, io.UnsupportedOperation):
            pass


class Streams:
    """Wrap ``sys.stdout`` (and make ``sys.stderr`` transliterate) for one command."""

    def __enter__(self) -> "Streams":
        self._stdout, self._stderr = sys.stdout, sys.stderr
        self.out = SafeOut(sys.stdout)
        sys.stdout = self.out
        if not _can_encode(sys.stderr) and hasattr(sys.stderr, "reconfigure"):
            try:
                sys.stderr.reconfigure(errors="rimmp-ascii")
            except (ValueError, io.UnsupportedOperation):
                pass
        return self

    def finish(self, code) -> int:
        """The exit status, after flushing standard output (a write error is exit 2)."""
        self.out.flush()
        if self.out.failed is not None:
            e = self.out.failed
            why = "no space left on the device" if e.errno == errno.ENOSPC else (e.strerror or e)
            print(f"rimmp-check: error: cannot write to standard output: {why}",
                  file=sys.stderr)
            self._drop_buffered()
            return int(ExitCode.USAGE)
        return int(code)

    def _drop_buffered(self) -> None:
        """Point fd 1 at /dev/null so Python's flush at exit does not fail again."""
        try:
            fd = self._stdout.fileno()
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, fd)
            os.close(null)
        except (OSError, ValueError, io.UnsupportedOperation):
            pass

    def __exit__(self, *exc):
        sys.stdout, sys.stderr = self._stdout, self._stderr
        return None


__all__ = ["Streams", "SafeOut"]
