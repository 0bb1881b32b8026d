"""Load a page in headless Chromium through the DevTools protocol (over python3-websocket, the
websocket-client library) and report console errors, uncaught exceptions, failed resource loads
and what the page's images did; optionally save a screenshot.

    python3 -m aperture_tools.browser PAGE.html [--screenshot OUT.png] [--width W] [--height H] [--full-page]

Prints a JSON summary; exit status 0 when the page loaded with no console error, no exception,
no failed request and every <img> decoded, 1 otherwise, 2 when Chromium could not be driven."""
import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

try:
    import websocket  # python3-websocket
except ImportError:  # pragma: no cover - reported by Browser()
    websocket = None
_WEBSOCKET_ERRORS = (websocket.WebSocketException,) if websocket else ()

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars",
                  "--mute-audio", "--no-default-browser-check", "--remote-debugging-port=0",
                  "--remote-allow-origins=*"]


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        p = shutil.which(name)
        if p:
            return p
    return None


class Browser:
    def __init__(self, chromium=None, width=1280, height=900, timeout=60.0):
        self.chromium = chromium or find_chromium()
        if not self.chromium:
            raise RuntimeError("chromium not found (apt-get install chromium)")
        if websocket is None:
            raise RuntimeError("python3-websocket is not installed (apt-get install python3-websocket)")
        self.profile = tempfile.mkdtemp(prefix="aperture-chromium-")
        self.proc = subprocess.Popen(
            [self.chromium] + CHROMIUM_FLAGS + ["--user-data-dir=" + self.profile,
                                                "--window-size=%d,%d" % (width, height), "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        deadline = time.monotonic() + timeout
        while not os.path.exists(port_file) or os.path.getsize(port_file) == 0:
            if self.proc.poll() is not None:
                raise RuntimeError("chromium exited (%s): %s" % (self.proc.returncode,
                                                                  self.proc.stderr.read().decode()[-2000:]))
            if time.monotonic() > deadline:
                raise RuntimeError("chromium did not open its DevTools port in %g s" % timeout)
            time.sleep(0.1)
        time.sleep(0.1)
        with open(port_file) as f:
            self.port = int(f.readline().strip())
        page = None
        while page is None:
            with urllib.request.urlopen("http://127.0.0.1:%d/json/list" % self.port, timeout=10) as r:
                targets = json.load(r)
            page = next((t for t in targets if t.get("type") == "page"), None)
            if page is None:
                if time.monotonic() > deadline:
                    raise RuntimeError("no page target in chromium")
                time.sleep(0.1)
        self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=timeout,
                                              suppress_origin=True)
        self.next_id = 0
        self.events = []
        self.timeout = timeout

    def call(self, method, **params):
        self.next_id += 1
        mid = self.next_id
        self.ws.send(json.dumps({"id": mid, "method": method, "params": params}))
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == mid:
                if "error" in msg:
                    raise RuntimeError("%s: %s" % (method, msg["error"]))
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)
        raise RuntimeError("%s: no answer in %g s" % (method, self.timeout))

    def wait_event(self, method):
        for e in self.events:
            if e["method"] == method:
                return e
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            msg = json.loads(self.ws.recv())
            if "method" in msg:
                self.events.append(msg)
                if msg["method"] == method:
                    return msg
        raise RuntimeError("no %s in %g s" % (method, self.timeout))

    def close(self):
        try:
            self.ws.close()
        except (OSError,) + _WEBSOCKET_ERRORS:
            pass
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


IMAGE_CHECK = """(function(){
  var imgs = Array.prototype.slice.call(document.images);
  return JSON.stringify({
    images: imgs.length,
    decoded: imgs.filter(function(i){return i.complete && i.naturalWidth > 0;}).length,
    broken: imgs.filter(function(i){return !(i.complete && i.naturalWidth > 0);}).map(function(i){return i.src.slice(0,200);}),
    plots: imgs.filter(function(i){return /plots\\/|image\\/svg/.test(i.src);}).length,
    title: document.title,
    h2: document.querySelectorAll('h2').length,
    tables: document.querySelectorAll('table').length,
    sliders: document.querySelectorAll('input[type=range]').length,
    ready: document.body ? document.body.dataset.ready || '' : '',
    height: Math.max(document.body ? document.body.scrollHeight : 0, document.documentElement.scrollHeight)
  });})()"""


