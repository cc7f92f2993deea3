#!/usr/bin/env python3
"""Interoperability test of `stringsculpt-cli natnet-listen` against a NatNet server that does not
use the project's own encoder.

The server below is written from the packet layout that OptiTrack's published NatNet SDK samples
read (PacketClient.cpp and NatNetClient.py; summarised in docs/INPUT.md): SERVERINFO with its
connection info (3.0+), MODELDEF datasets with their byte counts (4.1+) and the rigid-body rotation
(4.2+), FRAMEOFDATA with every section (marker sets, other markers, rigid bodies with their pre-3.0
markers, skeletons, 4.1 assets, labelled markers, force plates, devices, the version-dependent
suffix). It streams unicast to each client or, like Motive by default, to a multicast group on the
loopback interface. For each version and mode natnet-listen must report the ids, names, positions
and quaternions exactly (bit for bit as float32), the tracking flags, and drop nothing.

usage: natnet_interop.py PATH/TO/stringsculpt-cli      (exit 0: all cases passed)
"""

import json
import math
import random
import socket
import struct
import subprocess
import sys
import threading
import time

NAT_CONNECT, NAT_SERVERINFO, NAT_REQUEST_MODELDEF, NAT_MODELDEF = 0, 1, 4, 5
NAT_REQUEST_FRAMEOFDATA, NAT_FRAMEOFDATA, NAT_DISCONNECT, NAT_KEEPALIVE = 6, 7, 9, 10
NAT_UNRECOGNIZED_REQUEST = 100


def f32(x):
    """x rounded to float32, as a Python float (what a little-endian f32 on the wire holds)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


class Out:
    """Little-endian packet writer."""

    def __init__(self):
        self.b = bytearray()

    def i32(self, v):
        self.b += struct.pack("<i", v)
        return self

    def u32(self, v):
        self.b += struct.pack("<I", v)
        return self

    def i16(self, v):
        self.b += struct.pack("<h", v)
        return self

    def u16(self, v):
        self.b += struct.pack("<H", v)
        return self

    def u8(self, v):
        self.b += struct.pack("<B", v)
        return self

    def u64(self, v):
        self.b += struct.pack("<Q", v)
        return self

    def f(self, *values):
        for v in values:
            self.b += struct.pack("<f", v)
        return self

    def f64(self, v):
        self.b += struct.pack("<d", v)
        return self

    def cstr(self, s):
        self.b += s.encode("utf-8") + b"\0"
        return self

    def raw(self, data):
        self.b += data
        return self


def packet(message_id, payload):
    return struct.pack("<HH", message_id, len(payload)) + bytes(payload)


def at_least(version, major, minor):
    return version[0] > major or (version[0] == major and version[1] >= minor)


def unit_quaternion(rng):
    """A random unit quaternion (qx, qy, qz, qw) in float32."""
    while True:
        q = [rng.gauss(0.0, 1.0) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in q))
        if n > 1e-3:
            return tuple(f32(c / n) for c in q)


class Body:
    def __init__(self, body_id, name, position, quaternion, tracked=True):
        self.id = body_id
        self.name = name
        self.position = tuple(f32(c) for c in position)
        self.quaternion = quaternion  # qx, qy, qz, qw
        self.tracked = tracked


def scene(version, rng):
    """The rigid bodies streamed: three tracked, one lost (untracked from 2.6, a zero quaternion
    before, which has no tracking flag)."""
    bodies = [
        Body(1, "right hand", (0.125, 1.2, -0.3), unit_quaternion(rng)),
        Body(2, "left hand", (-0.4, 1.1, 0.05), unit_quaternion(rng)),
        Body(17, "wand \u00fc\u2192", (1.0e-3, -2.5, 3.75), unit_quaternion(rng)),
    ]
    if at_least(version, 2, 6):
        bodies.append(Body(5, "lost", (0.0, 0.0, 0.0), unit_quaternion(rng), tracked=False))
    else:
        bodies.append(Body(5, "lost", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)))
    return bodies


# ---- FRAMEOFDATA ----------------------------------------------------------------------------


def frame_rigid_body(w, version, body):
    w.i32(body.id).f(*body.position).f(*body.quaternion)
    if not at_least(version, 3, 0):  # per-body markers: positions, then (2.0+) ids and sizes
        w.i32(2)
        w.f(0.01, 0.0, 0.0).f(0.0, 0.02, 0.0)
        if at_least(version, 2, 0):
            w.i32(101).i32(102)
            w.f(0.014, 0.014)
    if at_least(version, 2, 0):
        w.f(0.0005)  # mean marker error
    if at_least(version, 2, 6):
        w.i16(1 if body.tracked else 0)


def section(w, version, count, body):
    """count, then from 4.1 the section's size in bytes, then the section."""
    w.i32(count)
    inner = Out()
    body(inner)
    if at_least(version, 4, 1):
        w.i32(len(inner.b))
    w.raw(inner.b)


