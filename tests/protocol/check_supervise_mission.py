#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""tools/auv-supervise's mission upload against the C++ receiver, no vcan needed.

1. `auv-supervise --print-mission` of the three-segment mission, fed to `auv-dbc-vectors decode`
   (our MissionReceiver): every frame taken, the mission received whole (so its CRC-32 is the
   one the receiver computes), every record field the wire value of the file's number
   (docs/missions.md scalings, written out below), the controller's verdict Accepted, and the
   start command with its mission id and step.
2. The whole upload protocol in one process: auv-supervise's main() on python-can's virtual bus,
   and at the other end a controller made of `auv-dbc-vectors decode` (the C++ receiver, frame by
   frame) and MisAck frames built here from the DBC. A data frame lost on the way is asked for
   again (Resend) and the mission then starts (exit 0); a mission that breaks a join is Rejected
   (exit 1, the rule and segment named); a start is answered Started.
3. Bad mission files and options: exit 2 with one line naming the problem.

  check_supervise_mission.py AUV_SUPERVISE AUV_DBC_VECTORS AUV_DBC MISSION_FILE WORKDIR

Exit 0 pass, 1 fail, 77 skip (canmatrix or python-can not importable), 2 usage.
"""
import contextlib
import importlib.machinery
import importlib.util
import io
import logging
import subprocess
import sys
import threading
from pathlib import Path

logging.getLogger("canmatrix").setLevel(logging.ERROR)
try:
    import can
    import canmatrix.formats
except ImportError as exc:
    print(f"SKIP: python module not importable ({exc})", file=sys.stderr)
    sys.exit(77)

FAILS = []
# The wire values of mission-three-segments.txt: round(value * units per SI unit), by hand from
# docs/missions.md (1e-4 m, rad, m/s, m/s^2; ms; 1e-9 rad/s, m/s for the helix's rates).
WANT = {
    "S0": "kind:0,x:-48639,y:150000,z:33560,theta:300,psi:-6864,duration_ms:5000",
    "S1": "kind:1,x:50000,y:150000,z:50000,theta:300,psi:3000,max_speed:10000,max_accel:2000,"
          "start_speed:0,end_speed:3041",
    "S2": "kind:2,duration_ms:60000,cx:50000,cy:50000,radius:100000,z0:50000,yaw0:3000,pitch:300,"
          "rate:30000000,descent:50000000,yaw_rate:30000000",
}


def check(cond, msg):
    if not cond:
        FAILS.append(msg)
        print("FAIL:", msg)
    return cond


def fields(text):
    return dict(kv.split(":") for kv in text.split(","))


class Controller(threading.Thread):
    """The controller's mission side: MisData frames into the C++ receiver (auv-dbc-vectors
    decode), its answers out as MisAck frames built from the DBC. drop: data frame indices lost
    the first time they are sent."""

    def __init__(self, vectors, db, e2e_crc, channel, drop=()):
        super().__init__(daemon=True)
        self.proc = subprocess.Popen([str(vectors), "decode", "--mark"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     text=True, bufsize=1)
        self.bus = can.interface.Bus(channel=channel, interface="virtual")
        frames = {f.name: f for f in db.frames}
        self.misdata, self.ack = frames["MisData"], frames["MisAck"]
        self.did = int(self.ack.attribute("E2EDataID", db))
        self.e2e_crc = e2e_crc
        self.drop = set(drop)
        self.counter = 0
        self.loaded = None
        self.stop = False
        self.answers = []

    def send_ack(self, mission_id, status, code=0, frame=0):
        data = bytearray(self.ack.encode({"Crc": 0, "AliveCounter": self.counter, "MissionId": mission_id,
                                          "Status": status, "Code": code, "Frame": frame, "Reserved": 0}))
        data[0] = self.e2e_crc(self.did, data)
        self.counter = (self.counter + 1) % 15
        self.answers.append((mission_id, status, code, frame))
        self.bus.send(can.Message(arbitration_id=self.ack.arbitration_id.id, data=data, is_extended_id=False))

    def run(self):
        while not self.stop:
            msg = self.bus.recv(timeout=0.05)
            if msg is None or msg.arbitration_id != self.misdata.arbitration_id.id:
                continue
            d = bytes(msg.data)
            if (d[1] >> 4) == 1 and d[2] in self.drop:
                self.drop.discard(d[2])
                continue
            self.proc.stdin.write(f"{msg.arbitration_id:03X} {d.hex().upper()}\n")
            self.proc.stdin.flush()
            out = []
            while True:
                line = self.proc.stdout.readline()
                if line.strip() in (".", ""):
                    break
                out.append(line.split())
            if not out or out[0][:1] != ["status"]:
                check(False, f"decode said {out}")
                continue
            for line in out[1:]:
                v = dict(kv.split("=", 1) for kv in line[1:])
                if line[0] == "Mission":
                    if int(v["Verdict"]) == 0:
                        self.loaded = int(v["MissionId"])
                    self.send_ack(int(v["MissionId"]), int(v["Verdict"]), int(v["Rule"]), int(v["Segment"]))
                elif line[0] == "MisAnswer":
                    self.send_ack(int(v["MissionId"]), int(v["Status"]), int(v["Code"]), int(v["Frame"]))
                elif line[0] == "MisStart":
                    sid = int(v["StartMissionId"])
                    self.send_ack(sid, 3 if sid == self.loaded else 1, 0 if sid == self.loaded else 67)

    def close(self):
        self.stop = True
        self.join(2)
        self.proc.stdin.close()
        self.proc.wait(5)
        self.bus.shutdown()


def run_main(mod, argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = mod.main(argv)
    return rc, out.getvalue(), err.getvalue()


def main(argv):
    if len(argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    tool, vectors, dbc, mission, work = (Path(a) for a in argv)
    work.mkdir(parents=True, exist_ok=True)

    # 1. The frames, through the C++ receiver.
    r = subprocess.run([sys.executable, str(tool), "--print-mission", str(mission), "--mission-id", "42",
                        "--start-step", "7", "--dbc", str(dbc)], capture_output=True, text=True)
    check(r.returncode == 0, f"--print-mission exit {r.returncode}: {r.stderr}")
    frames = r.stdout.splitlines()
    check(len(frames) == 1 + 3 * 8 + 1, f"{len(frames)} frames for 3 segments")
    d = subprocess.run([str(vectors), "decode"], input=r.stdout, capture_output=True, text=True).stdout.splitlines()
    statuses = [l for l in d if l.startswith("status ")]
    check(statuses == ["status Accepted"] * len(frames), f"receiver statuses {sorted(set(statuses))}")
    got = next((l.split()[1:] for l in d if l.startswith("Mission ")), None)
    if check(got is not None, "no mission received"):
        v = dict(kv.split("=", 1) for kv in got)
        check(v["MissionId"] == "42" and v["SegmentCount"] == "3", f"mission {v['MissionId']}, {v['SegmentCount']}")
        for seg, want in WANT.items():
            have = fields(v[seg])
            for k, w in fields(want).items():
                check(have[k] == w, f"{seg}.{k}: wire {have[k]}, want {w}")
            for k, x in have.items():  # the fields the kind does not use are 0
                check(k in fields(want) or x == "0", f"{seg}.{k} = {x}, unused by the kind")
        check((v["Verdict"], v["Rule"]) == ("0", "0"), f"controller verdict {v['Verdict']} rule {v['Rule']}")
    check("MisStart StartMissionId=42 StartStep=7" in d, f"start: {[l for l in d if l.startswith('MisStart')]}")

    # 2. The upload protocol against the C++ receiver, in one process.
    loader = importlib.machinery.SourceFileLoader("auv_supervise", str(tool))
    spec = importlib.util.spec_from_loader("auv_supervise", loader)
    mod = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(tool.parent))
    loader.exec_module(mod)
    db, e2e_crc = mod.load_db(dbc)
    ctl = Controller(vectors, db, e2e_crc, "sup1", drop={5, 20})
    ctl.start()
    rc, out, err = run_main(mod, ["--iface", "virtual:sup1", "--dbc", str(dbc), "--json", "--mission-id", "3",
                                  "--answer-timeout", "3", f"mission:{mission}"])
    ctl.close()
    check(rc == 0, f"upload with lost frames: exit {rc}: {err}")
    res = [__import__("json").loads(l) for l in out.splitlines() if l.strip()]
    check(len(res) == 1 and res[0]["accepted"] and res[0]["status"] == "Started" and res[0]["resends"] >= 1
          and res[0]["restarts"] == 0,
          f"upload result {res}")
    statuses = [a[1] for a in ctl.answers]
    check(2 in statuses and statuses[-2:] == [0, 3], f"controller answers {ctl.answers}")

    bad = work / "jump.txt"
    lines = mission.read_text().splitlines()
    bad.write_text("\n".join(l.replace("cy_m=5 ", "cy_m=6 ") for l in lines) + "\n")  # helix 1 m off
    ctl = Controller(vectors, db, e2e_crc, "sup2")
    ctl.start()
    rc, out, err = run_main(mod, ["--iface", "virtual:sup2", "--dbc", str(dbc), "--answer-timeout", "3",
                                  f"mission:{bad}"])
    ctl.close()
    check(rc == 1, f"rejected mission: exit {rc}")
    check("PositionJump" in err and "segment 2" in err and err.count("\n") == 1, f"rejection message {err!r}")

    # 3. Bad input: exit 2, one line.
    cases = [("kind", "hover x_m=1\n", "unknown segment kind"),
             ("missing", "hold x_m=0 y_m=0 z_m=1 theta_rad=0 psi_rad=0\n", "needs duration_s"),
             ("unknown key", "hold x_m=0 y_m=0 z_m=1 theta_rad=0 psi_rad=0 duration_s=1 speed=2\n", "speed=2"),
             ("twice", "hold x_m=0 x_m=1 y_m=0 z_m=1 theta_rad=0 psi_rad=0 duration_s=1\n", "given twice"),
             ("nan", "hold x_m=nan y_m=0 z_m=1 theta_rad=0 psi_rad=0 duration_s=1\n", "finite"),
             ("fit", "hold x_m=0 y_m=0 z_m=1 theta_rad=4 psi_rad=0 duration_s=1\n", "does not fit"),
             ("negative", "hold x_m=0 y_m=0 z_m=1 theta_rad=0 psi_rad=0 duration_s=-1\n", "does not fit"),
             ("empty", "# nothing\n", "0 segments"),
             ("many", "hold x_m=0 y_m=0 z_m=1 theta_rad=0 psi_rad=0 duration_s=1\n" * 17, "17 segments")]
    for name, text, what in cases:
        f = work / f"bad_{name.replace(' ', '_')}.txt"
        f.write_text(text)
        r = subprocess.run([sys.executable, str(tool), "--print-mission", str(f), "--dbc", str(dbc)],
                           capture_output=True, text=True)
        check(r.returncode == 2 and what in r.stderr and r.stderr.count("\n") == 1 and not r.stdout,
              f"{name}: exit {r.returncode}, {r.stderr!r}")
    for args, what in ((["--print-mission", str(work / "none.txt")], "cannot read"),
                       (["--print-mission", str(mission), "--mission-id", "256"], "--mission-id"),
                       (["--print-mission", str(mission), "--start-step", "-1"], "--start-step"),
                       (["--iface", "vcan0", "mission:" + str(work / "none.txt")], "cannot read"),
                       (["arm"], "--iface")):
        r = subprocess.run([sys.executable, str(tool)] + args + ["--dbc", str(dbc)], capture_output=True, text=True)
        check(r.returncode == 2 and what in r.stderr and "Traceback" not in r.stderr, f"{args}: {r.returncode} {r.stderr!r}")
    r = subprocess.run([sys.executable, str(tool), "--help"], capture_output=True, text=True)
    check(r.returncode == 0 and "Mission file" in r.stdout and "helix" in r.stdout, "--help documents the file")
    print("auv-supervise mission:", "FAIL" if FAILS else "ok", f"({len(FAILS)} failures)")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