def check_page(path, screenshot=None, width=1280, height=900, full_page=False, interact=True):
    """Loads path; returns the summary dict (see the module docstring)."""
    url = "file://" + os.path.abspath(path)
    b = Browser(width=width, height=height)
    try:
        b.call("Page.enable")
        b.call("Runtime.enable")
        b.call("Log.enable")
        b.call("Network.enable")
        b.events.clear()
        b.call("Page.navigate", url=url)
        b.wait_event("Page.loadEventFired")
        # Let late events (console messages of load handlers) arrive.
        b.call("Runtime.evaluate", expression="new Promise(function(r){setTimeout(r, 200);})", awaitPromise=True)
        summary = json.loads(b.call("Runtime.evaluate", expression=IMAGE_CHECK,
                                    returnByValue=True)["result"]["value"])
        if screenshot:
            params = {"format": "png"}
            if full_page:
                params["captureBeyondViewport"] = True
                params["clip"] = {"x": 0, "y": 0, "width": width, "height": summary["height"], "scale": 1}
            data = b.call("Page.captureScreenshot", **params)["data"]
            with open(screenshot, "wb") as f:
                f.write(base64.b64decode(data))
            summary["screenshot"] = screenshot
        if interact:
            # Drive the comparison widgets once, so that their handlers run in the test.
            r = b.call("Runtime.evaluate", expression="""(function(){
              var s = document.querySelector('input[type=range]');
              if (s) { s.value = 80; s.dispatchEvent(new Event('input')); }
              var f = document.querySelector('.flipfig button'); if (f) { f.click(); }
              var top = document.querySelector('.cmp .top');
              var fig = document.querySelector('.flipfig');
              return JSON.stringify({slider: top ? top.style.width : '',
                                     flip: fig ? fig.dataset.showing : ''});})()""", returnByValue=True)
            if "exceptionDetails" in r:
                b.events.append({"method": "Runtime.exceptionThrown", "params": r})
            else:
                summary["interaction"] = json.loads(r["result"]["value"])
            b.call("Runtime.evaluate", expression="new Promise(function(r){setTimeout(r, 100);})", awaitPromise=True)
        errors = []
        for e in b.events:
            m, p = e["method"], e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert", "warning"):
                errors.append("console.%s: %s" % (p["type"], " ".join(str(a.get("value", a.get("description", "")))
                                                                       for a in p.get("args", []))))
            elif m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                errors.append("exception: %s %s" % (d.get("text", ""), d.get("exception", {}).get("description", "")))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") in ("error", "warning"):
                errors.append("log.%s: %s %s" % (p["entry"]["level"], p["entry"].get("text", ""),
                                                 p["entry"].get("url", "")))
            elif m == "Network.loadingFailed":
                errors.append("load failed: %s %s" % (p.get("errorText", ""), p.get("requestId", "")))
        summary["errors"] = errors
        summary["ok"] = (not errors and summary["images"] > 0 and summary["decoded"] == summary["images"]
                         and summary["ready"] == "1")
        return summary
    finally:
        b.close()


TICK_LABEL_BOXES = """(function(){
  var axis = document.getElementById(%s);
  if (!axis) return JSON.stringify(null);
  var groups = Array.prototype.slice.call(axis.querySelectorAll('g[id^="xtick_"] > g[id^="text_"], g[id^="ytick_"] > g[id^="text_"]'));
  return JSON.stringify(groups.map(function(g){var r = g.getBoundingClientRect();
    return [r.left, r.top, r.right, r.bottom];}).filter(function(b){return b[2] > b[0];}));})()"""


def tick_label_boxes(svg_path, axis_id="matplotlib.axis_1", screenshot=None, width=800, height=600):
    """The screen boxes [left, top, right, bottom] of one axis's tick labels in a matplotlib SVG
    as Chromium lays it out (matplotlib names each label's group text_N inside xtick_N or
    ytick_N); optionally a screenshot. None when the SVG has no such axis."""
    b = Browser(width=width, height=height)
    try:
        b.call("Page.enable")
        b.call("Page.navigate", url="file://" + os.path.abspath(svg_path))
        b.wait_event("Page.loadEventFired")
        boxes = json.loads(b.call("Runtime.evaluate", expression=TICK_LABEL_BOXES % json.dumps(axis_id),
                                  returnByValue=True)["result"]["value"])
        if screenshot:
            with open(screenshot, "wb") as f:
                f.write(base64.b64decode(b.call("Page.captureScreenshot", format="png")["data"]))
        return boxes
    finally:
        b.close()


def overlapping_boxes(boxes, gap=1.0):
    """Index pairs of boxes that overlap or come closer than gap pixels."""
    pairs = []
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            a, c = boxes[i], boxes[j]
            if a[0] < c[2] + gap and c[0] < a[2] + gap and a[1] < c[3] + gap and c[1] < a[3] + gap:
                pairs.append((i, j))
    return pairs


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aperture_tools.browser", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("page")
    ap.add_argument("--screenshot")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=900)
    ap.add_argument("--full-page", action="store_true")
    args = ap.parse_args(argv)
    try:
        s = check_page(args.page, args.screenshot, args.width, args.height, args.full_page)
    except (RuntimeError, OSError, ConnectionError) + _WEBSOCKET_ERRORS as e:
        print("headless: %s" % e, file=sys.stderr)
        return 2
    print(json.dumps(s, indent=2))
    return 0 if s["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