def frame_payload(version, bodies, number):
    w = Out()
    w.i32(number)

    def marker_sets(o):
        o.cstr("wand").i32(2).f(0.1, 1.0, 0.0).f(0.2, 1.0, 0.0)

    section(w, version, 1, marker_sets)
    section(w, version, 1, lambda o: o.f(0.5, 0.6, 0.7))  # other (unlabelled) markers

    def rigid_bodies(o):
        for b in bodies:
            frame_rigid_body(o, version, b)

    section(w, version, len(bodies), rigid_bodies)
    if at_least(version, 2, 1):

        def skeletons(o):
            o.i32(40).i32(1)  # skeleton 40 with one bone
            frame_rigid_body(o, version, Body(4001, "bone", (0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)))

        section(w, version, 1, skeletons)
    if at_least(version, 4, 1):

        def assets(o):
            o.i32(900).i32(1)  # asset 900: one rigid body, one marker
            o.i32(901).f(0.0, 1.0, 0.0).f(0.0, 0.0, 0.0, 1.0).f(0.001).i16(1)
            o.i32(1).i32(902).f(0.1, 0.2, 0.3).f(0.01).i16(0).f(0.0002)

        section(w, version, 1, assets)
    if at_least(version, 2, 3):

        def labelled(o):
            o.i32(0x00010003).f(1.0, 1.5, 2.0).f(0.012)
            if at_least(version, 2, 6):
                o.i16(0)
            if at_least(version, 3, 0):
                o.f(0.0002)

        section(w, version, 1, labelled)
    if at_least(version, 2, 9):  # force plates: id, channels, per channel frames of f32

        def plates(o):
            o.i32(3).i32(2).i32(1).f(5.0).i32(2).f(1.0, 2.0)

        section(w, version, 1, plates)
    if at_least(version, 2, 11):

        def devices(o):
            o.i32(8).i32(1).i32(3).f(0.1, 0.2, 0.3)

        section(w, version, 1, devices)
    if not at_least(version, 3, 0):
        w.f(0.004)  # software latency
    w.u32(0x01020304).u32(5)  # timecode, subframe
    if at_least(version, 2, 7):
        w.f64(number / 120.0)
    else:
        w.f(number / 120.0)
    if at_least(version, 3, 0):
        w.u64(1000 + number).u64(2000 + number).u64(3000 + number)
    if at_least(version, 4, 1):
        w.u32(1700000000).u32(number)  # precision timestamp
    w.i16(0)  # params
    w.i32(0)  # end of data
    return w.b


# ---- MODELDEF -------------------------------------------------------------------------------


def rigid_body_description(o, version, body, rotation):
    if at_least(version, 2, 0):
        o.cstr(body.name)
    o.i32(body.id).i32(-1).f(0.0, 0.01, 0.0)
    if at_least(version, 4, 2):
        o.f(*rotation)  # qx, qy, qz, qw
    if at_least(version, 3, 0):
        o.i32(2)
        o.f(0.01, 0.0, 0.0).f(0.0, 0.02, 0.0)  # marker offsets
        o.i32(0).i32(0)  # active labels
        if at_least(version, 4, 0):
            o.cstr(body.name + " m1").cstr(body.name + " m2")


def model_def_payload(version, bodies):
    datasets = []  # (type, bytes)

    o = Out().cstr("wand").i32(2).cstr("w1").cstr("w2")
    datasets.append((0, o.b))
    rotations = [(0.0, 0.0, 0.0, 1.0), (0.5, -0.5, 0.5, 0.5), (f32(0.6), 0.0, 0.0, f32(0.8))]
    for i, b in enumerate(bodies):
        o = Out()
        rigid_body_description(o, version, b, rotations[i % len(rotations)])
        datasets.append((1, o.b))
        if i == 0 and at_least(version, 4, 1):
            # Types this client does not read, between the bodies: skipped by their byte count.
            fp = Out().i32(3).cstr("FP-0001").f(0.6, 0.4).f(0.0, 0.0, 0.0)
            fp.f(*([0.0] * 144)).f(*([0.0] * 12)).i32(1).i32(1).i32(2).cstr("Fx").cstr("Fy")
            datasets.append((3, fp.b))
            cam = Out().cstr("Camera 1").f(1.0, 2.0, 3.0).f(0.0, 0.0, 0.0, 1.0)
            datasets.append((5, cam.b))
    o = Out().cstr("body").i32(40).i32(1)
    rigid_body_description(o, version, Body(4001, "bone", (0, 0, 0), None), (0.0, 0.0, 0.0, 1.0))
    datasets.append((2, o.b))

    w = Out().i32(len(datasets))
    for kind, data in datasets:
        w.i32(kind)
        if at_least(version, 4, 1):
            w.i32(len(data))
        w.raw(data)
    return w.b


