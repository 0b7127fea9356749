#!/usr/bin/env python3
"""--live leaves a run's outputs alone: with no browser, and with 50 page
loads and views coming and going, a view that never reads and a connection
that never sends its request, every output file is byte-identical to the same
run without --live. The run is loopback only.
   live_outputs_test.py COSIM FIRMWARE_ELF WORK_DIR"""
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import live_common as lc

cosim, firmware, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenario = os.path.join(work, "live_view.yaml")
lc.write_scenario(scenario, firmware, duration="3 s")

# Every run writes into the same directory (the reports name their CSV by
# path), then moves aside.
run_dir = os.path.join(work, "run")


def keep(name):
    os.rename(run_dir, os.path.join(work, name))


plain = lc.run_cosim(cosim, scenario, run_dir)
keep("plain")
print(plain.stdout)
if plain.returncode not in (0, 1):
    raise SystemExit(f"plain run exited {plain.returncode}: {plain.stderr}")

# No browser: the same outputs.
idle = lc.run_cosim(cosim, scenario, run_dir, ["--live", "127.0.0.1:0"])
keep("idle")
if idle.returncode != plain.returncode:
    raise SystemExit(f"--live run exited {idle.returncode}, the plain one {plain.returncode}: {idle.stderr}")
if "live: http://127.0.0.1:" not in idle.stderr:
    raise SystemExit(f"no address printed: {idle.stderr}")
lc.compare_outputs(os.path.join(work, "plain"), os.path.join(work, "idle"), "--live, no client")

# Clients come and go while a paced run goes on.
proc, port, err_path = lc.start_cosim(cosim, scenario, run_dir,
                                      ["--live", "127.0.0.1:0", "--realtime"])
stuck = lc.ws_connect(port, recv_buffer=4096)   # a view that never reads
silent = socket.create_connection(("127.0.0.1", port))  # never sends its request
pages = views = 0
for i in range(50):
    if i % 2 == 0:
        page = lc.http_get(port)
        if b"200 OK" not in page.split(b"\r\n", 1)[0] or b"<canvas" not in page:
            raise SystemExit(f"page load {i}: {page[:200]!r}")
        pages += 1
    else:
        s = lc.ws_connect(port)
        s.recv(1)  # the hello has begun
        s.close()
        views += 1
started = time.time()
rc = proc.wait(timeout=60)
out = proc.stdout.read()
print(out)
stuck.close()
silent.close()
if rc != plain.returncode:
    raise SystemExit(f"busy --live run exited {rc}: {open(err_path).read()}")
line = [l for l in out.splitlines() if l.startswith("live ")]
if not line or f"{views + 1} views" not in line[0]:
    raise SystemExit(f"expected {views + 1} views in the summary, got {line}")
os.remove(err_path)
keep("busy")
lc.compare_outputs(os.path.join(work, "plain"), os.path.join(work, "busy"),
                   f"--live with {pages} page loads, {views} views, a never-reading view and a silent connection")
# The speed control paces the run, and changes nothing in it.
proc, port, err_path = lc.start_cosim(cosim, scenario, run_dir, ["--live", "127.0.0.1:0", "--realtime"])
view = lc.ws_connect(port)
# Slower than real time: a loaded machine cannot keep a run from being that slow.
lc.ws_send(view, "speed 0.5")
texts = lc.ws_messages(view, lambda texts: any('"type":"end"' in t for t in texts), timeout=30)
rc = proc.wait(timeout=60)
out = proc.stdout.read()
view.close()
factor = float(re.search(r"^wall +[0-9.]+ s \(([0-9.]+)x real time\)", out, re.M).group(1))
states = [json.loads(t) for t in texts if '"type":"state"' in t]
if rc != plain.returncode or not states or states[-1]["speed"] != 0.5 or not 0.4 <= factor <= 0.55:
    raise SystemExit(f"speed 0.5: exit {rc}, states {states}, {factor}x real time: {open(err_path).read()}")
os.remove(err_path)
keep("speed")
lc.compare_outputs(os.path.join(work, "plain"), os.path.join(work, "speed"), f"--live at speed 0.5 ({factor}x real time)")

# A view that types a line and pushes: the run's logs replay it exactly.
proc, port, err_path = lc.start_cosim(cosim, scenario, run_dir, ["--live", "127.0.0.1:0", "--realtime"])
view = lc.ws_connect(port)
def wait_for_frame(t_s):
    return lc.ws_messages(view, lambda texts: any(json.loads(t).get("type") == "frame" and json.loads(t)["t"] >= t_s
                                                  for t in texts), timeout=20)


