"""Atomic output: a failed, refused or interrupted run never touches what is there.

Every file a command writes is first written to a temporary sibling
(``.NAME.tmp-XXXX`` in the same directory, so the final rename stays on one
file system) and renamed into place only when it is complete.  A bundle
directory is built the same way and swapped in with two renames (old ->
``.NAME.old-XXXX``, new -> NAME), then the old one is deleted; the swap runs
with SIGINT and SIGTERM blocked.  Concurrent runs into one ``--out`` are
refused: the first holds an ``fcntl`` lock on ``.NAME.lock`` beside it.

Output paths are validated before any work (:func:`check_output_file`,
:func:`check_bundle_dir`): the directory must exist and accept a new file
(probed by creating one, which also catches read-only file systems when
running as root).  Every failure is a :class:`~rimmp_fm.errors.RimmpError`
that names the path (exit 2).
"""
from __future__ import annotations

import contextlib
import errno
import os
import shutil
import signal
import tempfile
from pathlib import Path
from typing import Iterator

from ..errors import RimmpError
from .interrupt import add_cleanup

MANIFEST = "manifest.json"

#: OSErrors that are the environment's or the user's doing, not a bug: exit 2
USER_ERRNOS = {errno.ENOSPC, errno.EROFS, errno.EACCES, errno.EPERM, errno.ENOENT,
               errno.EISDIR, errno.ENOTDIR, errno.EDQUOT, errno.EEXIST, errno.ENOTEMPTY,
               errno.EIO, errno.EFBIG, errno.ENAMETOOLONG, errno.EMFILE, errno.ENFILE,
               errno.EXDEV, errno.ELOOP, errno.EBUSY}


def io_error(path, e: OSError, doing: str = "cannot write") -> RimmpError:
    """A user-facing error for an OSError on ``path`` (exit 2)."""
    why = e.strerror or str(e)
    if e.errno == errno.ENOSPC:
        why = "no space left on the device"
    elif e.errno == errno.EROFS:
        why = "read-only file system"
    return RimmpError(f"{doing} {path}: {why}")


def _probe(directory: Path, shown) -> None:
    """Create and remove a file in ``directory`` (EACCES, EROFS, ENOENT -> RimmpError)."""
    try:
        fd, name = tempfile.mkstemp(prefix=".rimmp-probe-", dir=directory)
    except OSError as e:
        raise io_error(shown, e) from None
    os.close(fd)
    os.unlink(name)


def check_output_file(path: str, suffixes: tuple[str, ...] = ()) -> Path:
    """``path`` can be written as a file (its directory exists and is writable; not a dir)."""
    p = Path(path)
    if suffixes and p.suffix.lower() not in suffixes:
        raise RimmpError(f"{path}: unknown file type {p.suffix or '(none)'!r}; "
                         f"expected {', '.join(suffixes)}")
    if p.is_dir():
        raise RimmpError(f"{path} is a directory; give a file name")
    parent = p.parent
    if not parent.is_dir():
        raise RimmpError(f"cannot write {path}: the directory {parent} does not exist")
    if p.exists() and not p.is_file():
        raise RimmpError(f"cannot write {path}: it exists and is not a regular file")
    _probe(parent, path)
    return p


@contextlib.contextmanager
def _replacing(tmp, path) -> Iterator[None]:
    """Run the body, then rename ``tmp`` onto ``path``; on any failure ``tmp`` is
    removed (also at an interrupt's cleanup) and an OSError names ``path``."""
    remove = add_cleanup(lambda: _unlink(tmp))
    try:
        yield
        os.replace(tmp, Path(path))
    except OSError as e:
        _unlink(tmp)
        raise io_error(path, e) from None
    except BaseException:
        _unlink(tmp)
        raise
    finally:
        remove()


@contextlib.contextmanager
def atomic_file(path, mode: str = "w", **kw) -> Iterator:
    """Open a temporary sibling of ``path``; on success it is renamed to ``path``."""
    p = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.tmp-", dir=p.parent)
    except OSError as e:
        raise io_error(path, e) from None
    with _replacing(tmp, path):
        with os.fdopen(fd, mode, **kw) as fh:
            yield fh
        os.chmod(tmp, 0o644)


