"""Helpers of the fault-injection tests: run the real CLI in a subprocess, digest a
bundle, find leftover processes, make read-only and full file systems.

``python tests/cli/faults.py ARGS`` runs ``rimmp-check ARGS`` with
``RIMMP_TEST_EROFS_UNDER=DIR`` making every write under DIR fail with EROFS:
the fallback where no read-only mount can be made.
"""
from __future__ import annotations

import contextlib
import hashlib
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
CLI = [sys.executable, "-m", "rimmp_fm.cli.main"]
LIMIT = 240  # seconds: a hung command fails its test instead of the suite


def run(*args, env=None, timeout=LIMIT, **kw) -> subprocess.CompletedProcess:
    e = dict(os.environ, **(env or {}))
    return subprocess.run([*CLI, *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=kw.pop("cwd", ROOT), env=e, **kw)


def start(*args, env=None, **kw) -> subprocess.Popen:
    e = dict(os.environ, **(env or {}))
    return subprocess.Popen([*CLI, *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=kw.pop("cwd", ROOT),
                            env=e, **kw)


def digest(directory) -> dict[str, str]:
    """Every file under ``directory`` (relative path -> sha256), including unsigned ones."""
    d = Path(directory)
    return {p.relative_to(d).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(d.rglob("*")) if p.is_file()}


def leftovers(parent) -> list[str]:
    """Temporary siblings a run must not leave behind."""
    return sorted(n for n in os.listdir(parent) if ".tmp-" in n or ".old-" in n)


def descendants(pid: int) -> list:
    import psutil
    try:
        return psutil.Process(pid).children(recursive=True)
    except psutil.Error:
        return []


def alive(procs) -> list:
    """The processes of ``procs`` still running (zombies count as gone)."""
    import psutil
    out = []
    for p in procs:
        try:
            if p.is_running() and p.status() != psutil.STATUS_ZOMBIE:
                out.append(p)
        except psutil.Error:
            pass
    return out


def wait_gone(procs, timeout: float = 10.0) -> list:
    """Wait (bounded) for ``procs`` to end; the ones still alive then."""
    end = time.monotonic() + timeout
    left = alive(procs)
    while left and time.monotonic() < end:
        time.sleep(0.05)
        left = alive(procs)
    return left


def guarded(pid: int) -> bool:
    """Whether the command's signal watchdog thread runs (its name is in /proc)."""
    try:
        tasks = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return False
    for t in tasks:
        try:
            with open(f"/proc/{pid}/task/{t}/comm") as fh:
                if fh.read().strip() == "rimmp-watchdog":
                    return True
        except OSError:
            pass
    return False


def wait_for(pred, timeout: float = 120.0, step: float = 0.05) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(step)
    return False


def interrupt(proc: subprocess.Popen, sig: int, group: bool = False,
              timeout: float = 60.0, settle: float | None = None) -> tuple[int, str, str, list]:
    """Send ``sig`` (to the process group if ``group``); (rc, stdout, stderr, orphans).

    ``orphans``: the processes of the run still alive ``settle`` s after it exited (with
    None, the ones that do not end within 10 s)."""
    kids = descendants(proc.pid)
    try:
        if proc.poll() is None:  # a command that has finished is not signalled
            if group:
                os.killpg(os.getpgid(proc.pid), sig)
            else:
                proc.send_signal(sig)
    except ProcessLookupError:  # it ended in between
        pass
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        raise AssertionError(f"still running {timeout} s after {signal.Signals(sig).name}")
    if settle is not None:
        time.sleep(settle)
        orphans = alive(kids)
    else:
        orphans = wait_gone(kids + descendants(proc.pid))
    for p in orphans:  # do not leave them to the rest of the suite
        with contextlib.suppress(Exception):
            p.kill()
    return proc.returncode, out, err, orphans


def message_lines(err: str) -> list[str]:
    return [line for line in err.splitlines() if line.strip()]


@contextlib.contextmanager
def tmpfs(size: str = "1m", readonly_after=None):
    """A tmpfs mount (root only); yields its path, or None if mounting is not allowed.

    ``readonly_after(path)`` fills it before it is remounted read-only."""
    d = tempfile.mkdtemp(prefix="rimmp-fs-")
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", d],
                       capture_output=True)
    if r.returncode != 0:
        os.rmdir(d)
        yield None
        return
    try:
        if readonly_after is not None:
            readonly_after(Path(d))
            subprocess.run(["mount", "-o", "remount,ro", d], check=True, capture_output=True)
        yield Path(d)
    finally:
        subprocess.run(["umount", "-l", d], capture_output=True)
        with contextlib.suppress(OSError):
            os.rmdir(d)


def _erofs_main() -> int:  # pragma: no cover - runs in the subprocess
    import builtins
    import errno
    under = os.path.abspath(os.environ["RIMMP_TEST_EROFS_UNDER"])

    def blocked(path) -> bool:
        try:
            p = os.path.abspath(os.fsdecode(path))
        except TypeError:
            return False
        return p == under or p.startswith(under + os.sep)

    def fail(path):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS), os.fsdecode(path))

    real_open, real_mkdir, real_bopen = os.open, os.mkdir, builtins.open
    real_rename, real_replace, real_unlink, real_rmdir = os.rename, os.replace, os.unlink, os.rmdir

    def os_open(path, flags, *a, **k):
        if flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT) and blocked(path):
            fail(path)
        return real_open(path, flags, *a, **k)

    def mkdir(path, *a, **k):
        if blocked(path):
            fail(path)
        return real_mkdir(path, *a, **k)

    def bopen(file, mode="r", *a, **k):
        if isinstance(file, (str, bytes, os.PathLike)) and set(mode) & set("wax+") \
                and blocked(file):
            fail(file)
        return real_bopen(file, mode, *a, **k)

    def two(real):
        def f(src, dst, *a, **k):
            if blocked(src) or blocked(dst):
                fail(dst)
            return real(src, dst, *a, **k)
        return f

    def one(real):
        def f(path, *a, **k):
            if blocked(path):
                fail(path)
            return real(path, *a, **k)
        return f

    os.open, os.mkdir, builtins.open = os_open, mkdir, bopen
    os.rename, os.replace = two(real_rename), two(real_replace)
    os.unlink, os.remove, os.rmdir = one(real_unlink), one(real_unlink), one(real_rmdir)
    sys.argv[0] = "rimmp-check"
    from rimmp_fm.cli.main import main
    return main(sys.argv[1:])


def run_erofs(under, *args, timeout=LIMIT) -> subprocess.CompletedProcess:
    """``rimmp-check ARGS`` with every write under ``under`` failing (EROFS)."""
    env = dict(os.environ, RIMMP_TEST_EROFS_UNDER=str(under))
    return subprocess.run([sys.executable, __file__, *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, cwd=ROOT, env=env)


if __name__ == "__main__":  # pragma: no cover
    sys.path.insert(0, str(ROOT))
    raise SystemExit(_erofs_main())