# ---- the server -----------------------------------------------------------------------------


class Server:
    def __init__(self, version, group=None, port=None, rate_hz=100.0):
        self.version = version
        self.group, self.port = group, port
        self.bodies = scene(version, random.Random(hash(version) & 0xFFFF))
        self.command = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.command.bind(("127.0.0.1", 0))
        self.command.settimeout(0.05)
        self.data = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.data.bind(("127.0.0.1", 0))
        if group:
            self.data.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF,
                                 socket.inet_aton("127.0.0.1"))
            self.data.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
            self.data.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
        self.clients = set()
        self.lock = threading.Lock()
        self.period = 1.0 / rate_hz
        self.stopping = False
        self.threads = [threading.Thread(target=self.serve, daemon=True),
                        threading.Thread(target=self.stream, daemon=True)]
        for t in self.threads:
            t.start()

    @property
    def command_port(self):
        return self.command.getsockname()[1]

    def server_info(self):
        name = b"natnet_interop.py".ljust(256, b"\0")
        w = Out().raw(name).raw(bytes([3, 1, 0, 0])).raw(bytes(self.version + (0, 0)))
        if at_least(self.version, 3, 0):
            w.u64(10_000_000)
            if self.group:
                w.u16(self.port).u8(1).raw(socket.inet_aton(self.group))
            else:
                w.u16(self.data.getsockname()[1]).u8(0).raw(bytes(4))
        return packet(NAT_SERVERINFO, w.b)

    def serve(self):
        while not self.stopping:
            try:
                data, sender = self.command.recvfrom(65536)
            except socket.timeout:
                continue
            except OSError:
                return
            if len(data) < 4:
                continue
            message_id, size = struct.unpack_from("<HH", data)
            if message_id == NAT_CONNECT:
                with self.lock:
                    self.clients.add(sender)
                self.command.sendto(self.server_info(), sender)
            elif message_id == NAT_REQUEST_MODELDEF:
                self.command.sendto(packet(NAT_MODELDEF,
                                           model_def_payload(self.version, self.bodies)), sender)
            elif message_id == NAT_KEEPALIVE:
                pass
            elif message_id == NAT_DISCONNECT:
                with self.lock:
                    self.clients.discard(sender)
            elif message_id == NAT_REQUEST_FRAMEOFDATA:
                self.data.sendto(packet(NAT_FRAMEOFDATA,
                                        frame_payload(self.version, self.bodies, 0)), sender)
            else:
                self.command.sendto(packet(NAT_UNRECOGNIZED_REQUEST, b""), sender)

    def stream(self):
        number = 0
        while not self.stopping:
            time.sleep(self.period)
            number += 1
            datagram = packet(NAT_FRAMEOFDATA, frame_payload(self.version, self.bodies, number))
            try:
                if self.group:
                    self.data.sendto(datagram, (self.group, self.port))
                else:
                    with self.lock:
                        clients = list(self.clients)
                    for c in clients:
                        self.data.sendto(datagram, c)
            except OSError:
                return

    def close(self):
        self.stopping = True
        for t in self.threads:
            t.join(2)
        self.command.close()
        self.data.close()


# ---- the cases ------------------------------------------------------------------------------


def test_group():
    """A group of the administratively scoped range and a port free on it."""
    rng = random.Random()
    group = "239.255.%d.%d" % (rng.randint(1, 254), rng.randint(1, 254))
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind((group, 0))
    port = probe.getsockname()[1]
    probe.close()
    return group, port


def listen(cli, server, *extra, frames=20, timeout=10):
    cmd = [cli, "natnet-listen", "--server", "127.0.0.1", "--port", str(server.command_port),
           "--frames", str(frames), "--timeout", str(timeout), "--json", *extra]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    try:
        summary = json.loads(run.stdout.strip().splitlines()[-1])
    except (IndexError, ValueError):
        summary = None
    return run, summary