def write_text(path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_file(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)


def made_dir_mode(path) -> None:
    """Give a ``mkdtemp`` directory (mode 0700) the mode ``mkdir`` would give it under
    the umask, so a bundle can be served or shared as it is."""
    mask = os.umask(0)
    os.umask(mask)
    os.chmod(path, 0o777 & ~mask)


@contextlib.contextmanager
def atomic_path(path, suffix: str = "") -> Iterator[Path]:
    """A temporary sibling path for writers that take a file name (matplotlib)."""
    p = Path(path)
    tmp = p.with_name(f".{p.stem}.tmp-{os.getpid()}{suffix or p.suffix}")
    with _replacing(tmp, path):
        yield tmp


def _unlink(name) -> None:
    try:
        os.unlink(name)
    except OSError:
        pass


def _rmtree(path) -> None:
    shutil.rmtree(path, ignore_errors=True)


def check_bundle_dir(path, create_parent: bool = False) -> Path:
    """``path`` may receive a bundle: missing, empty, or holding a previous bundle.

    Its parent directory must exist, as for every output (README "Options shared by
    the commands"); only the default ``out/SPEC_NAME`` creates its ``out/``
    (``create_parent``).  A file, or a directory with other content, is refused
    (never replace what rimmp-check did not write)."""
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise RimmpError(f"{out} exists and is not a directory")
    if out.is_dir():
        try:
            entries = [e.name for e in os.scandir(out)]
        except OSError as e:
            raise io_error(out, e, "cannot read") from None
        if entries and MANIFEST not in entries:
            raise RimmpError(f"{out} is not empty and holds no certificate bundle "
                             f"({MANIFEST}): refusing to overwrite it")
    if create_parent:
        try:
            out.parent.mkdir(exist_ok=True)
        except OSError as e:
            raise io_error(out.parent, e, "cannot create") from None
    elif not out.parent.is_dir():
        raise RimmpError(f"cannot write the bundle {out}: the directory {out.parent} does not "
                         "exist")
    _probe(out.parent, out)
    return out


class BundleWriter:
    """Build a bundle in ``.NAME.tmp-XXXX`` beside ``out``; :meth:`commit` swaps it in.

    Use as a context manager: leaving it without :meth:`commit` (an error, an
    interrupt) deletes the temporary directory and leaves ``out`` as it was."""

    def __init__(self, out, create_parent: bool = False):
        self.out = check_bundle_dir(out, create_parent)
        self.tmp: Path | None = None
        self.committed = False      # the new bundle is in place (an interrupt now changes nothing)
        self._lock_fd: int | None = None
        self._remove_cleanup = None

    def __enter__(self) -> "BundleWriter":
        self._lock()
        try:
            self.tmp = Path(tempfile.mkdtemp(prefix=f".{self.out.name}.tmp-",
                                             dir=self.out.parent))
            made_dir_mode(self.tmp)
        except OSError as e:
            self._unlock()
            raise io_error(self.out, e) from None
        tmp = self.tmp
        self._remove_cleanup = add_cleanup(lambda: _rmtree(tmp))
        return self

    def _lock(self) -> None:
        import fcntl
        lock = self.out.parent / f".{self.out.name}.lock"
        for _ in range(10):
            try:
                fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as e:
                raise io_error(lock, e) from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                raise RimmpError(f"{self.out} is being written by another rimmp-check run "
                                 f"(lock {lock}); wait for it to finish") from None
            try:
                same = os.fstat(fd).st_ino == os.stat(lock).st_ino
            except OSError:
                same = False
            if same:  # not a lock file its previous holder has just removed
                self._lock_fd, self._lock_path = fd, lock
                return
            os.close(fd)
        raise RimmpError(f"cannot lock {lock}")

    def _unlock(self) -> None:
        if self._lock_fd is not None:
            _unlink(self._lock_path)  # still holding it: a waiter re-checks and retries
            os.close(self._lock_fd)
            self._lock_fd = None

    def commit(self) -> Path:
        """Swap the finished bundle into place (signals blocked during the two renames)."""
        assert self.tmp is not None
        out, tmp = self.out, self.tmp
        if out.is_dir() and not any(out.iterdir()):
            out.rmdir()
        old = None
        blocked = {signal.SIGINT, signal.SIGTERM}
        prev = signal.pthread_sigmask(signal.SIG_BLOCK, blocked)
        try:
            try:
                if out.exists():
                    old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
                    os.rename(out, old / out.name)
                os.rename(tmp, out)
                self.committed = True
            except OSError as e:
                if old is not None and not out.exists():
                    os.rename(old / out.name, out)
                raise io_error(out, e) from None
            self.tmp = None
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, prev)
        if old is not None:
            _rmtree(old)
        return out

    def __exit__(self, *exc):
        if self.tmp is not None:
            _rmtree(self.tmp)
            self.tmp = None
        if self._remove_cleanup is not None:
            self._remove_cleanup()
        self._unlock()
        return None


__all__ = ["BundleWriter", "atomic_file", "atomic_path", "write_text", "check_output_file",
           "check_bundle_dir", "io_error"]
