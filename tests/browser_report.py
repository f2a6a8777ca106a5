#!/usr/bin/env python3
"""tests/browser_report.py REPORT.html [--max-pages N] [--max-mb M]: opens a sweep's report.html in headless
Chromium (Debian's `chromium`) through the DevTools protocol over a pipe (--remote-debugging-pipe; stdlib
only) and checks what a reviewer would see: every image loads, the console shows no error, a screenshot is
not blank, and printing to A4 PDF gives at most N pages and M MB. Prints what it measured; exit 1 on a
failed check, 77 (skipped) when chromium is not installed."""
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import zlib


class Browser:
    """Chromium with the DevTools protocol on fds 3 (commands) and 4 (replies), NUL-separated JSON."""

    def __init__(self):
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if not exe:
            print("skipped: chromium is not installed")
            sys.exit(77)
        self.profile = tempfile.mkdtemp(prefix="pfmd_browser_")
        to_child, self.cmd = os.pipe()
        self.out, from_child = os.pipe()
        os.set_inheritable(to_child, True)
        os.set_inheritable(from_child, True)
        # the child gets them as fds 3 and 4
        self.proc = subprocess.Popen(
            [exe, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--user-data-dir=" + self.profile, "--allow-file-access-from-files", "about:blank"],
            pass_fds=(3, 4), preexec_fn=lambda: (os.dup2(to_child, 3), os.dup2(from_child, 4)),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child)
        os.close(from_child)
        self.next_id, self.buffer, self.events = 0, b"", []

    def _read_message(self):
        while b"\0" not in self.buffer:
            chunk = os.read(self.out, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self.buffer += chunk
        raw, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(raw)

    def call(self, method, session=None, **params):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params}
        if session:
            msg["sessionId"] = session
        os.write(self.cmd, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self._read_message()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply["result"]
            self.events.append(reply)

    def wait_event(self, name, timeout=60):
        end = time.time() + timeout
        while time.time() < end:
            for k, e in enumerate(self.events):
                if e.get("method") == name:
                    return self.events.pop(k)
            self.events.append(self._read_message())
        raise RuntimeError(f"no {name} within {timeout} s")

    def close(self):
        self.proc.kill()
        self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


def png_pixels(data):
    """RGB(A) rows of a PNG screenshot (8-bit, no interlace), unfiltered: (width, height, channels, rows)."""
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big"), body[8], body[9]
            channels = {2: 3, 6: 4}[color]
            assert depth == 8
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for r in range(height):
        f, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def main():
    args = sys.argv[1:]
    report = os.path.abspath(args[0])
    max_pages = int(args[args.index("--max-pages") + 1]) if "--max-pages" in args else 30
    max_mb = float(args[args.index("--max-mb") + 1]) if "--max-mb" in args else 8.0
    failures = []
    b = Browser()
    try:
        target = b.call("Target.createTarget", url="about:blank")["targetId"]
        session = b.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            b.call(domain + ".enable", session=session)
        b.call("Emulation.setDeviceMetricsOverride", session=session, width=1280, height=900, deviceScaleFactor=1,
               mobile=False)
        b.call("Page.navigate", session=session, url="file://" + report)
        b.wait_event("Page.loadEventFired", timeout=120)
        check = b.call("Runtime.evaluate", session=session, returnByValue=True, expression=(
            "(() => { const imgs = [...document.images];"
            " return {count: imgs.length, broken: imgs.filter(i => !i.complete || i.naturalWidth === 0)"
            ".map(i => i.getAttribute('src')), links: [...document.querySelectorAll('a.fig')].length}; })()"))["result"]["value"]
        print(f"{check['count']} images, {len(check['broken'])} not loaded, {check['links']} linked to their files")
        if check["count"] == 0:
            failures.append("the report shows no image")
        if check["broken"]:
            failures.append("images not loaded: " + ", ".join(check["broken"][:5]))
        if check["links"] < check["count"]:
            failures.append(f"only {check['links']} of {check['count']} images link to their full-size file")
        errors = [e for e in b.events if e.get("method") == "Runtime.exceptionThrown" or
                  (e.get("method") == "Runtime.consoleAPICalled" and e["params"].get("type") == "error") or
                  (e.get("method") == "Log.entryAdded" and e["params"]["entry"].get("level") == "error")]
        print(f"{len(errors)} console errors")
        for e in errors[:5]:
            failures.append("console: " + json.dumps(e["params"])[:300])
        shot = base64.b64decode(b.call("Page.captureScreenshot", session=session, format="png")["data"])
        width, height, channels, rows = png_pixels(shot)
        colours = {row[i:i + 3] for row in rows[::7] for i in range(0, width * channels, 7 * channels)}
        dark = sum(1 for row in rows[::7] for i in range(0, width * channels, 7 * channels) if sum(row[i:i + 3]) < 300)
        print(f"screenshot {width}x{height}: {len(colours)} colours, {dark} dark samples")
        if len(colours) < 20 or dark < 50:
            failures.append("the screenshot looks blank")
        pdf = base64.b64decode(b.call("Page.printToPDF", session=session, paperWidth=8.27, paperHeight=11.69,
                                      printBackground=True, preferCSSPageSize=True)["data"])
        pages = len(re.findall(rb"/Type\s*/Page[^s]", pdf))
        print(f"PDF (A4): {pages} pages, {len(pdf) / 1e6:.2f} MB")
        if not 1 <= pages <= max_pages:
            failures.append(f"the PDF has {pages} pages (at most {max_pages})")
        if len(pdf) > max_mb * 1e6:
            failures.append(f"the PDF has {len(pdf) / 1e6:.1f} MB (at most {max_mb})")
    finally:
        b.close()
    for f in failures:
        print("FAIL:", f)
    print(f"{5 - min(5, len(failures))} passed, {min(5, len(failures))} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
