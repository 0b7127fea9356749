#!/usr/bin/env python3
"""`cosim run --live` seen in headless Chromium, driven over the W3C
WebDriver protocol (chromedriver, urllib only): frames arrive and the drawn
angle follows the run's CSV; `st` typed in the console gets the firmware's
status reply; "push tip" puts the push into the CSV at the simulated time
the page was told; a screenshot is saved; and the logs the run wrote replay
it byte for byte (--serial-replay, --push-replay).
   live_browser_test.py COSIM FIRMWARE_ELF WORK_DIR
Exits 77 (skipped) when chromium or chromedriver is not installed."""
import base64
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import live_common as lc

SKIP = 77
cosim, firmware, work = sys.argv[1:4]
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
driver = shutil.which("chromedriver")
if not chromium or not driver:
    print("SKIP: needs Debian's chromium and chromium-driver (scripts/setup-deps.sh installs them)")
    sys.exit(SKIP)

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenario = os.path.join(work, "live_view.yaml")
lc.write_scenario(scenario, firmware, duration="15 s")
out = os.path.join(work, "out")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class WebDriver:
    def __init__(self, port):
        self.base = f"http://127.0.0.1:{port}"
        self.session = None

    def call(self, method, path, body=None, timeout=30):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read() or b"{}").get("value")
        except urllib.error.HTTPError as e:
            raise RuntimeError(f"{method} {path}: {e.code} {e.read()[:500]!r}")

    def s(self, method, path, body=None):
        return self.call(method, f"/session/{self.session}{path}", body)

    def script(self, source, *args):
        return self.s("POST", "/execute/sync", {"script": source, "args": list(args)})

    def element(self, css):
        found = self.s("POST", "/element", {"using": "css selector", "value": css})
        return next(iter(found.values()))


def wait_for(what, check, timeout=15, every=0.05, context=None):
    deadline = time.time() + timeout
    while time.time() < deadline:
        value = check()
        if value:
            return value
        time.sleep(every)
    raise SystemExit(f"timed out waiting for {what}" + (f": {context()}" if context else ""))


driver_port = free_port()
profile = tempfile.mkdtemp(prefix="cosim-live-chromium-", dir=work)
chromedriver = subprocess.Popen([driver, f"--port={driver_port}"], stdout=subprocess.DEVNULL,
                                stderr=open(os.path.join(work, "chromedriver.log"), "w"))
