"""Headless Chromium driven over the DevTools protocol through a pipe.

``--remote-debugging-pipe`` reads NUL-terminated JSON commands on file
descriptor 3 and writes responses and events on descriptor 4, so no port, no
websocket library and no network is involved.  Used by the report's browser
tests: load a page, collect console messages, exceptions and every network
request, evaluate JavaScript in it and take screenshots.
"""
from __future__ import annotations

import base64
import fcntl
import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable", "chrome")


def find_chromium() -> str | None:
    env = os.environ.get("RIMMP_CHROMIUM")
    if env:
        return env if shutil.which(env) else None
    for n in NAMES:
        p = shutil.which(n)
        if p:
            return p
    return None


class Browser:
    """One headless Chromium process; ``close()`` ends it (and only it)."""

    def __init__(self, binary: str, width: int = 1280, height: int = 900):
        self.profile = tempfile.mkdtemp(prefix="rimmp-chromium-")
        a_r, a_w = os.pipe()      # we write commands into a_w; chromium reads fd 3
        b_r, b_w = os.pipe()      # chromium writes fd 4; we read b_r

        def child():
            hi_a = fcntl.fcntl(a_r, fcntl.F_DUPFD, 10)
            hi_b = fcntl.fcntl(b_w, fcntl.F_DUPFD, 10)
            os.dup2(hi_a, 3)
            os.dup2(hi_b, 4)

        args = [binary, "--headless", "--remote-debugging-pipe", "--no-sandbox",
                "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--mute-audio",
                "--hide-scrollbars", "--force-device-scale-factor=1",
                f"--window-size={width},{height}", f"--user-data-dir={self.profile}",
                "about:blank"]
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL, close_fds=False,
                                     preexec_fn=child)
        os.close(a_r)
        os.close(b_w)
        self.w = os.fdopen(a_w, "wb", buffering=0)
        self.r = os.fdopen(b_r, "rb", buffering=0)
        self.buf = b""
        self.next_id = 0
        self.events: list[dict] = []
        self.session: str | None = None

    # ------------------------------------------------------------ protocol
    def _read(self, hang: float = 300.0) -> dict:
        """The next message; ``hang``: seconds of silence after which Chromium is taken
        to hang (a guard against a stuck CI job, not a performance limit)."""
        import select
        while b"\0" not in self.buf:
            if not select.select([self.r], [], [], hang)[0]:
                raise TimeoutError(f"chromium sent nothing for {hang:g} s")
            chunk = self.r.read(1 << 16)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method: str, params: dict | None = None, session: bool = True) -> dict:
        self.next_id += 1
        cmd: dict = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            cmd["sessionId"] = self.session
        self.w.write(json.dumps(cmd).encode() + b"\0")
        while True:
            m = self._read()
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_for(self, method: str, timeout: float = 300.0) -> dict:
        for i, e in enumerate(self.events):
            if e.get("method") == method:
                return self.events.pop(i)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            m = self._read()
            if m.get("method") == method:
                return m
            self.events.append(m)
        raise TimeoutError(method)

    # ------------------------------------------------------------ page
    def open(self) -> None:
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)
        att = self.send("Target.attachToTarget", {"targetId": target["targetId"],
                                                  "flatten": True}, session=False)
        self.session = att["sessionId"]
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.send(f"{domain}.enable")

    def load(self, path: Path) -> float:
        """Navigate to ``path``; returns the seconds until the load event."""
        self.events.clear()
        t0 = time.monotonic()
        self.send("Page.navigate", {"url": Path(path).resolve().as_uri()})
        self.wait_for("Page.loadEventFired")
        return time.monotonic() - t0

    def eval(self, expr: str):
        r = self.send("Runtime.evaluate", {"expression": expr, "returnByValue": True})
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expr}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def screenshot(self) -> bytes:
        r = self.send("Page.captureScreenshot", {"format": "png"})
        return base64.b64decode(r["data"])

    def problems(self) -> list[str]:
        """Console errors/warnings and uncaught exceptions since the last load."""
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append(f"exception: {p.get('exceptionDetails', {}).get('text')}")
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning",
                                                                          "assert"):
                out.append(f"console.{p['type']}: {p.get('args')}")
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") in ("error",
                                                                              "warning"):
                out.append(f"log: {p['entry'].get('text')}")
        return out

    def requests(self) -> list[str]:
        """Every URL the page requested since the last load."""
        return [e["params"]["request"]["url"] for e in self.events
                if e.get("method") == "Network.requestWillBeSent"]

    def close(self) -> None:
        try:
            self.send("Browser.close", session=False)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        for f in (self.w, self.r):
            try:
                f.close()
            except OSError:
                pass
        shutil.rmtree(self.profile, ignore_errors=True)