# The line typed early: on a loaded machine a view sees frames late, and a
# line typed near the end could meet the end before the firmware's reply.
texts = wait_for_frame(1.0)
lc.ws_send(view, "serial st\n")
# After the release at 2 s: the push meets a balancing pendulum.
texts += wait_for_frame(2.3)
lc.ws_send(view, "push 0")
texts += lc.ws_messages(view, lambda texts: any('"type":"end"' in t for t in texts), timeout=30)
rc = proc.wait(timeout=60)
print(proc.stdout.read())
view.close()
if rc != plain.returncode:
    raise SystemExit(f"pushed --live run exited {rc}: {open(err_path).read()}")
acks = [t for t in texts if '"type":"push"' in t]
if len(acks) != 1 or "S state=" not in "".join(texts):
    raise SystemExit(f"expected one push acknowledged and the status reply, got {acks}")
os.remove(err_path)
keep("pushed")
pushed = os.path.join(work, "pushed")
replay = lc.run_cosim(cosim, scenario, run_dir,
                      ["--serial-replay", os.path.join(pushed, "live_view.serial_tcp.log"),
                       "--push-replay", os.path.join(pushed, "live_view.pushes.log")])
if replay.returncode != rc or "push replay     1 pushes given again" not in replay.stdout:
    raise SystemExit(f"replay exited {replay.returncode}: {replay.stdout} {replay.stderr}")
keep("replay")
for name in ("live_view.csv", "live_view.serial.log", "live_view.json", "live_view.junit.xml"):
    if lc.output_files(pushed)[name] != lc.output_files(os.path.join(work, "replay"))[name]:
        raise SystemExit(f"the replay's {name} differs from the pushed run's")
if lc.output_files(pushed)["live_view.csv"] == lc.output_files(os.path.join(work, "plain"))["live_view.csv"]:
    raise SystemExit("the push changed nothing in the CSV")
print("a pushed and typed-into --live run: its replay is byte-identical (CSV, serial log, JSON, JUnit)")
# `cosim view` over the plain run: the page, then the hello and the whole
# recording (200 frames a second of the CSV's 1 ms samples) on the socket.
view_err = open(os.path.join(work, "view.stderr"), "w+")
viewer = subprocess.Popen([cosim, "view", os.path.join(work, "plain"), "--port", "127.0.0.1:0", "--once"],
                          stderr=view_err, stdout=subprocess.DEVNULL)
deadline = time.time() + 20
while not re.search(r"at http://127\.0\.0\.1:(\d+)/", open(view_err.name).read()):
    if time.time() > deadline or viewer.poll() is not None:
        raise SystemExit(f"cosim view printed no address: {open(view_err.name).read()}")
    time.sleep(0.05)
view_port = int(re.search(r"at http://127\.0\.0\.1:(\d+)/", open(view_err.name).read()).group(1))
if b"<canvas" not in lc.http_get(view_port):
    raise SystemExit("cosim view: no page")
view = lc.ws_connect(view_port)
texts = lc.ws_messages(view, lambda texts: any('"type":"run"' in t for t in texts), timeout=20)
view.close()
hello = json.loads(texts[0])
run = json.loads([t for t in texts if '"type":"run"' in t][0])
csv = lc.read_csv(os.path.join(work, "plain", "live_view.csv"))
if hello["mode"] != "view" or abs(len(run["frames"]) - 3.0 * 200) > 2:
    raise SystemExit(f"cosim view: hello {hello}, {len(run['frames'])} frames")
for f in run["frames"][::50]:
    i = round(f["t"] / (csv["time_s"][1] - csv["time_s"][0]))
    if abs(csv["time_s"][i] - f["t"]) > 1e-9 or abs(csv["theta_deg"][i] - f["theta"]) > 1e-5 * max(1, abs(f["theta"])):
        raise SystemExit(f"cosim view: frame {f} is not the CSV's row {i}")
if not any(l["text"].startswith("# pendulum") for l in run["serial"]):
    raise SystemExit("cosim view: the serial log's banner is missing")
if viewer.wait(timeout=20) != 0:
    raise SystemExit(f"cosim view --once exited {viewer.returncode}")
print(f"cosim view: {len(run['frames'])} frames from the CSV, {len(run['serial'])} serial lines")
print("PASS")
