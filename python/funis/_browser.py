"""Headless Chromium driven through its DevTools protocol, for the tests and the benchmark of
reports: one browser, pages opened in real time (no virtual clock), each page's drawing time, its
console errors and uncaught exceptions, its verdict and a screenshot. Not part of the API."""

from __future__ import annotations

import asyncio
import base64
import json
import shutil
import subprocess
import tempfile
import time
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

#: The first Chromium found on the PATH, if any.
CHROMIUM = next((p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p), None)

PROBE = ("[document.body && document.body.dataset.renderedMs, "
         "!!document.getElementById('errors') && document.getElementById('errors').hidden, "
         "(document.getElementById('verdict') || {}).textContent || null]")


@dataclass
class Visit:
    """What a page showed: seconds from the navigation to the end of its drawing (``None`` if it
    did not finish), the drawing time it measured itself (s), whether its error box stayed hidden,
    its verdict, the console errors and exceptions, and a PNG screenshot."""

    wall_s: float
    drawn_s: float | None
    errors_hidden: bool
    verdict: str | None
    console_errors: list[str] = field(default_factory=list)
    png: bytes = b""


class Browser:
    """``with Browser() as b: b.visit(page)``: one headless Chromium, every host name unresolvable
    (a report must work offline)."""

    def __init__(self, width: int = 1400, height: int = 1200) -> None:
        if CHROMIUM is None:
            raise RuntimeError("no Chromium on the PATH (Debian's `chromium` package)")
        self.width, self.height = width, height
        self.profile = Path(tempfile.mkdtemp())
        self.process = subprocess.Popen(
            [CHROMIUM, "--headless", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
             f"--window-size={width},{height}", "--hide-scrollbars", "--remote-debugging-port=0",
             f"--user-data-dir={self.profile}", "--host-resolver-rules=MAP * ~NOTFOUND", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = self.profile / "DevToolsActivePort"
        for _ in range(600):
            if port_file.is_file() and len(port_file.read_text().split()) == 2:
                break
            time.sleep(0.05)
        port = port_file.read_text().split()[0]
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=30) as r:
            self.url = next(t["webSocketDebuggerUrl"] for t in json.load(r) if t["type"] == "page")

    def __enter__(self) -> Browser:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.process.kill()
        self.process.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def visit(self, page: Path, timeout_s: float = 120.0, screenshot: bool = True) -> Visit:
        """Open ``page``, wait for its drawing to end (or ``timeout_s``), and read it."""
        from tornado.ioloop import IOLoop

        return IOLoop.current().run_sync(lambda: self._visit(page, timeout_s, screenshot))

    async def _visit(self, page: Path, timeout_s: float, screenshot: bool) -> Visit:
        from tornado.websocket import websocket_connect

        socket = await websocket_connect(self.url, max_message_size=1 << 30)
        errors: list[str] = []
        counter = iter(range(1, 1 << 30))

        async def call(method: str, **params: Any) -> dict[str, Any]:
            k = next(counter)
            await socket.write_message(json.dumps({"id": k, "method": method, "params": params}))
            while True:
                text = await socket.read_message()
                if text is None:
                    raise RuntimeError("Chromium closed its DevTools connection")
                message = json.loads(text)
                event = message.get("method")
                if event == "Runtime.exceptionThrown":
                    details = message["params"]["exceptionDetails"]
                    errors.append(f"{details.get('text', 'exception')}: "
                                  f"{details.get('exception', {}).get('description', '')}")
                elif event == "Runtime.consoleAPICalled" and message["params"]["type"] == "error":
                    errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in message["params"]["args"]))
                if message.get("id") == k:
                    return message.get("result", {})

        try:
            await call("Runtime.enable")
            await call("Page.enable")
            await call("Emulation.setDeviceMetricsOverride", width=self.width, height=self.height,
                       deviceScaleFactor=1, mobile=False)
            start = time.perf_counter()
            await call("Page.navigate", url=page.resolve().as_uri())
            value: list[Any] = [None, False, None]
            while time.perf_counter() - start < timeout_s:
                value = (await call("Runtime.evaluate", expression=PROBE, returnByValue=True))["result"].get("value") \
                    or value
                if value[0] is not None:
                    break
                await asyncio.sleep(0.05)
            wall = time.perf_counter() - start
            # Errors thrown just after the drawing (a late callback) are read too.
            await asyncio.sleep(0.5)
            value[1] = bool(((await call("Runtime.evaluate", expression=PROBE, returnByValue=True))["result"]
                             .get("value") or value)[1]) and value[1]
            png = base64.b64decode((await call("Page.captureScreenshot", format="png"))["data"]) if screenshot else b""
            drawn = None if value[0] is None else int(value[0]) / 1000
            return Visit(wall, drawn, bool(value[1]), value[2], errors, png)
        finally:
            socket.close()