proc = None
wd = WebDriver(driver_port)
try:
    deadline = time.time() + 15
    while True:
        try:
            wd.call("GET", "/status", timeout=2)
            break
        except Exception:
            if time.time() > deadline:
                raise SystemExit("chromedriver did not start")
            time.sleep(0.1)
    caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
        "binary": chromium,
        "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 f"--user-data-dir={profile}", "--window-size=1280,900"]}}}}
    wd.session = wd.call("POST", "/session", caps, timeout=60)["sessionId"]

    # Paused until the page's resume: a browser takes seconds to start here.
    proc, port, err_path = lc.start_cosim(cosim, scenario, out,
                                          ["--live", "127.0.0.1:0", "--realtime", "--live-paused"])
    wd.s("POST", "/url", {"url": f"http://127.0.0.1:{port}/"})
    hello = wait_for("the hello", lambda: wd.script("return window.cosim.hello"))
    print("hello:", hello)
    # Self-contained: the page loaded nothing else (no script, style sheet, font or image).
    fetched = [u for u in wd.script("return performance.getEntriesByType('resource').map(e => e.name)")
               if not u.startswith("data:")]
    if fetched:
        raise SystemExit(f"the page fetched more than itself: {fetched}")
    if not hello["paused"] or wd.script("return window.cosim.frames"):
        raise SystemExit("--live-paused: the run did not wait for the page")
    resume = wd.element("#pause")
    if wd.s("GET", f"/element/{resume}/text") != "resume":
        raise SystemExit("the pause button does not offer resume")
    wd.s("POST", f"/element/{resume}/click", {})
    wait_for("frames", lambda: (wd.script("return window.cosim.frames") or 0) > 10)

    # After the release at 2 s, balancing: pause. What follows is slow on a
    # loaded machine (each WebDriver call can take a second), so the run
    # waits for it: pause holds simulated time still.
    wait_for("t > 2.5 s", lambda: (wd.script("return window.cosim.drawn") or {}).get("t", 0) > 2.5)
    pause = wd.element("#pause")
    wd.s("POST", f"/element/{pause}/click", {})
    wait_for("the paused state", lambda: (wd.script("return window.cosim.state") or {}).get("paused"),
             context=lambda: wd.script("return [window.cosim.state, window.cosim.drawn, window.cosim.ended]"))
    time.sleep(0.3)
    held_at = wd.script("return window.cosim.drawn.t")
    time.sleep(0.7)
    if wd.script("return window.cosim.drawn.t") != held_at:
        raise SystemExit("simulated time went on while paused")
    print(f"paused at t = {held_at:.3f} s, still there 0.7 s of wall time later")
    # The screenshot while paused: the page as it stands.
    shot = base64.b64decode(wd.s("GET", "/screenshot"))
    with open(os.path.join(work, "live_view.png"), "wb") as f:
        f.write(shot)
    print("screenshot:", os.path.join(work, "live_view.png"), len(shot), "bytes")

    # "push tip", pressed while paused: the push is due at the next quantum
    # the plant has not been planned to, right where time stands.
    labels = [b["label"] for b in hello["buttons"]]
    tip = labels.index("push tip")
    wd.s("POST", f"/element/{wd.element('#push' + str(tip))}/click", {})
    ack = wait_for("the push's acknowledgement", lambda: wd.script("return window.cosim.pushes"))[0]
    pressed_at = wd.script("return window.cosim.clicks")[0]["t"]
    print(f"pressed at drawn t = {pressed_at:.4f} s, push applied at t = {ack['t']:.6f} s")

    # `st` typed into the console, Enter (it reaches the UART when time goes on).
    console_before = len(wd.script("return window.cosim.console"))
    box = wd.element("#consoleInput")
    wd.s("POST", f"/element/{box}/value", {"text": "st\ue007"})
    wd.s("POST", f"/element/{pause}/click", {})
    wait_for("time going on", lambda: wd.script("return window.cosim.drawn.t") > held_at)
    # The drawn angle, now and then, with its sample's time.
    drawn = []
    for _ in range(20):
        drawn.append(wd.script("return window.cosim.drawn"))
        time.sleep(0.05)
    reply = wait_for("the status reply", lambda: [l for l in wd.script("return window.cosim.console")
                                                  [console_before:].splitlines() if l.startswith("S ")],
                     context=lambda: "console ends " + repr(wd.script("return window.cosim.console")[-300:]))
    print("status reply:", reply[0])

    rc = proc.wait(timeout=60)
    summary = proc.stdout.read()
    print(summary)
    if rc not in (0, 1):
        raise SystemExit(f"cosim exited {rc}: {open(err_path).read()}")
    ended = wait_for("the end message", lambda: wd.script("return window.cosim.ended"))
    print("ended:", ended)

    # `cosim view OUTDIR`: the same page over the finished run; scrubbed to
    # the middle (paused), it draws the CSV's angle there.
    view_err = open(os.path.join(work, "view.stderr"), "w+")
    view = subprocess.Popen([cosim, "view", out, "--port", "127.0.0.1:0", "--once"],
                            stdout=subprocess.PIPE, stderr=view_err, text=True)
    view_port = int(wait_for("the view's address", lambda: (view_err.seek(0), re.search(
        r"at http://127\.0\.0\.1:(\d+)/", view_err.read()))[1]).group(1))
    wd.s("POST", "/url", {"url": f"http://127.0.0.1:{view_port}/"})
    wait_for("the recorded run", lambda: wd.script(
        "return window.cosim.hello && window.cosim.hello.mode === 'view' && window.cosim.frames > 100"))
    wd.s("POST", f"/element/{wd.element('#pause')}/click", {})
    wd.script("const s = document.getElementById('scrub'); s.value = '500';"
              "s.dispatchEvent(new Event('input')); return 1")
    time.sleep(0.3)
    scrubbed = wd.script("return window.cosim.drawn")
    print("view scrubbed to:", scrubbed)
    wd.s("POST", "/url", {"url": "about:blank"})
    if view.wait(timeout=20) != 0:
        raise SystemExit(f"cosim view exited {view.returncode}: {open(view_err.name).read()}")
