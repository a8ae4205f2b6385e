"""Headless Chromium driven over the DevTools protocol, for the viewer's test.

Debian's chromium, started with a fresh profile and nothing that goes to
the network; the protocol (https://chromedevtools.github.io/devtools-protocol/)
spoken over a websocket with tornado's client (python3-tornado, a
dependency of python3-distributed). CHROMIUM names another binary.
"""

import asyncio
import base64
import json
import os
import pathlib
import shutil
import subprocess
import tempfile
import time
import urllib.request

from tornado.websocket import websocket_connect

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--use-gl=swiftshader", "--enable-unsafe-swiftshader", "--remote-debugging-port=0"]


def chromium_path():
    return os.environ.get("CHROMIUM", "/usr/bin/chromium")


class Page:
    """One tab: navigate, evaluate, screenshot; console errors and uncaught
    exceptions collected in `errors`."""

    def __init__(self, width=800, height=600):
        self.profile = tempfile.mkdtemp(prefix="tenon-chromium-")
        self.process = subprocess.Popen(
            [chromium_path(), *FLAGS, f"--user-data-dir={self.profile}", f"--window-size={width},{height}",
             "about:blank"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = pathlib.Path(self.profile) / "DevToolsActivePort"
        deadline = time.time() + 60
        while not port_file.exists() or not port_file.read_text().strip():
            if time.time() > deadline or self.process.poll() is not None:
                self.close()
                raise RuntimeError("chromium did not start")
            time.sleep(0.1)
        port = int(port_file.read_text().split()[0])
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=30))
        url = next(t["webSocketDebuggerUrl"] for t in targets if t["type"] == "page")
        self.loop = asyncio.new_event_loop()
        asyncio.set_event_loop(self.loop)

        async def connect():
            return await websocket_connect(url, max_message_size=256 << 20)

        self.ws = self.loop.run_until_complete(connect())
        self.next_id = 0
        self.errors = []
        self.call("Runtime.enable")
        self.call("Log.enable")
        self.call("Page.enable")
        # The viewport itself, whatever the window's frame takes.
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)

    def _event(self, message):
        method = message.get("method")
        params = message.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            self.errors.append("console." + params["type"] + ": " +
                               " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            d = params.get("exceptionDetails", {})
            self.errors.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            self.errors.append("log: " + params["entry"].get("text", ""))

    def call(self, method, **params):
        self.next_id += 1
        wanted = self.next_id

        async def run():
            await self.ws.write_message(json.dumps({"id": wanted, "method": method, "params": params}))
            while True:
                raw = await asyncio.wait_for(self.ws.read_message(), 120)
                if raw is None:
                    raise RuntimeError("the DevTools connection closed")
                message = json.loads(raw)
                if message.get("id") == wanted:
                    if "error" in message:
                        raise RuntimeError(f"{method}: {message['error']}")
                    return message.get("result", {})
                self._event(message)

        return self.loop.run_until_complete(run())

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def open(self, url, ready="true", timeout=60):
        self.call("Page.navigate", url=url)
        deadline = time.time() + timeout
        while not self.evaluate(f"document.readyState === 'complete' && !!({ready})"):
            if time.time() > deadline:
                raise RuntimeError(f"{url}: not ready after {timeout} s; errors: {self.errors}")
            time.sleep(0.2)

    def screenshot(self):
        """The page as PNG bytes."""
        return base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])

    def close(self):
        try:
            if getattr(self, "ws", None):
                self.ws.close()
        finally:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
            shutil.rmtree(self.profile, ignore_errors=True)
