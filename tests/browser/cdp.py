"""A small client of the Chrome DevTools protocol: starts Debian's headless
chromium once, opens pages from file:// and sends commands to them. Uses
python3-websocket (scripts/setup installs it)."""

import base64
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
import zlib

import websocket

FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--remote-debugging-port=0", "--window-size=1280,1400", "--hide-scrollbars",
]


class BrowserError(Exception):
    pass


class Browser:
    def __init__(self, executable="/usr/bin/chromium", timeout=30):
        if not os.path.exists(executable):
            raise BrowserError(f"{executable} is missing: run scripts/setup (Debian's chromium)")
        self.profile = tempfile.mkdtemp(prefix="derivcheck-chromium-")
        self.process = subprocess.Popen(
            [executable, *FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + timeout
        address = None
        while address is None:
            line = self.process.stderr.readline()
            if not line and self.process.poll() is not None:
                raise BrowserError("chromium exited before it listened")
            found = re.search(r"DevTools listening on (ws://\S+)", line)
            if found:
                address = found.group(1)
            if time.monotonic() > deadline:
                raise BrowserError("chromium did not start in time")
        self.socket = websocket.create_connection(address, timeout=timeout)
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        self.socket.send(json.dumps(message))
        while True:
            reply = json.loads(self.socket.recv())
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method, session, timeout=20):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for i, event in enumerate(self.events):
                if event.get("method") == method and event.get("sessionId") == session:
                    return self.events.pop(i)
            self.events.append(json.loads(self.socket.recv()))
        raise BrowserError(f"no {method} within {timeout} s")

    def open(self, url, scripts=True):
        """Loads `url` in the one tab (made on first use) and waits for its load event."""
        if not hasattr(self, "page"):
            target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
            session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            self.page = Page(self, session)
            self.page.send("Page.enable")
            self.page.send("Runtime.enable")
            self.page.send("Emulation.setDeviceMetricsOverride",
                           {"width": 1280, "height": 1400, "deviceScaleFactor": 1, "mobile": False})
        page = self.page
        page.send("Emulation.setScriptExecutionDisabled", {"value": not scripts})
        self.events = [e for e in self.events if e.get("sessionId") != page.session]
        page.send("Page.navigate", {"url": url})
        self.wait_for("Page.loadEventFired", page.session)
        return page

    def close(self):
        try:
            self.socket.close()
        finally:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
            shutil.rmtree(self.profile, ignore_errors=True)


class Page:
    def __init__(self, browser, session):
        self.browser = browser
        self.session = session

    def send(self, method, params=None):
        return self.browser.send(method, params, self.session)

    def evaluate(self, expression):
        """The JSON value of a JavaScript expression in the page."""
        result = self.send("Runtime.evaluate", {"expression": f"JSON.stringify({expression})",
                                                "returnByValue": True})
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression}: {result['exceptionDetails']}")
        value = result["result"].get("value")
        return None if value is None else json.loads(value)

    def exceptions(self):
        """The uncaught exceptions the page's scripts threw so far."""
        return [e for e in self.browser.events
                if e.get("sessionId") == self.session and e.get("method") == "Runtime.exceptionThrown"]

    def mouse(self, kind, x, y, buttons=1):
        self.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                                "buttons": buttons, "clickCount": 1})

    def drag(self, x, y, dx, dy, steps=6):
        self.mouse("mousePressed", x, y)
        for i in range(1, steps + 1):
            self.mouse("mouseMoved", x + dx * i / steps, y + dy * i / steps)
        self.mouse("mouseReleased", x + dx, y + dy, buttons=0)

    def key(self, key, code=None, key_code=0):
        for kind in ("rawKeyDown", "keyUp"):
            self.send("Input.dispatchKeyEvent", {"type": kind, "key": key, "code": code or key,
                                                  "windowsVirtualKeyCode": key_code})

    def screenshot(self, clip=None):
        params = {"format": "png"}
        if clip:
            params["clip"] = {**clip, "scale": 1}
        return base64.b64decode(self.send("Page.captureScreenshot", params)["data"])


def png_colours(png):
    """The number of distinct colours of an 8-bit RGB or RGBA PNG."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    at, chunks, header = 8, [], None
    while at < len(png):
        length = int.from_bytes(png[at:at + 4], "big")
        kind = png[at + 4:at + 8]
        body = png[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            chunks.append(body)
        at += 12 + length
    width, height = int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big")
    depth, colour_type, interlace = header[8], header[9], header[12]
    assert depth == 8 and colour_type in (2, 6) and interlace == 0, "unsupported PNG"
    channels = 3 if colour_type == 2 else 4
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    previous = bytearray(stride)
    colours = set()
    for row in range(height):
        start = row * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        for i in range(0, stride, channels):
            colours.add(bytes(line[i:i + 3]))
        previous = line
    return len(colours)