finally:
    if wd.session:
        try:
            wd.s("DELETE", "")
        except Exception:
            pass
    chromedriver.terminate()
    chromedriver.wait(timeout=10)
    if proc and proc.poll() is None:
        proc.kill()

csv = lc.read_csv(os.path.join(out, "live_view.csv"))
t, theta = csv["time_s"], csv["theta_deg"]
period = t[1] - t[0]
frame_s = 1 / 60


def at(series, when):
    i = min(range(len(t)), key=lambda k: abs(t[k] - when))
    return i, series[i]


if len(drawn) < 10:
    raise SystemExit(f"only {len(drawn)} drawn frames seen")
for d in drawn:
    i, value = at(theta, d["t"])
    # Within one frame: no further off than the angle moves in 1/60 s of simulated time.
    n = int(frame_s / period) + 1
    window = theta[max(0, i - n):i + n + 1]
    tolerance = max(abs(v - value) for v in window) + 1e-3
    if abs(d["theta"] - value) > tolerance:
        raise SystemExit(f"drawn angle {d['theta']} at t = {d['t']} but the CSV says {value} (tolerance {tolerance})")
i, value = at(theta, scrubbed["t"])
if abs(scrubbed["t"] - t[-1] / 2) > 0.05 or abs(scrubbed["theta"] - value) > 1e-3:
    raise SystemExit(f"cosim view scrubbed to the middle drew {scrubbed}, the CSV has {value} deg at t = {t[i]}")
print(f"cosim view: scrubbed to t = {scrubbed['t']} s, drew the CSV's {value} deg")
print(f"{len(drawn)} drawn angles match the CSV (t {drawn[0]['t']:.3f} .. {drawn[-1]['t']:.3f} s)")

# The push: in the CSV from the time the page was told, 0.1 N at the tip for 100 ms.
pushed = [k for k, f in enumerate(csv["disturbance_pendulum_n"]) if f != 0.0]
if not pushed:
    raise SystemExit("no push in the CSV")
first, last = t[pushed[0]], t[pushed[-1]]
if not (ack["t"] <= first <= ack["t"] + period + 1e-9):
    raise SystemExit(f"the push starts at {first} s in the CSV, the page was told {ack['t']} s")
if abs((last - first) - (0.1 - period)) > period + 1e-9:
    raise SystemExit(f"the push lasts {last - first} s in the CSV")
# Pressed while paused: the page shows the newest sample (at most 1 ms old),
# the push lands within a plan's length (at most 100 quanta, 1 ms) after it.
if not (0.0 <= ack["t"] - pressed_at <= 2e-3 + 1e-5):
    raise SystemExit(f"pushed at {ack['t']} s, {ack['t'] - pressed_at} s after the drawn time at the press")
print(f"push in the CSV from t = {first:.4f} s to {last:.4f} s, force {csv['disturbance_pendulum_n'][pushed[0]]} N")

# The logs replay the run exactly, flat out and with no browser.
logs = ["--serial-replay", os.path.join(out, "live_view.serial_tcp.log"),
        "--push-replay", os.path.join(out, "live_view.pushes.log")]
replay = lc.run_cosim(cosim, scenario, os.path.join(work, "replay"), logs)
if replay.returncode != rc:
    raise SystemExit(f"replay exited {replay.returncode}: {replay.stdout} {replay.stderr}")
for name in ("live_view.csv", "live_view.serial.log"):
    if open(os.path.join(out, name), "rb").read() != open(os.path.join(work, "replay", name), "rb").read():
        raise SystemExit(f"the replay's {name} differs from the live run's")
print("replay: CSV and serial log byte-identical")
print("PASS")
