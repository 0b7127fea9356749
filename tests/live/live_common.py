"""Shared by the live-view tests: scenario files, running cosim, a WebSocket
client on plain sockets (the tests use the standard library only), reading
the CSV."""
import base64
import csv
import os
import re
import shutil
import socket
import subprocess
import sys
import time


def write_scenario(path, firmware, duration="3 s", extra=""):
    # The paper firmware caught by hand and released at 2 s
    # (scenarios/firmware/release_table3_gains.yaml's steps).
    with open(path, "w") as f:
        f.write(f"""name: live_view
firmware: {firmware}
wiring: default
duration: {duration}
seed: 1
plant: {{preset: rig}}
initial: {{theta: 180 deg, cart_position: 0 cm}}
steps:
  - {{at: 0 s, hold: -10 deg}}
  - {{at: 1.75 s, hold: -3 deg}}
  - {{at: 2 s, release: }}
{extra}""")


def start_cosim(cosim, scenario, out, extra):
    """Starts `cosim run`; returns (process, port) once it prints its address."""
    err_path = out.rstrip("/") + ".stderr"
    err = open(err_path, "w+")
    proc = subprocess.Popen([cosim, "run", scenario, "--out", out, "--quiet"] + extra,
                            stdout=subprocess.PIPE, stderr=err, text=True)
    deadline = time.time() + 30
    while time.time() < deadline:
        err.seek(0)
        m = re.search(r"live: http://127\.0\.0\.1:(\d+)/", err.read())
        if m:
            return proc, int(m.group(1)), err_path
        if proc.poll() is not None:
            break
        time.sleep(0.02)
    proc.kill()
    err.seek(0)
    raise SystemExit(f"cosim did not print its live address: {err.read()}")


def run_cosim(cosim, scenario, out, extra=(), timeout=120):
    p = subprocess.run([cosim, "run", scenario, "--out", out, "--quiet"] + list(extra),
                       capture_output=True, text=True, timeout=timeout)
    return p


def output_files(out):
    """Every file of a run's output directory, name -> bytes."""
    files = {}
    for name in sorted(os.listdir(out)):
        with open(os.path.join(out, name), "rb") as f:
            files[name] = f.read()
    return files


def compare_outputs(reference, other, what):
    a, b = output_files(reference), output_files(other)
    missing = set(a) ^ set(b)
    if missing:
        raise SystemExit(f"{what}: files differ in name: {sorted(missing)}")
    for name in a:
        if a[name] != b[name]:
            raise SystemExit(f"{what}: {name} differs from the run without --live")
    print(f"{what}: {len(a)} files byte-identical ({', '.join(sorted(a))})")


def ws_connect(port, path="/ws", recv_buffer=None):
    """A WebSocket client handshake on a plain socket; returns the socket."""
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    if recv_buffer:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, recv_buffer)
    s.settimeout(5)
    s.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
    reply = b""
    while b"\r\n\r\n" not in reply:
        chunk = s.recv(1)
        if not chunk:
            raise ConnectionError("closed during the handshake")
        reply += chunk
    if not reply.startswith(b"HTTP/1.1 101"):
        raise ConnectionError(f"handshake refused: {reply!r}")
    return s


def http_get(port, path="/"):
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n".encode())
    data = b""
    while True:
        chunk = s.recv(65536)
        if not chunk:
            break
        data += chunk
    s.close()
    return data


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(header)}


def ws_send(sock, text):
    """One masked text frame (a client must mask)."""
    data = text.encode()
    mask = os.urandom(4)
    if len(data) < 126:
        header = bytes([0x81, 0x80 | len(data)])
    else:
        header = bytes([0x81, 0x80 | 126]) + len(data).to_bytes(2, "big")
    sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))


def ws_messages(sock, until, timeout=10):
    """Reads server messages (unmasked text frames, fragmented or not) until
    until(list of texts) or timeout."""
    sock.settimeout(0.2)
    buf, texts, partial = b"", [], None
    deadline = time.time() + timeout
    while time.time() < deadline and not until(texts):
        try:
            chunk = sock.recv(65536)
            if not chunk:
                break
            buf += chunk
        except socket.timeout:
            pass
        while len(buf) >= 2:
            n, off = buf[1] & 0x7F, 2
            if n == 126:
                if len(buf) < 4:
                    break
                n, off = int.from_bytes(buf[2:4], "big"), 4
            elif n == 127:
                if len(buf) < 10:
                    break
                n, off = int.from_bytes(buf[2:10], "big"), 10
            if len(buf) < off + n:
                break
            opcode, fin, payload = buf[0] & 0x0F, buf[0] & 0x80, buf[off:off + n]
            if opcode == 1:
                partial = payload
            elif opcode == 0 and partial is not None:
                partial += payload
            if opcode in (0, 1) and fin and partial is not None:
                texts.append(partial.decode())
                partial = None
            buf = buf[off + n:]
    return texts