class Failure(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Failure(what)


def check_bodies(summary, server):
    expected = {b.id: b for b in server.bodies if any(b.quaternion)}
    got = {b["id"]: b for b in summary["rigid_bodies"]}
    check(sorted(got) == sorted(expected), "rigid body ids %s, expected %s"
          % (sorted(got), sorted(expected)))
    for body_id, b in expected.items():
        g = got[body_id]
        check(g["name"] == b.name, "body %d: name %r, expected %r" % (body_id, g["name"], b.name))
        check(tuple(g["position"]) == b.position,
              "body %d: position %r, expected %r (exactly)" % (body_id, g["position"], b.position))
        qx, qy, qz, qw = b.quaternion
        check(tuple(g["orientation"]) == (qw, qx, qy, qz),
              "body %d: orientation (w, x, y, z) %r, expected %r (exactly)"
              % (body_id, g["orientation"], (qw, qx, qy, qz)))
        check(g["tracking_valid"] == b.tracked,
              "body %d: tracking_valid %r, expected %r" % (body_id, g["tracking_valid"], b.tracked))
        check(g["frames"] >= 20, "body %d: in %d frames" % (body_id, g["frames"]))


def case_stream(cli, version, multicast):
    group, port = test_group() if multicast else (None, None)
    server = Server(version, group, port)
    try:
        extra = []
        if multicast and not at_least(version, 3, 0):  # nothing announced: say where
            extra = ["--mode", "multicast", "--group", "%s:%d" % (group, port)]
        run, summary = listen(cli, server, *extra)
        check(summary is not None, "no JSON on stdout: %r %r" % (run.stdout, run.stderr))
        check(run.returncode == 0, "exit %d: %s" % (run.returncode, run.stderr.strip()))
        check(summary["connected"], "not connected")
        check(summary["natnet_version"] == "%d.%d" % version,
              "natnet_version %r" % summary["natnet_version"])
        check(summary["dropped"] == 0, "%d packets dropped (%s)"
              % (summary["dropped"], summary["last_drop_reason"]))
        check(summary["multicast"] == ("%s:%d" % (group, port) if multicast else ""),
              "multicast %r" % summary["multicast"])
        check_bodies(summary, server)
        if not at_least(version, 2, 6):  # the zero-quaternion body is left out of every frame
            check(summary["rigid_bodies_dropped"] >= summary["frames"],
                  "rigid_bodies_dropped %r" % summary["rigid_bodies_dropped"])
        else:
            check(summary["rigid_bodies_dropped"] == 0,
                  "rigid_bodies_dropped %r" % summary["rigid_bodies_dropped"])
    finally:
        server.close()


def case_unicast_mode_gets_no_multicast(cli):
    group, port = test_group()
    server = Server((4, 1), group, port)
    try:
        run, summary = listen(cli, server, "--mode", "unicast", frames=5, timeout=1)
        check(summary is not None and summary["connected"], "not connected: %r" % run.stderr)
        check(run.returncode == 1 and summary["frames"] == 0,
              "--mode unicast received %r frames from a multicast-only server"
              % (summary and summary["frames"]))
    finally:
        server.close()


def case_newer_version_refused(cli):
    server = Server((4, 3))
    try:
        run, summary = listen(cli, server, frames=1, timeout=1)
        check(run.returncode == 1, "exit %d for a NatNet 4.3 server" % run.returncode)
        check(summary is not None and not summary["connected"], "connected to a 4.3 server")
        check("newest layout known is 4.2" in run.stderr, "stderr: %r" % run.stderr)
    finally:
        server.close()


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    cli = argv[1]
    cases = []
    for version in [(2, 5), (2, 9), (3, 0), (3, 1), (4, 0), (4, 1), (4, 2)]:
        for multicast in (False, True):
            name = "NatNet %d.%d %s" % (version + ("multicast" if multicast else "unicast",))
            cases.append((name, lambda v=version, m=multicast: case_stream(cli, v, m)))
    cases.append(("multicast server, --mode unicast",
                  lambda: case_unicast_mode_gets_no_multicast(cli)))
    cases.append(("NatNet 4.3 refused", lambda: case_newer_version_refused(cli)))
    failed = 0
    for name, run in cases:
        started = time.monotonic()
        try:
            run()
            print("PASS   %s (%.2f s)" % (name, time.monotonic() - started))
        except (Failure, subprocess.TimeoutExpired, OSError, KeyError) as e:
            failed += 1
            print("FAIL!  %s: %s" % (name, e))
    print("%d passed, %d failed" % (len(cases) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
